#!/usr/bin/python3
"""rostest of the initial state from tf (issue 21, item 6), with test/initial_tf.test's detection
node (publish_frames.py): the red can seen on counter B, where the configurations put it on
counter A. The kitchen's instance 8 planned with --initial-from-tf starts from the detected poses
(the facts from the scene follow them, the task file begins with them, and its replay through
the motion server passes); the region check of instance 1 sees the detected can; frames missing
or not connected to the world are one error after the timeout."""
import math
import os
import re
import sys
import tempfile
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # test_tamp_demo.py itself, not catkin's relay of it

from flextamp.motion import MotionServer
from flextamp.poses import angle_between, from_axis_angle_pose
from flextamp.taskfile import read_task
from test_tamp_demo import CONFIGS, PKG, TaskFileChecks, run_client

# As test/initial_tf.test publishes them: x y z qx qy qz qw in world.
DETECTED = {"redcan": [0.45, 1.75, 0.905, 0, 0, 0.3420201433, 0.9396926208], "greencan": [0.78, -0.32, 0.905, 0, 0, 0, 1]}


def config(number, tmp, edit):
    """A kitchen instance copied into tmp with edit applied, its files found where they are."""
    original = next(c for c in CONFIGS if os.path.basename(c).startswith(f"{number}_"))
    with open(original) as f:
        text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
    path = os.path.join(tmp, os.path.basename(original))
    with open(path, "w") as f:
        f.write(edit(text))
    return path


def detected_redcan(text):
    """The red can's element given the detection node's frame, keeping its pose as written."""
    return text.replace('<Object name="REDCAN" kthname="redcan">', '<Object name="REDCAN" kthname="redcan" frame="redcan_detected">')


class InitialFromTfTest(TaskFileChecks, unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_initial_tf")
        cls.motion = MotionServer()

    def assertPose(self, pose, expected, what):
        """pose x y z ax ay az angle (as sent in float32) against x y z qx qy qz qw."""
        q = from_axis_angle_pose(pose)[3:]
        self.assertLess(math.dist(pose[:3], expected[:3]), 1e-6, f"{what}: {pose}")
        self.assertLess(angle_between(q, expected[3:]), 1e-6, f"{what}: {pose}")

    def test_instance_8_planned_from_where_tf_sees_the_cans(self):
        """Every object from tf: the red can by its frame="redcan_detected", the green can by the
        frame named after its kthname. The red can is on counter B already, so the facts from the
        scene put it there and only the green can is moved."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config(8, tmp, detected_redcan), out, "--initial-from-tf")
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("initial state from tf: <Object name=\"REDCAN\"> at (0.45, 1.75, 0.905) in 'world', frame 'redcan_detected'\n"
                          "initial state from tf: <Object name=\"GREENCAN\"> at (0.78, -0.32, 0.905) in 'world', frame 'greencan'\n",
                          result.stdout)
            self.assertIn("from the scene: (IN REDCAN COUNTERB) (IN GREENCAN COUNTERA) (HANDEMPTY)", result.stdout)
            plan = re.search(r"task plan \(.*\): (.*)", result.stdout).group(1)
            self.assertEqual(plan, "PICK TIAGO GREENCAN COUNTERA, MOVE TIAGO COUNTERA COUNTERB, PLACE TIAGO GREENCAN COUNTERB")
            objects, _ = read_task(out)
            self.assertEqual([name for name, _ in objects], ["redcan", "greencan"])
            for name, pose in objects:
                self.assertPose(pose, DETECTED[name], f"the task file's initial {name}")
            self.check_task_file(config(8, tmp, detected_redcan), out)
            self.assertPose(self.motion.object_pose("redcan"), DETECTED["redcan"], "the red can after the replay")

    def test_the_region_check_sees_the_detected_pose(self):
        """Instance 1's problem keeps the red can at counter A; tf sees it on counter B (its element
        gives only the frame): the disagreement is found before any motion."""
        with tempfile.TemporaryDirectory() as tmp:
            only_frame = lambda t: re.sub(r'<Object name="REDCAN" kthname="redcan">[^<]*</Object>',
                                          '<Object name="REDCAN" kthname="redcan" frame="redcan_detected"/>', t)
            out = os.path.join(tmp, "task.xml")
            result = run_client(config(1, tmp, only_frame), out)
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertRegex(result.stderr, r'1_redcan_a_to_b.xml:12: <Object name="REDCAN"> stands at \(0.45, 1.75, 0.905\), '
                                            r"[\d.]+ m from the robot's base at COUNTERB .* where the PDDL problem's "
                                            r"\(in redcan countera\) puts it")
            self.assertNotIn("[1/", result.stdout)
            self.assertFalse(os.path.isfile(out))

    def test_missing_frames_are_an_error_within_the_timeout(self):
        """The red can's frame named after it, which nobody publishes, and the green can's in
        another tree: one error, after --tf-timeout and not much later, naming each frame, its
        object, element and line, and the frames tf knows; no server asked, no task file."""
        with tempfile.TemporaryDirectory() as tmp:
            lonely = lambda t: t.replace('kthname="greencan">', 'kthname="greencan" frame="lonely_can">')
            out = os.path.join(tmp, "task.xml")
            start = time.monotonic()
            result = run_client(config(8, tmp, lonely), out, "--initial-from-tf", "--tf-timeout", "2")
            elapsed = time.monotonic() - start
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertTrue(2 <= elapsed < 12, elapsed)
            err = result.stderr
            self.assertIn("configuration error: the initial state from tf (2 of the objects' frames missing):\n", err)
            self.assertIn("8_any_can.xml:12: <Object name=\"REDCAN\"> (--initial-from-tf: frame 'redcan', named after its Kautham "
                          "name): frame 'redcan' did not arrive within 2 s: no transform to 'world' (tf2: canTransform: "
                          "source_frame redcan does not exist.)", err)
            self.assertIn("8_any_can.xml:13: <Object name=\"GREENCAN\"> (frame=\"lonely_can\"): frame 'lonely_can' did not arrive "
                          "within 2 s: no transform to 'world' (tf2: Could not find a connection between 'world' and "
                          "'lonely_can' because they are not part of the same tree.", err)
            known = re.search(r"known frames: (.*)", err).group(1).split(", ")
            self.assertLessEqual({"greencan", "lonely_can", "odom", "redcan_detected", "world"}, set(known))
            self.assertNotIn("task plan", result.stdout)
            self.assertFalse(os.path.isfile(out))


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_initial_tf", InitialFromTfTest)
