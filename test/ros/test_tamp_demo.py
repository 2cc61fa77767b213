#!/usr/bin/python3
"""rostest of the TAMP client on every kitchen instance, with an independent check of each task
file through the motion server, and of the client's errors on bad configurations."""
import glob
import os
import re
import subprocess
import tempfile
import unittest

import rospkg
import rospy
import rostest
from roslib.packages import find_node

from flextamp import srv
from flextamp.config import read_config
from flextamp.taskfile import read_task

PKG = rospkg.RosPack().get_path("flextamp")
CONFIGS = sorted(glob.glob(os.path.join(PKG, "demo/tiago_kitchen/configs/*.xml")))
CLIENT = [find_node("flextamp", "tamp_client.py")[0]]  # the first found: install space before the sources
# Where the PDDL locations are in the kitchen: x, y ranges of the counter tops, and their height.
REGIONS = {"COUNTERA": ((0.7, 1.3), (-0.6, 0.6)), "COUNTERB": ((-0.6, 0.6), (1.3, 1.9))}
COUNTER_TOP = 0.9
STEP = 0.02  # largest change of any value between consecutive configurations


def run_client(config, out):
    return subprocess.run(CLIENT + [config, "--out", out], capture_output=True, text=True, timeout=120)


class ClientErrorTests:
    """Each class of bad configuration: the stated message and exit status, nothing written."""

    def bad(self, edit, expected, status=2):
        with open(CONFIGS[0]) as f:
            text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
        with tempfile.TemporaryDirectory() as tmp:
            config = os.path.join(tmp, "bad.xml")
            with open(config, "w") as f:
                f.write(edit(text))
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out)
            self.assertEqual(result.returncode, status, result.stdout + result.stderr)
            self.assertIn(expected, result.stderr)
            self.assertFalse(os.path.exists(out))

    def test_missing_file(self):
        self.bad(lambda t: t.replace("redcan_a_to_b.pddl", "nothing.pddl"), "<pddlproblem> names 'pddl/nothing.pddl', not found")

    def test_mistyped_tag_has_its_line(self):
        self.bad(lambda t: t.replace("<Regioncontrols>", "<Regioncontrol>", 1).replace("</Regioncontrols>", "</Regioncontrol>", 1),
                 "bad.xml:")

    def test_plan_step_without_action_element(self):
        self.bad(lambda t: t.replace('region_to="COUNTERB"', 'region_to="COUNTERC"'),
                 "no action element <Move> with arguments TIAGO COUNTERA COUNTERB")

    def test_wrong_number_of_controls(self):
        self.bad(lambda t: re.sub(r"<Conf>([^<]*)</Conf>", lambda m: "<Conf>" + m.group(1) + " 0.5</Conf>", t, count=1),
                 "Conf: CheckCollision: config has 4 values; the control set")

    def test_unreachable_grasp_reports_every_candidate(self):
        far = lambda t: re.sub(r'(<Graspconf grasp="(\w+)">)[^<]*', lambda m: m.group(1) + "0 0 0 0.5 0.5 0.5 0.5 0.5 0.9", t)
        self.bad(far, "step 1 (PICK TIAGO REDCAN COUNTERA) failed; tried:", status=1)


class TampDemoTest(ClientErrorTests, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_tamp_demo")
        names = {"OpenProblem": srv.OpenProblem, "SetObstaclePos": srv.ObsPos, "GetObstaclePos": srv.ObsPos,
                 "SetRobotsConfig": srv.SetRobotsConfig, "CheckCollision": srv.CheckCollision,
                 "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink, "DetachObstacle": srv.DetachObstacle,
                 "GetLastError": srv.GetLastError}
        cls.call = {}
        for name, kind in names.items():
            rospy.wait_for_service("/kautham_node/" + name, timeout=30)
            cls.call[name] = rospy.ServiceProxy("/kautham_node/" + name, kind, persistent=True)

    def check_task_file(self, config_file, task_file):
        """Replays the task file: continuity, step size, collisions (carried objects attached),
        and the objects' final places against the PDDL goal."""
        config = read_config(config_file)
        objects, segments = read_task(task_file)
        self.assertTrue(self.call["OpenProblem"](problem=config.kautham, dir=[]).response)
        for name, pose in objects:
            self.assertTrue(self.call["SetObstaclePos"](obsname=name, setPos=pose).response)
        previous = None
        for k, s in enumerate(segments):
            self.assertGreaterEqual(len(s.rows), 2, f"segment {k}")
            if previous is not None:
                jump = max(abs(a - b) for a, b in zip(previous, s.rows[0]))
                self.assertLess(jump, 1e-3, f"segment {k} does not start where segment {k - 1} ended")
            if s.kind == "Transfer":
                self.assertTrue(self.call["SetRobotsConfig"](controls=s.rows[0]).response)
                self.assertTrue(self.call["AttachObstacle2RobotLink"](robot=s.robot, link=s.link, obs=s.obj).response,
                                self.call["GetLastError"]().message)
            for i, row in enumerate(s.rows):
                res = self.call["CheckCollision"](config=row)
                self.assertTrue(res.response, self.call["GetLastError"]().message)
                self.assertTrue(res.collisionFree, f"segment {k} ({s.kind}) configuration {i}: {res.msg}")
                if i:
                    self.assertLessEqual(max(abs(a - b) for a, b in zip(s.rows[i - 1], row)), STEP,
                                         f"segment {k} configurations {i - 1} and {i} are too far apart")
            if s.kind == "Transfer":
                self.assertTrue(self.call["SetRobotsConfig"](controls=s.rows[-1]).response)
                self.assertTrue(self.call["DetachObstacle"](obsname=s.obj).response)
            previous = s.rows[-1]
        with open(config.problem) as f:
            goal = f.read().split(":goal")[1]
        for obj, place in re.findall(r"\(in\s+(\w+)\s+(\w+)\)", goal, re.I):
            kautham = config.object_named(obj).kautham_name
            x, y, z = self.call["GetObstaclePos"](obsname=kautham, setPos=[]).getPos[:3]
            (x0, x1), (y0, y1) = REGIONS[place.upper()]
            self.assertTrue(x0 <= x <= x1 and y0 <= y <= y1, f"{obj} ends at ({x:.3f}, {y:.3f}), not on {place}")
            self.assertAlmostEqual(z, COUNTER_TOP, delta=0.03, msg=f"{obj} does not stand on {place}")

    def instance(self, number):
        config = next(c for c in CONFIGS if os.path.basename(c).startswith(f"{number}_"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("summary:", result.stdout)
            self.check_task_file(config, out)

    # rosunit counts unittest sub-tests as failures: one test per instance instead.
    def test_instance_1_redcan_a_to_b(self):
        self.instance(1)

    def test_instance_2_redcan_other_pose(self):
        self.instance(2)

    def test_instance_3_both_cans(self):
        self.instance(3)

    def test_instance_4_redcan_by_ik(self):
        self.instance(4)


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_tamp_demo", TampDemoTest)
