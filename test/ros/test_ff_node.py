#!/usr/bin/python3
"""rostest of ff_node: good and bad requests through /FFPlan, ~PlanPDDL and ~DescribeDomain; the
node stays usable."""
import importlib.util
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from roslib.packages import find_node

from flextamp.errors import ConfigError
from flextamp.pddl import Domain
from flextamp import actions
from flextamp.binding import bound_steps
from flextamp.config import read_config
from flextamp.srv import DescribeDomain, Plan, PlanPDDL
from flextamp.taskplanner import TaskPlanner

PKG = rospkg.RosPack().get_path("flextamp")
DOMAIN = os.path.join(PKG, "demo/tiago_kitchen/pddl/domain.pddl")
PROBLEM = os.path.join(PKG, "demo/tiago_kitchen/pddl/both_cans_a_to_b.pddl")
MALFORMED = os.path.join(PKG, "test/data/pddl/malformed_domain.pddl")
UNSOLVABLE = os.path.join(PKG, "test/data/pddl/unsolvable_problem.pddl")
REDCAN = os.path.join(PKG, "demo/tiago_kitchen/pddl/redcan_a_to_b.pddl")
GOAL_OCCUPIED = os.path.join(PKG, "demo/tiago_kitchen/pddl/redcan_goal_occupied.pddl")
PATH_OR_TEXT = os.path.join(PKG, "test/data/pddl/path_or_text.tsv")
# A forall over 5 variables and 60 objects in the goal: 60^5 atoms to ground (a runaway request).
FAN_DOMAIN = ("(define (domain fan) (:requirements :adl) (:predicates (r ?a ?b ?c ?d ?e))"
              " (:action set :parameters (?a ?b ?c ?d ?e) :precondition () :effect (r ?a ?b ?c ?d ?e)))")
FAN_PROBLEM = ("(define (problem f) (:domain fan) (:objects " + " ".join(f"x{i}" for i in range(60)) +
               ") (:init) (:goal (forall (?a ?b ?c ?d ?e) (r ?a ?b ?c ?d ?e))))")


def fake_planner():
    """The client tests' fake task planner (test/python/client/fake_planner.py)."""
    spec = importlib.util.spec_from_file_location("fake_planner", os.path.join(PKG, "test/python/client/fake_planner.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def path_or_text_cases():
    """(kind, request field) of test/data/pddl/path_or_text.tsv, which ff's gtest reads too."""
    with open(PATH_OR_TEXT) as f:
        rows = [line.rstrip("\n").split("\t", 1) for line in f if line.strip() and not line.startswith("#")]
    return [(kind, value.replace("\\n", "\n").replace("\\t", "\t")) for kind, value in rows]


def validate(domain, problem, plan):
    """Re-simulates the plan with ff_validate; returns (valid, message)."""
    with tempfile.NamedTemporaryFile("w", suffix=".plan", delete=False) as f:
        f.write("".join(f"({step})\n" for step in plan))
    try:
        proc = subprocess.run([find_node("flextamp", "ff_validate")[0], domain, problem, f.name],
                              capture_output=True, text=True)
        return proc.returncode == 0, proc.stdout + proc.stderr
    finally:
        os.unlink(f.name)


class FFNodeTest(unittest.TestCase):
    # Issue 24, items 5 and 14.
    def test_a_time_limit_that_is_not_a_number_of_seconds_is_refused(self):
        for limit in (float("nan"), -1.0):
            res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=limit)
            self.assertFalse(res.success)
            self.assertEqual(res.status, "input-error")
            self.assertIn("time_limit must be a number of seconds >= 0", res.message)
        self.assertTrue(self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=0).success)

    def test_huge_and_unprintable_caller_text_is_quoted_short(self):
        res = self.plan_pddl(domain="/nonexistent/\x1b[2J" + "d" * 10_000_000, problem=PROBLEM)
        self.assertFalse(res.success)
        self.assertLess(len(res.message), 1100)
        self.assertNotIn("\x1b", res.message)
        self.assertIn("/nonexistent/?[2Jddd", res.message)


    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_ff_node")
        rospy.wait_for_service("/FFPlan", timeout=20)
        rospy.wait_for_service("/ff_node/PlanPDDL", timeout=20)
        cls.plan = rospy.ServiceProxy("/FFPlan", Plan, persistent=True)
        cls.plan_pddl = rospy.ServiceProxy("/ff_node/PlanPDDL", PlanPDDL, persistent=True)
        rospy.wait_for_service("/ff_node/DescribeDomain", timeout=20)
        cls.describe = rospy.ServiceProxy("/ff_node/DescribeDomain", DescribeDomain, persistent=True)

    def assert_good_plan(self):
        res = self.plan(problem=PROBLEM, domain=DOMAIN)
        self.assertTrue(res.response)
        self.assertEqual(res.plan[0], "PICK TIAGO REDCAN COUNTERA")
        valid, message = validate(DOMAIN, PROBLEM, res.plan)
        self.assertTrue(valid, message)

    def test_bad_requests_then_good_ones(self):
        self.assert_good_plan()
        self.assertFalse(self.plan(problem=PROBLEM, domain=MALFORMED).response)
        self.assertFalse(self.plan(problem=UNSOLVABLE, domain=DOMAIN).response)
        self.assertFalse(self.plan(problem="/nonexistent/problem.pddl", domain=DOMAIN).response)
        self.assert_good_plan()

    def test_rich_service_says_why(self):
        res = self.plan_pddl(domain=MALFORMED, problem=PROBLEM)
        self.assertFalse(res.success)
        self.assertIn("malformed_domain.pddl:6:19: predicate 'at' takes 2 argument(s), given 1", res.message)
        res = self.plan_pddl(domain=DOMAIN, problem=UNSOLVABLE)
        self.assertFalse(res.success)
        self.assertIn("problem proven unsolvable", res.message)
        res = self.plan_pddl(domain=DOMAIN, problem="/nonexistent/problem.pddl")
        self.assertIn("/nonexistent/problem.pddl: cannot open file", res.message)
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, search="dfs")
        self.assertIn("unknown search 'dfs'", res.message)

    def test_rich_service_takes_text_and_reports_timings(self):
        with open(DOMAIN) as d, open(PROBLEM) as p:
            res = self.plan_pddl(domain=d.read(), problem=p.read(), search="bfs", time_limit=10)
        self.assertTrue(res.success, res.message)
        self.assertEqual(len(res.plan), 7)
        self.assertGreater(res.evaluated_states, 0)
        self.assertGreaterEqual(res.search_time, 0)
        valid, message = validate(DOMAIN, PROBLEM, res.plan)
        self.assertTrue(valid, message)

    def test_excluded_actions_and_the_status(self):
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM)
        self.assertEqual(res.status, "solved")
        self.assertEqual(self.plan_pddl(domain=MALFORMED, problem=PROBLEM).status, "input-error")
        self.assertEqual(self.plan_pddl(domain=DOMAIN, problem=UNSOLVABLE).status, "unsolvable")
        for step in res.plan:  # each step excluded in turn: another valid plan without it, or none
            other = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, exclude=[step.lower()])
            if other.success:
                self.assertNotIn(step, other.plan)
                valid, message = validate(DOMAIN, PROBLEM, other.plan)
                self.assertTrue(valid, message)
            else:
                self.assertEqual(other.status, "unsolvable", other.message)

    def test_a_replan_uses_only_the_ground_actions_the_configuration_binds(self):
        # issue 25: with the move there excluded, ff went round by a counter C no <Move> binds
        config = read_config(os.path.join(PKG, "demo/tiago_kitchen/configs/1_redcan_a_to_b.xml"))
        planner = TaskPlanner(timeout=10)
        allowed = bound_steps(config, actions.HANDLERS, planner.describe(config.domain).actions)
        self.assertIn("MOVE TIAGO COUNTERB COUNTERA", allowed)   # the Move back, as the client binds it
        with open(REDCAN) as f:
            three_counters = f.read().replace("countera counterb - location", "countera counterb counterc - location")
        exclude = ["MOVE TIAGO COUNTERA COUNTERB"]
        around = planner(three_counters, DOMAIN, exclude=exclude)
        self.assertIn("MOVE TIAGO COUNTERA COUNTERC", around)
        self.assertLessEqual(set(planner(three_counters, DOMAIN, allowed=allowed)), set(allowed))
        res = self.plan_pddl(domain=DOMAIN, problem=three_counters, exclude=exclude, allowed=allowed)
        self.assertEqual(res.status, "unsolvable", res.message)

    def call_in_thread(self, **request):
        """Calls PlanPDDL on its own connection in a thread; returns (thread, results list)."""
        results = []

        def call():
            proxy = rospy.ServiceProxy("/ff_node/PlanPDDL", PlanPDDL)
            start = time.monotonic()
            res = proxy(**request)
            results.append((res, time.monotonic() - start))

        thread = threading.Thread(target=call, daemon=True)
        thread.start()
        return thread, results

    def test_file_contents_never_leak_into_messages(self):
        res = self.plan_pddl(domain="/etc/passwd", problem=PROBLEM)
        self.assertFalse(res.success)
        self.assertIn("/etc/passwd:1:1: does not look like PDDL", res.message)
        self.assertNotIn("root", res.message)

    def test_devices_and_fifos_are_refused_without_waiting(self):
        res = self.plan_pddl(domain=DOMAIN, problem="/dev/zero")
        self.assertIn("/dev/zero: is a character device, not a PDDL file", res.message)
        with tempfile.TemporaryDirectory() as tmp:
            fifo = os.path.join(tmp, "fifo")
            os.mkfifo(fifo)
            thread, results = self.call_in_thread(domain=DOMAIN, problem=fifo)
            thread.join(5)
            if thread.is_alive():  # unblock the node before failing
                os.close(os.open(fifo, os.O_RDWR))
                self.fail("ff_node waited on a FIFO")
            self.assertIn("is a FIFO", results[0][0].message)
        res = self.plan_pddl(domain=os.path.dirname(DOMAIN), problem=PROBLEM)
        self.assertIn("is a directory, not a PDDL file", res.message)

    def test_a_second_caller_is_served_while_a_runaway_request_is_cut_by_its_limit(self):
        runaway, runaway_result = self.call_in_thread(domain=FAN_DOMAIN, problem=FAN_PROBLEM, time_limit=4)
        time.sleep(0.5)
        start = time.monotonic()
        res = rospy.ServiceProxy("/ff_node/PlanPDDL", PlanPDDL)(domain=DOMAIN, problem=PROBLEM)
        self.assertTrue(res.success, res.message)
        self.assertLess(time.monotonic() - start, 3.0)
        self.assertTrue(runaway.is_alive(), "the runaway request should still be running")
        runaway.join(20)
        self.assertFalse(runaway.is_alive())
        res, seconds = runaway_result[0]
        self.assertFalse(res.success)
        self.assertRegex(res.message, r"(time limit of 4 s|memory limit of 512 MiB) reached while grounding")
        self.assertLess(seconds, 10)
        self.assert_good_plan()

    def test_callers_beyond_the_concurrent_plans_are_refused_politely(self):
        runaways = [self.call_in_thread(domain=FAN_DOMAIN, problem=FAN_PROBLEM, time_limit=3) for _ in range(2)]
        time.sleep(0.5)
        start = time.monotonic()
        res = rospy.ServiceProxy("/ff_node/PlanPDDL", PlanPDDL)(domain=DOMAIN, problem=PROBLEM)
        self.assertLess(time.monotonic() - start, 3.0)
        self.assertFalse(res.success)
        self.assertIn("busy: 2 plans are running", res.message)
        for thread, _ in runaways:
            thread.join(20)
        self.assert_good_plan()

    # Issue 20, item 2: ff tells the client what a domain declares.
    def test_the_client_learns_what_the_demo_domain_declares_as_its_tests_describe_it(self):
        self.assertEqual(TaskPlanner(timeout=10).describe(DOMAIN), fake_planner().KITCHEN)

    def test_describe_domain_gives_a_problems_initial_state(self):
        res = self.describe(domain=DOMAIN, problem=REDCAN)
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.init, ["(at tiago countera)", "(in redcan countera)", "(in greencan countera)", "(handempty)"])
        self.assertEqual(TaskPlanner(timeout=10).describe(DOMAIN, REDCAN).initial[1], ["in", "redcan", "countera"])
        self.assertEqual(self.describe(domain=DOMAIN).init, [])
        refused = self.describe(domain=DOMAIN, problem=MALFORMED)
        self.assertFalse(refused.success)
        self.assertIn("malformed_domain.pddl:", refused.message)

    def test_describe_domain_gives_types_unions_and_untyped_parameters_in_order(self):
        text = ("; untyped ?y, a union for ?x\n(define (domain e) (:requirements :typing) (:types a b - object c - a)"
                " (:predicates (p ?x - (either a b)) (q)) (:action go :parameters (?x - (either a b) ?y) :effect (q)))")
        res = self.describe(domain=text)
        self.assertTrue(res.success, res.message)
        self.assertEqual((res.name, res.message), ("e", "domain e: 1 actions, 2 predicates, 4 types"))
        self.assertEqual(list(zip(res.types, res.type_parents)), [("object", ""), ("a", "object"), ("b", "object"), ("c", "a")])
        self.assertEqual(list(zip(res.predicates, res.predicate_arities)), [("p", 1), ("q", 0)])
        self.assertEqual([(a.name, list(a.parameters), list(a.parameter_types)) for a in res.actions],
                         [("go", ["x", "y"], ["(either a b)", "object"])])
        self.assertEqual(TaskPlanner(timeout=10).describe(text),
                         Domain({"go": [("x", "(either a b)"), ("y", "object")]}, {"p": 1, "q": 0},
                                {"object": "", "a": "object", "b": "object", "c": "a"}))

    def test_a_domain_that_cannot_be_read_is_a_configuration_error_with_where(self):
        res = self.describe(domain=MALFORMED)
        self.assertFalse(res.success)
        self.assertIn("malformed_domain.pddl:6:19: predicate 'at' takes 2 argument(s), given 1", res.message)
        with self.assertRaisesRegex(ConfigError, r"/dev/zero: is a character device, not a PDDL file: only regular files are read \(the PDDL domain named"):
            TaskPlanner(timeout=10).describe("/dev/zero")

    # Issue 20, item 5: one rule for "PDDL text or a path", the cases ff's gtest checks too.
    def test_path_or_text_follows_the_one_rule(self):
        cases = path_or_text_cases()
        self.assertEqual(len(cases), 9)
        for kind, value in cases:
            res = self.describe(domain=value)
            if kind == "text":
                self.assertTrue(res.success, (value, res.message))
            else:
                self.assertFalse(res.success, value)
                self.assertIn("cannot open file", res.message)
        with tempfile.TemporaryDirectory() as tmp:  # a path that holds "(define" is a path
            path = os.path.join(tmp, "a (define (domain d)).pddl")
            shutil.copy(DOMAIN, path)
            self.assertTrue(self.plan_pddl(domain=path, problem=PROBLEM).success)
            self.assertTrue(self.describe(domain=path).success)

    # Issue 20, item 2: replanning is the original files plus the executed prefix and the learned facts.
    def test_the_prefix_and_the_facts_are_applied_before_the_search(self):
        first = self.plan_pddl(domain=DOMAIN, problem=GOAL_OCCUPIED)
        self.assertEqual(list(first.plan), ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERB", "PLACE TIAGO REDCAN COUNTERB"])
        rest = self.plan_pddl(domain=DOMAIN, problem=GOAL_OCCUPIED, prefix=first.plan[:2])
        self.assertEqual((rest.status, list(rest.plan)), ("solved", ["PLACE TIAGO REDCAN COUNTERB"]))
        # instance 6: counter B found occupied once the robot is there with the can
        res = self.plan_pddl(domain=DOMAIN, problem=GOAL_OCCUPIED, prefix=first.plan[:2], facts=["(OCCUPIED COUNTERB)"],
                             fact_steps=[2])
        self.assertEqual(res.status, "solved", res.message)
        self.assertIn("PICK TIAGO GLASSB COUNTERB", res.plan)
        valid, message = validate(DOMAIN, GOAL_OCCUPIED, list(first.plan[:2]) + list(res.plan))
        self.assertTrue(valid, message)  # (occupied) only forbids: a plan with it holds without it
        # learned before the pick, the fact is not what the pick deletes: the same (no fact_steps: all in the initial state)
        self.assertEqual(self.plan_pddl(domain=DOMAIN, problem=GOAL_OCCUPIED, prefix=first.plan[:2],
                                        facts=["(occupied counterb)"]).plan, res.plan)

    def test_a_prefix_or_facts_that_do_not_fit_the_task_are_input_errors(self):
        for request, message in [
                (dict(prefix=["MOVE TIAGO COUNTERB COUNTERA"]), "prefix step 0 (MOVE TIAGO COUNTERB COUNTERA): precondition does not hold"),
                (dict(facts=["(occupied kitchen)"]), "facts[0]:1:11: undefined object or constant 'kitchen'"),
                (dict(facts=["(occupied counterb)"], fact_steps=[0, 1]), "fact_steps has 2 entries for 1 facts"),
                (dict(facts=["(occupied counterb)"], fact_steps=[1]), "a fact is to hold after 1 prefix steps, and the prefix has 0")]:
            res = self.plan_pddl(domain=DOMAIN, problem=GOAL_OCCUPIED, **request)
            self.assertEqual((res.success, res.status), (False, "input-error"), request)
            self.assertIn(message, res.message)

    def test_huge_time_limits_mean_the_node_maximum(self):
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=1e300)
        self.assertTrue(res.success, res.message)
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=float("inf"))
        self.assertTrue(res.success, res.message)


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_ff_node", FFNodeTest)
