#!/usr/bin/python3
"""rostest of ff_node: good and bad requests through /FFPlan and ~PlanPDDL; the node stays usable."""
import os
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from roslib.packages import find_node

from flextamp.srv import Plan, PlanPDDL

PKG = rospkg.RosPack().get_path("flextamp")
DOMAIN = os.path.join(PKG, "demo/tiago_kitchen/pddl/domain.pddl")
PROBLEM = os.path.join(PKG, "demo/tiago_kitchen/pddl/both_cans_a_to_b.pddl")
MALFORMED = os.path.join(PKG, "test/data/pddl/malformed_domain.pddl")
UNSOLVABLE = os.path.join(PKG, "test/data/pddl/unsolvable_problem.pddl")
# A forall over 5 variables and 60 objects in the goal: 60^5 atoms to ground (a runaway request).
FAN_DOMAIN = ("(define (domain fan) (:requirements :adl) (:predicates (r ?a ?b ?c ?d ?e))"
              " (:action set :parameters (?a ?b ?c ?d ?e) :precondition () :effect (r ?a ?b ?c ?d ?e)))")
FAN_PROBLEM = ("(define (problem f) (:domain fan) (:objects " + " ".join(f"x{i}" for i in range(60)) +
               ") (:init) (:goal (forall (?a ?b ?c ?d ?e) (r ?a ?b ?c ?d ?e))))")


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

    def test_huge_time_limits_mean_the_node_maximum(self):
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=1e300)
        self.assertTrue(res.success, res.message)
        res = self.plan_pddl(domain=DOMAIN, problem=PROBLEM, time_limit=float("inf"))
        self.assertTrue(res.success, res.message)


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_ff_node", FFNodeTest)
