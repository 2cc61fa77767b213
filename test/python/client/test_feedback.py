"""Geometric failures fed back to the task level, on a fake motion server and a fake task planner:
backtracking over grasps and placements with the scene undone, replanning with <Feedback> facts
or with the failed ground action excluded, the executed prefix kept, the paper's stop at the first
failure, the budget, and what the task planner is asked."""
import shutil
import time
from pathlib import Path

import pytest

from fake_motion import FakeMotion
from fake_planner import FakePlanner as Planner
from flextamp.config import read_config
from flextamp.errors import BudgetSpent, ConfigError, StepFailure
from flextamp.runner import Budget, TampRunner

DEMO = Path(__file__).resolve().parents[3] / "demo" / "tiago_kitchen" / "pddl"
PLAN = ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERB", "PLACE TIAGO REDCAN COUNTERB"]
REGION, LATERAL, TOP = (0.1, 0.2), (0.3, 0.4), (0.5, 0.6)            # Pick at counter A (arm.cntr)
PLACE_LATERAL, PLACE_TOP = (0.7, 0.8), (0.9, 1.0)                     # Place at counter B
GREEN_TOP, GREEN_AWAY = (0.11, 0.12), (0.13, 0.14)
# The ground actions the configuration of write() binds, the Move back included.
BOUND = ["PICK TIAGO REDCAN COUNTERA", "PICK TIAGO GREENCAN COUNTERA", "PLACE TIAGO GREENCAN COUNTERA", "PLACE TIAGO REDCAN COUNTERB",
         "MOVE TIAGO COUNTERA COUNTERB", "MOVE TIAGO COUNTERB COUNTERA"]


def manipulation(tag, obj, kautham, region, grasps):
    confs = "".join(f'<Graspconf grasp="{n}">{" ".join(map(str, c))}</Graspconf>' for n, c in grasps)
    link = "<Link>15</Link>" if tag == "Pick" else ""
    return (f'<{tag} robot="TIAGO" object="{obj}" region="{region}"><Obj>{kautham}</Obj><Rob>0</Rob>{link}'
            f'<Cont>arm.cntr</Cont><Regioncontrols>0.1 0.2</Regioncontrols>{confs}</{tag}>')


def write(tmp_path, feedback="", extra=""):
    shutil.copy(DEMO / "domain.pddl", tmp_path / "d.pddl")
    shutil.copy(DEMO / "redcan_a_to_b.pddl", tmp_path / "p.pddl")
    (tmp_path / "k.xml").write_text("<Problem/>")
    actions = [manipulation("Pick", "REDCAN", "redcan", "COUNTERA", [("lateral", LATERAL), ("top", TOP)]),
               manipulation("Pick", "GREENCAN", "greencan", "COUNTERA", [("top", GREEN_TOP)]),
               manipulation("Place", "GREENCAN", "greencan", "COUNTERA", [("top", GREEN_AWAY)]),
               manipulation("Place", "REDCAN", "redcan", "COUNTERB", [("lateral", PLACE_LATERAL), ("top", PLACE_TOP)]),
               '<Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB"><Rob>0</Rob><Cont>base.cntr</Cont>'
               '<Conf>0.5 0.5 0</Conf><Conf>0.6 0.6 0.2</Conf></Move>']
    (tmp_path / "c.xml").write_text(f"""<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="redcan">0.8 0 0.9 0 0 1 0</Object>
    <Object name="GREENCAN" kthname="greencan">0.7 0 0.9 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>{"".join(actions)}{extra}</Actions>
  {feedback}
</Config>
""")
    return read_config(str(tmp_path / "c.xml"))


OBSTRUCTS = '<Feedback><Collision action="pick" fact="(obstructs ?obstacle ?object)"/></Feedback>'
OCCUPIED = '<Feedback><Collision action="place" fact="(occupied ?region)"/></Feedback>'


class Blocked(FakeMotion):
    """The green can stands in front of the red one: both red grasps hit it until it has been
    picked; the other collisions are the table's."""

    def collision(self, controls):
        if tuple(controls) in (LATERAL, TOP) and "greencan" not in self.moved:
            return super().collision(controls) or Blocked.hit
        return super().collision(controls)

    def attach(self, robot, link, name):
        super().attach(robot, link, name)
        self.moved.add(name)

    moved = set()
    hit = None


def blocked():
    from flextamp.errors import Collision
    motion = Blocked(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.moved = set()
    Blocked.hit = Collision("tiago/arm_4_link collides with greencan", "greencan")
    return motion


def runner(config, motion, planner, **options):
    lines = []
    return TampRunner(config, motion, planner, log=lines.append, **options), lines


def assert_continuous(segments):
    for a, b in zip(segments, segments[1:]):
        assert a.rows[-1][:2] == b.rows[0][:2] or len(a.rows[-1]) != len(b.rows[0]), (a, b)


def test_a_place_that_fails_with_the_lateral_grasp_sends_the_search_back_to_the_top_grasp(tmp_path):
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = ("redcan (attached) collides with glassB", "glassB")
    run, lines = runner(write(tmp_path), motion, Planner(PLAN))
    result = run.run()
    assert [r.choice for r in result.reports] == ["grasp 'top'", "carrying redcan", "placement 'top'"]
    assert (run.backtracks, run.replans) == (1, 0)
    assert [s.kind for s in result.segments] == ["Transit", "Transfer", "Transfer", "Transfer", "Transit"]
    assert result.segments[0].rows[-1] == list(TOP) and result.segments[3].rows[-1] == list(PLACE_TOP)
    # the scene rolled back after validation (checkpoint 0); the lateral grasp attached the can,
    # undone by rolling back over the move (2) and the pick (1) before the top grasp attached it again
    changes = [c[:2] for c in motion.calls if c[0] in ("attach", "detach", "rollback")]
    assert changes[:5] == [("rollback", 0), ("attach", 0), ("rollback", 2), ("rollback", 1), ("attach", 0)]
    assert motion.attached == {}
    assert any(line.startswith("backtrack 1: step 3 (PLACE TIAGO REDCAN COUNTERB) failed") and
               "step 1 (PICK TIAGO REDCAN COUNTERA) takes another choice" in line for line in lines)


class NoCheckpoints(FakeMotion):
    """A server with Kautham's services only (Kautham's own): no Checkpoint or Rollback."""

    def has(self, service):
        return False


def test_a_server_that_cannot_undo_steps_runs_without_backtracking_and_says_so(tmp_path):
    motion = NoCheckpoints(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = ("redcan (attached) collides with glassB", "glassB")
    run, lines = runner(write(tmp_path, OCCUPIED), motion, Planner(PLAN))
    with pytest.raises(StepFailure, match=r"step 3 \(PLACE TIAGO REDCAN COUNTERB\) failed"):
        run.run()
    assert (run.backtracks, run.replans) == (0, 0)
    assert "warning: the motion server has no Checkpoint and Rollback: steps cannot be undone" in lines[0]
    assert [c for c in motion.calls if c[0] == "open"] == [("open", str(tmp_path / "k.xml"))] * 2  # set up again after validation


def test_a_run_opens_the_problem_once_and_undoes_validation_by_a_rollback(tmp_path):
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    run, _ = runner(write(tmp_path), motion, Planner(PLAN))
    run.run()
    assert [c[0] for c in motion.calls if c[0] == "open"] == ["open"]


def test_without_feedback_the_first_failing_step_ends_the_run(tmp_path):
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = ("redcan (attached) collides with glassB", "glassB")
    planner = Planner(PLAN)
    run, _ = runner(write(tmp_path, OCCUPIED), motion, planner, feedback=False)
    with pytest.raises(StepFailure, match=r"step 3 \(PLACE TIAGO REDCAN COUNTERB\) failed; tried:\n  - lateral: placement "
                                          r"configuration in collision: redcan \(attached\) collides with glassB"):
        run.run()
    assert len(planner.requests) == 1 and run.backtracks == 0


def test_an_obstruction_fact_is_learned_and_the_new_plan_moves_the_blocker_first(tmp_path):
    new_plan = ["PICK TIAGO GREENCAN COUNTERA", "PLACE TIAGO GREENCAN COUNTERA"] + PLAN
    planner = Planner(PLAN, new_plan)
    run, lines = runner(write(tmp_path, OBSTRUCTS), blocked(), planner)
    result = run.run()
    request = planner.requests[1]   # the configuration's own files, the fact where it was learned
    assert request == dict(problem=str(tmp_path / "p.pddl"), domain=str(tmp_path / "d.pddl"), allowed=BOUND, exclude=[],
                           prefix=[], facts=[(0, "(OBSTRUCTS GREENCAN REDCAN)")])
    assert planner.described == [str(tmp_path / "d.pddl")]   # once in the run, replanning included
    assert result.plan == new_plan and run.replans == 1
    assert [r.choice for r in result.reports][:3] == ["grasp 'top'", "placement 'top'", "grasp 'lateral'"]
    assert any(line.startswith("replan 1: step 1 (PICK TIAGO REDCAN COUNTERA) failed") and "learned (OBSTRUCTS GREENCAN REDCAN)" in line
               for line in lines)
    assert [p.outcome for p in run.plans] == ["failed at step 1 (PICK TIAGO REDCAN COUNTERA)", "solved"]
    assert run.plans[1].learned == ["(OBSTRUCTS GREENCAN REDCAN)"]


class ChoosesAmongPlans(Planner):
    """A task planner with several plans to each request, best first, that answers the first made
    only of allowed ground actions (all of them when none is given), as ff does."""

    def __call__(self, problem, domain, allowed=(), **replanning):
        alternatives = self.plans.pop(0)
        self.plans.insert(0, next((p for p in alternatives if not allowed or set(p) <= set(allowed)), None))
        return super().__call__(problem, domain, allowed=allowed, **replanning)


def test_the_task_planner_is_given_only_ground_actions_the_configuration_binds(tmp_path):
    # issue 25: after a step failed, a replan through counter C, which no element binds, was
    # answered, and the run ended with a configuration error
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = motion.collisions[PLACE_TOP] = ("redcan (attached) collides with glassB", "glassB")
    back = manipulation("Place", "REDCAN", "redcan", "COUNTERA", [("back", (0.15, 0.16))])
    through_c = ["MOVE TIAGO COUNTERB COUNTERC", "PLACE TIAGO REDCAN COUNTERC"]
    back_to_a = ["MOVE TIAGO COUNTERB COUNTERA", "PLACE TIAGO REDCAN COUNTERA"]
    planner = ChoosesAmongPlans([PLAN], [through_c, back_to_a], excludes=True)
    run, _ = runner(write(tmp_path, extra=back), motion, planner)
    result = run.run()
    bound = BOUND + ["PLACE TIAGO REDCAN COUNTERA"]
    assert [r["allowed"] for r in planner.requests] == [bound, bound]
    assert result.plan == PLAN[:2] + back_to_a and run.replans == 1


def test_with_no_bound_first_plan_the_step_no_element_binds_is_the_configuration_error(tmp_path):
    through_c = ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERC", "MOVE TIAGO COUNTERC COUNTERB", "PLACE TIAGO REDCAN COUNTERB"]
    planner = ChoosesAmongPlans([through_c], [through_c])
    run, _ = runner(write(tmp_path), FakeMotion(), planner)
    with pytest.raises(ConfigError, match=r"no action element <Move> with arguments TIAGO COUNTERA COUNTERC"):
        run.run()
    assert [r["allowed"] for r in planner.requests] == [BOUND, []]   # bound steps only, then any


def test_with_no_bound_alternative_the_replan_finds_no_plan(tmp_path):
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = motion.collisions[PLACE_TOP] = ("redcan (attached) collides with glassB", "glassB")
    planner = ChoosesAmongPlans([PLAN], [["MOVE TIAGO COUNTERB COUNTERC", "PLACE TIAGO REDCAN COUNTERC"]], excludes=True)
    run, _ = runner(write(tmp_path), motion, planner)
    with pytest.raises(StepFailure, match=r"gave up: no task plan once it learned exclude PLACE TIAGO REDCAN COUNTERB"):
        run.run()


def test_without_feedback_rules_the_failed_ground_action_is_excluded(tmp_path):
    planner = Planner(PLAN, excludes=True)
    run, _ = runner(write(tmp_path), blocked(), planner)
    with pytest.raises(StepFailure, match=r"gave up: no task plan once it learned exclude PICK TIAGO REDCAN COUNTERA .*"
                                          r"every failure:\n  plan 1, step 1 \(PICK"):
        run.run()
    request = planner.requests[1]
    assert (request["exclude"], request["prefix"], request["facts"]) == (["PICK TIAGO REDCAN COUNTERA"], [], [])
    assert run.plans[0].attempts[0]["obstacle"] == "greencan"
    assert run.plans[1].outcome.startswith("no plan") and run.plans[1].learned == ["exclude PICK TIAGO REDCAN COUNTERA"]


def test_a_planner_that_cannot_exclude_ends_the_run_saying_so(tmp_path):
    planner = Planner(PLAN)
    run, _ = runner(write(tmp_path), blocked(), planner)
    with pytest.raises(StepFailure, match=r"gave up: no <Feedback> fact for it, and the task planner cannot exclude"):
        run.run()
    assert len(planner.requests) == 1


def test_a_failure_after_the_prefix_keeps_the_prefix_and_its_choices(tmp_path):
    """Both placements at B hit the glass with either grasp: the deepest failure's prefix (the
    lateral grasp, the move) is kept, the occupied fact is asserted after it."""
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    for c in (PLACE_LATERAL, PLACE_TOP):
        motion.collisions[c] = ("redcan (attached) collides with glassB", "glassB")
    config = write(tmp_path, OCCUPIED)
    config.objects[1].kautham = "glassB"     # the glass stands for GREENCAN here: a PDDL object

    class ClearsTheGlass(Planner):
        def __call__(self, problem, domain, **replanning):
            if self.requests:
                motion.collisions.clear()
            return super().__call__(problem, domain, **replanning)

    planner = ClearsTheGlass(PLAN, ["PLACE TIAGO REDCAN COUNTERB"])   # the steps after the prefix
    run, _ = runner(config, motion, planner)
    result = run.run()
    request = planner.requests[1]
    assert request["prefix"] == PLAN[:2] and request["facts"] == [(2, "(OCCUPIED COUNTERB)")]
    assert result.plan == PLAN and run.replans == 1 and run.backtracks == 1   # to the top grasp, which failed alike
    assert [r.choice for r in result.reports] == ["grasp 'lateral'", "carrying redcan", "placement 'lateral'"]
    assert len(result.segments) == 5 and result.segments[0].rows[-1] == list(LATERAL)
    assert_continuous(result.segments)


def test_the_budget_of_replans_ends_the_run_with_every_failure(tmp_path):
    run, _ = runner(write(tmp_path, OBSTRUCTS), blocked(), Planner(PLAN), budget=Budget(replans=0))
    with pytest.raises(StepFailure, match=r"gave up: budget spent \(0 replans.*\n  plan 1, step 1 \(PICK TIAGO REDCAN COUNTERA\): "
                                          r"lateral: grasp configuration in collision"):
        run.run()


@pytest.mark.parametrize("rule, message", [
    ('<Collision action="pick" fact="(blocks ?obstacle ?object)"/>', r"declares no predicate 'blocks'"),
    ('<Collision action="pick" fact="(obstructs ?object)"/>', r"'obstructs' takes 2 arguments in the domain, the fact gives 1"),
    ('<Collision action="pick" fact="(occupied ?place)"/>', r"\?place is not given by a pick step"),
    ('<Collision action="grab" fact="(occupied ?region)"/>', r"the domain has no action 'grab'"),
    ('<Collision action="pick" fact="occupied ?region)"/>', r"c.xml:\d+: <Collision .*is not an atom such as \(occupied COUNTERB\)"),
])
def test_a_bad_feedback_rule_is_a_configuration_error_at_its_line(tmp_path, rule, message):
    with pytest.raises(ConfigError, match=message):
        config = write(tmp_path, f"<Feedback>{rule}</Feedback>")
        runner(config, FakeMotion(), Planner(PLAN))[0].run()


def test_the_budget_of_steps_for_a_plan_stops_its_search_and_replans_from_the_deepest_failure(tmp_path):
    motion = FakeMotion(obstacles=("counterA", "redcan", "greencan", "glassB"))
    motion.collisions[PLACE_LATERAL] = ("redcan (attached) collides with glassB", "glassB")
    planner = Planner(PLAN, excludes=True)
    run, lines = runner(write(tmp_path), motion, planner, budget=Budget(steps_per_plan=3))
    with pytest.raises(StepFailure, match=r"gave up: no task plan once it learned exclude PLACE TIAGO REDCAN COUNTERB"):
        run.run()
    assert "search budget spent on plan 1 (3 steps tried)" in lines and run.backtracks == 0
    assert planner.requests[1]["exclude"] == ["PLACE TIAGO REDCAN COUNTERB"]


class SlowMotion(FakeMotion):
    def path(self, start, goal, control_file=""):
        time.sleep(0.01)
        return super().path(start, goal, control_file)


LONG_PLAN = ["MOVE TIAGO COUNTERA COUNTERB", "MOVE TIAGO COUNTERB COUNTERA"] * 500 + ["MOVE TIAGO COUNTERA COUNTERB"]


def test_a_plan_longer_than_the_step_budget_is_refused_before_any_motion(tmp_path):
    motion = SlowMotion()
    run, _ = runner(write(tmp_path), motion, Planner(LONG_PLAN), budget=Budget(steps_per_plan=60))
    with pytest.raises(BudgetSpent, match=r"the task plan has 1001 steps to plan, more than the 60 step attempts"):
        run.run()
    assert not [c for c in motion.calls if c[0] == "path"] and run.segments == []


def test_the_time_budget_bounds_a_plan_whose_steps_all_succeed(tmp_path):
    run, _ = runner(write(tmp_path), SlowMotion(), Planner(LONG_PLAN), budget=Budget(steps_per_plan=2000, seconds=0.3))
    start = time.monotonic()
    with pytest.raises(BudgetSpent, match=r"the time budget of 0.3 s \(--time-budget\) is spent at step \d+ of 1001"):
        run.run()
    assert time.monotonic() - start < 2 and len(run.segments) < 100


class CountingRobotPose(FakeMotion):
    def robot_pose(self, robot):
        self.calls.append(("robot_pose", robot))
        return super().robot_pose(robot)


def test_each_action_element_is_checked_on_the_server_once_per_run(tmp_path):
    """1001 steps bound to two Move elements: validated twice, not 1001 times."""
    motion = CountingRobotPose()
    run, _ = runner(write(tmp_path), motion, Planner(LONG_PLAN), budget=Budget(steps_per_plan=2000))
    run.run()
    assert [c for c in motion.calls if c[0] == "robot_pose"] == [("robot_pose", 0)] * 2
