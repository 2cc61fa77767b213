"""A task planner for the client's tests: it answers the plans it was given in turn and tells what
a domain declares from a description written here. The rostest of ff_node checks KITCHEN against
ff's own reading of demo/tiago_kitchen/pddl/domain.pddl (test/ros/test_ff_node.py)."""
from flextamp.pddl import Domain

KITCHEN = Domain(
    actions={"move": [("rob", "robot"), ("from", "location"), ("to", "location")],
             "pick": [("rob", "robot"), ("obs", "obstacle"), ("from", "location")],
             "place": [("rob", "robot"), ("obs", "obstacle"), ("from", "location")]},
    predicates={"at": 2, "handempty": 0, "holding": 2, "in": 2, "obstructs": 2, "occupied": 1},
    types={"object": "", "obstacle": "object", "robot": "object", "location": "object"})


class FakePlanner:
    """Answers the given plans in turn (None: no plan), recording each request and each domain
    it was asked to describe; `domain` is what it tells of any domain."""

    def __init__(self, *plans, excludes=False, domain=KITCHEN):
        self.plans, self.excludes, self.domain = list(plans), excludes, domain
        self.requests, self.described = [], []

    def __call__(self, problem, domain, allowed=(), exclude=(), prefix=(), facts=()):
        self.requests.append(dict(problem=problem, domain=domain, allowed=list(allowed), exclude=list(exclude),
                                  prefix=list(prefix), facts=list(facts)))
        return self.plans.pop(0) if self.plans else None

    def describe(self, domain, problem=""):
        self.described.append(domain)
        return self.domain
