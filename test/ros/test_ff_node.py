#!/usr/bin/python3
"""rostest of ff_node: good and bad requests through /FFPlan and ~PlanPDDL; the node stays usable."""
import os
import subprocess
import tempfile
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


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_ff_node", FFNodeTest)
