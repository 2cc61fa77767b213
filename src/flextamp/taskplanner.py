"""The task planning server seen from the client: ff_node's PlanPDDL and DescribeDomain.

The client parses no PDDL: `describe` asks ff what the domain declares, and a replan is the
original files with the executed prefix (the plan steps already done, which ff applies to the
initial state before it searches), the facts learned along it and the ground actions to leave out,
all request fields, as is the set of ground actions the configuration binds (the only ones a plan
may use); the plan answered holds the steps after the prefix. The original /FFPlan
service can do none of this: the client needs ff_node. domain and problem are file paths (ff_node
would take PDDL text too, by ff::pddl::is_text). A failure is classified by PlanPDDL's status
(errors.planning_failure). Each call has a deadline (`timeout`), and PlanPDDL is given that much
time to plan."""
import rospy

from flextamp import deadline, srv
from flextamp.errors import ConfigError, ServerLost, planning_failure
from flextamp.pddl import Domain, ground_fact
from flextamp.timing import Calls


class TaskPlanner:
    excludes = True     # PlanPDDL's `exclude`: the runner may leave a failed ground action out

    def __init__(self, namespace="/ff_node", timeout=60.0):
        self._timeout = timeout
        self.calls = Calls()   # PlanPDDL and DescribeDomain: requests, seconds waited (the summary)
        for name in ("PlanPDDL", "DescribeDomain"):
            rospy.wait_for_service(f"{namespace}/{name}", timeout=timeout)
        self._plan = rospy.ServiceProxy(f"{namespace}/PlanPDDL", srv.PlanPDDL, persistent=True)
        self._describe = rospy.ServiceProxy(f"{namespace}/DescribeDomain", srv.DescribeDomain, persistent=True)

    def __call__(self, problem, domain, allowed=(), exclude=(), prefix=(), facts=()):
        """The plan's steps after the prefix, of the allowed ground actions only (empty: any);
        facts: (number of prefix steps after which it holds, atom)."""
        response = self._call("PlanPDDL", self._plan, domain=domain, problem=problem, time_limit=self._timeout, search="",
                              allowed=list(allowed), exclude=list(exclude), prefix=list(prefix), facts=[f for _, f in facts],
                              fact_steps=[k for k, _ in facts])
        if not response.success:
            raise planning_failure(response.status, response.message, problem)
        return list(response.plan)

    def describe(self, domain, problem="") -> Domain:
        """What the domain declares and, given a problem, the problem's initial state."""
        response = self._call("DescribeDomain", self._describe, domain=domain, problem=problem)
        if not response.success:
            raise ConfigError(f"{response.message} (the PDDL {'domain or problem' if problem else 'domain'} named by the configuration)")
        return Domain(actions={a.name: list(zip(a.parameters, a.parameter_types)) for a in response.actions},
                      predicates=dict(zip(response.predicates, response.predicate_arities)),
                      types=dict(zip(response.types, response.type_parents)), initial=[ground_fact(a) for a in response.init],
                      objects=list(response.objects))

    def _call(self, name, service, **request):
        try:
            with self.calls.timed(name):
                return deadline.call(service, self._answer_time(), **request)
        except deadline.DeadlinePassed:
            raise ServerLost(f"the task planner did not answer within {self._answer_time():g} s (--timeout, and 2 s to answer)") from None
        except rospy.ServiceException as e:
            raise ServerLost(f"the task planner stopped answering ({e})")

    def _answer_time(self):
        """PlanPDDL plans for `timeout` seconds, then answers: a little longer to wait for it."""
        return self._timeout + 2 if self._timeout else 0
