#!/usr/bin/python3
"""rostest of kautham_node: every group of services through rospy against the real node."""
import json
import math
import os
import subprocess
import sys
import threading
import time
import unittest

import rospkg
import rospy
import rostest

from roslib.packages import find_node

from flextamp import deadline, srv

PKG = rospkg.RosPack().get_path("flextamp")
DEMO = os.path.join(PKG, "demo/tiago_kitchen")
ARM = os.path.join(DEMO, "tiago_kitchen_arm_A.xml")
BASE = os.path.join(DEMO, "tiago_kitchen_base.xml")
# A mesh arm (test/data/kautham/real/make_fixtures.py): a palm and two fingers (COLLADA, STL), its
# right finger mimicking its left one, an Inventor can.
MESH_ARM = os.path.join(PKG, "test/data/kautham/real/arm_grasp.xml")
NS = "/kautham_node/"
SERVICES = {
    "OpenProblem": srv.OpenProblem, "CloseProblem": srv.CloseProblem, "ProblemOpened": srv.ProblemOpened,
    "SetPlannerByName": srv.SetPlannerByName, "SetPlannerParameter": srv.SetPlannerParameter, "SetQuery": srv.SetQuery,
    "SetInit": srv.SetInit, "SetGoal": srv.SetGoal, "Solve": srv.Solve, "GetPath": srv.GetPath,
    "PathDofNames": srv.PathDofNames, "SetRobotsConfig": srv.SetRobotsConfig, "SetRobControls": srv.SetRobControls,
    "SetRobControlsNoQuery": srv.SetRobControlsNoQuery, "SetObsControls": srv.SetObsControls,
    "CheckCollision": srv.CheckCollision, "SetObstaclePos": srv.ObsPos, "GetObstaclePos": srv.ObsPos,
    "SetRobotPos": srv.RobPos, "GetRobotPos": srv.RobPos, "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink,
    "DetachObstacle": srv.DetachObstacle, "AddObstacle": srv.AddObstacle, "RemoveObstacle": srv.RemoveObstacle,
    "FindIK": srv.FindIK, "GetLastPlanComputationTime": srv.GetLastPlanComputationTime,
    "GetObstaclesNames": srv.GetObstaclesNames, "GetLastError": srv.GetLastError,
    "FindLinkIK": srv.FindLinkIK, "GetLinkPose": srv.GetLinkPose, "LeaseScene": srv.LeaseScene,
    "Checkpoint": srv.Checkpoint, "Rollback": srv.Rollback, "PlanMotion": srv.PlanMotion, "GetShapes": srv.GetShapes,
}
# Another client, a node of its own: makes the calls given as (service, type name, request), prints
# each answer's (response, message or GetLastError).
OTHER_CALLER = """
import json, sys, rospy
from flextamp import srv
rospy.init_node("other_caller")
answers = []
for name, kind, request in json.loads(sys.argv[1]):
    r = rospy.ServiceProxy("/kautham_node/" + name, getattr(srv, kind))(**request)
    ok = getattr(r, "response", True)
    answers.append((bool(ok), getattr(r, "message", "") or rospy.ServiceProxy("/kautham_node/GetLastError", srv.GetLastError)().message))
print(json.dumps(answers))
"""


def other_caller(*calls):
    out = subprocess.run([sys.executable, "-c", OTHER_CALLER, json.dumps(calls)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)
ARM_INIT = [0, 0.0208, 0.0854, 0.6807, 0.9973, 0.3884, 0.2707, 0.5, 0.5]
BASE_A = [0.541667, 0.5, 0.0]           # base at counter A
BASE_B = [0.5, 0.641667, 0.25]          # at counter B, turned to face it
BASE_A_FORWARD = [0.566667, 0.5, 0.0]   # 15 cm closer to counter A


class KauthamNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_kautham_node")
        cls.call = {}
        for name, kind in SERVICES.items():
            rospy.wait_for_service(NS + name, timeout=30)
            cls.call[name] = rospy.ServiceProxy(NS + name, kind, persistent=True)

    def open(self, problem):
        self.assertTrue(self.call["OpenProblem"](problem=problem, dir=[]).response, self.last_error())

    def last_error(self):
        return self.call["GetLastError"]().message

    def assert_fails(self, response, reason):
        self.assertFalse(response)
        self.assertIn(reason, self.last_error())

    def query(self, problem=ARM):
        with open(problem) as f:
            text = f.read()
        init = [float(x) for x in text.split("<Init>")[1].split("</Init>")[0].split()]
        goal = [float(x) for x in text.split("<Goal>")[1].split("</Goal>")[0].split()]
        return init, goal

    def test_query_path_and_collision_recheck(self):
        self.open(ARM)
        self.assertTrue(self.call["ProblemOpened"]().response)
        init, goal = self.query()
        self.assertTrue(self.call["SetQuery"](init=init, goal=goal).response, self.last_error())
        rows = self.call["GetPath"]().response
        self.assertGreaterEqual(len(rows), 2)
        names = self.call["PathDofNames"]().dofnames
        self.assertEqual(len(names), 24)  # 7 for the base pose + 17 joints
        self.assertEqual(names[7 + 13], "tiago/arm_tool_link")
        for row in rows:
            self.assertEqual(len(row.v), 24)
            res = self.call["CheckCollision"](config=row.v)
            self.assertTrue(res.response, self.last_error())
            self.assertTrue(res.collisionFree, res.msg)
        self.assertGreater(self.call["GetLastPlanComputationTime"]().time, 0)
        # The path's ends are the query (rows hold joint values; controls equal soft-limit fractions).
        self.assertAlmostEqual(rows[0].v[7 + 4], 0.0, places=5)  # torso down

    # Issue 25, item 7: a URDF <mimic> joint moves with its leader, in GetPath's rows and in the
    # joint states; a control file that moves it otherwise is warned of (the mimic wins).
    def test_a_mimic_finger_moves_with_its_leader_in_paths_and_joint_states(self):
        from rosgraph_msgs.msg import Log
        from sensor_msgs.msg import JointState
        gripper, travel = 6, 0.045  # the gripper control; each finger's travel (m)
        self.open(MESH_ARM)
        init, _ = self.query(MESH_ARM)
        goal = list(init)
        goal[gripper], goal[0] = 0.3, init[0] + 0.05
        self.assertTrue(self.call["SetRobControls"](controls="controls/arm_mimic.cntr", init=init, goal=goal).response, self.last_error())
        names = list(self.call["PathDofNames"]().dofnames)
        left, right = names.index("arm/left_finger"), names.index("arm/right_finger")
        rows = self.call["GetPath"]().response
        self.assertGreaterEqual(len(rows), 2, self.last_error())
        for row in rows:
            self.assertAlmostEqual(row.v[right], row.v[left], places=6)
        self.assertAlmostEqual(rows[0].v[right], init[gripper] * travel, places=6)
        self.assertAlmostEqual(rows[-1].v[right], goal[gripper] * travel, places=6)

        states = []
        subscriber = rospy.Subscriber("/joint_states", JointState, states.append)
        self.addCleanup(subscriber.unregister)
        wide_open = list(init)
        wide_open[gripper] = 1.0

        def right_finger_opened():
            """The right finger in the first joint state with the left one open, after SetRobotsConfig."""
            del states[:]
            self.assertTrue(self.call["SetRobotsConfig"](controls=wide_open).response, self.last_error())
            deadline_at = time.monotonic() + 10
            while time.monotonic() < deadline_at:
                for m in list(states):
                    position = dict(zip(m.name, m.position))
                    if abs(position.get("left_finger_joint", 0) - travel) < 1e-6:
                        return position["right_finger_joint"]
                time.sleep(0.05)
            self.fail("no joint state with the gripper open")

        self.assertAlmostEqual(right_finger_opened(), travel, places=6)

        logged = []
        log = rospy.Subscriber("/rosout", Log, lambda m: m.name == "/kautham_node" and logged.append(m.msg))
        self.addCleanup(log.unregister)
        time.sleep(1)
        against = os.path.join(os.environ.get("ROS_HOME", "/tmp"), "arm_against_mimic.cntr")
        with open(os.path.join(PKG, "test/data/kautham/real/controls/arm_mimic.cntr")) as f:
            text = f.read().replace('<DOF name="arm/left_finger" value="1"/>',
                                    '<DOF name="arm/left_finger" value="1"/><DOF name="arm/right_finger" value="-1"/>')
        with open(against, "w") as f:
            f.write(text)
        self.assertTrue(self.call["SetRobControlsNoQuery"](controls=against).response, self.last_error())
        expected = f"kautham_node: SetRobControlsNoQuery: {against}: DOF 'arm/right_finger' is driven against its URDF <mimic>"
        deadline_at = time.monotonic() + 5
        while not [m for m in logged if m.startswith(expected)] and time.monotonic() < deadline_at:
            time.sleep(0.1)
        self.assertTrue([m for m in logged if m.startswith(expected)], logged[-5:])
        self.assertAlmostEqual(right_finger_opened(), travel, places=6, msg="the mimic, not the file's -1")

    def test_attach_then_detach_changes_collisions(self):
        self.open(BASE)
        can = [0.63, 0.0, 0.7, 0, 0, 1, 0]
        self.assertTrue(self.call["SetObstaclePos"](obsname="redcan", setPos=can).response, self.last_error())
        self.assertTrue(self.call["SetRobotsConfig"](controls=BASE_A).response)
        self.assertTrue(self.call["CheckCollision"](config=BASE_A_FORWARD).collisionFree)
        self.assertTrue(self.call["AttachObstacle2RobotLink"](robot=0, link=0, obs="redcan").response, self.last_error())
        res = self.call["CheckCollision"](config=BASE_A_FORWARD)
        self.assertFalse(res.collisionFree)
        self.assertEqual(res.collidedObs, "counterA")
        self.assertIn("redcan (attached) collides with counterA", res.msg)
        self.assertTrue(self.call["DetachObstacle"](obsname="redcan").response, self.last_error())
        self.assertTrue(self.call["CheckCollision"](config=BASE_A_FORWARD).collisionFree)

    def test_rollback_puts_the_carried_can_and_the_base_back(self):
        self.open(BASE)
        can = [0.63, 0.0, 0.7, 0, 0, 1, 0]
        self.assertTrue(self.call["SetObstaclePos"](obsname="redcan", setPos=can).response, self.last_error())
        self.assertTrue(self.call["SetRobotsConfig"](controls=BASE_A).response)
        self.assertTrue(self.call["AttachObstacle2RobotLink"](robot=0, link=0, obs="redcan").response, self.last_error())
        at_a = self.call["GetRobotPos"](index=0, setPos=[]).getPos
        carrying = self.call["Checkpoint"]()
        self.assertGreaterEqual(carrying.response, 0, carrying.message)
        self.assertTrue(self.call["DetachObstacle"](obsname="redcan").response, self.last_error())
        self.assertTrue(self.call["SetObstaclePos"](obsname="redcan", setPos=[2.0, 2.0, 0.7, 0, 0, 1, 0]).response)
        self.assertTrue(self.call["SetRobotsConfig"](controls=BASE_B).response)
        self.assertTrue(self.call["Rollback"](id=carrying.response).response, self.last_error())
        got = self.call["GetObstaclePos"](obsname="redcan", setPos=[]).getPos
        for a, b in zip(got[:3], can[:3]):
            self.assertAlmostEqual(a, b, delta=1e-5)
        self.assertAlmostEqual(got[6], 0, delta=1e-5)  # not turned (whatever axis a zero angle is given)
        res = self.call["CheckCollision"](config=BASE_A_FORWARD)  # carried again: it hits the counter
        self.assertIn("redcan (attached) collides with counterA", res.msg)
        for a, b in zip(self.call["GetRobotPos"](index=0, setPos=[]).getPos, at_a):
            self.assertAlmostEqual(a, b, delta=1e-6)
        r = self.call["Rollback"](id=carrying.response + 1)
        self.assertFalse(r.response)
        self.assertEqual(r.message, f"Rollback: no checkpoint {carrying.response + 1} (ids 0 to {carrying.response})")
        self.open(BASE)
        self.assert_fails(self.call["Rollback"](id=carrying.response).response, "none taken since the problem was opened")

    def test_obstacle_and_robot_pose_round_trips(self):
        self.open(ARM)
        axis = [0.0, 0.6, 0.8]
        pose = [0.31, 1.42, 0.9] + axis + [0.7]
        self.assertTrue(self.call["SetObstaclePos"](obsname="glassB", setPos=pose).response, self.last_error())
        got = self.call["GetObstaclePos"](obsname="glassB", setPos=[]).getPos
        for a, b in zip(got, pose):
            self.assertAlmostEqual(a, b, delta=1e-5)
        self.assertIn("glassB", self.call["GetObstaclesNames"]().obsnames)
        robot = self.call["GetRobotPos"](index=0, setPos=[]).getPos
        self.assertAlmostEqual(robot[0], 0.25, delta=1e-4)  # at counter A
        self.assertAlmostEqual(robot[6], 1.0, delta=1e-5)

    def test_switch_control_files_and_plan_again(self):
        self.open(ARM)
        self.assertTrue(self.call["SetRobControls"](controls="controls/base.cntr", init=BASE_A, goal=BASE_B).response,
                        self.last_error())
        rows = self.call["GetPath"]().response
        self.assertGreaterEqual(len(rows), 2)
        self.assertAlmostEqual(rows[-1].v[1], 0.85, delta=1e-3)  # at counter B
        self.assertTrue(self.call["SetRobControlsNoQuery"](controls="controls/arm_counterA.cntr").response)
        init, goal = self.query()
        self.assertTrue(self.call["SetQuery"](init=init, goal=goal).response, self.last_error())
        self.assertTrue(self.call["Solve"]().response, self.last_error())

    def test_plan_motion_is_a_motion_in_one_request_at_full_precision(self):
        self.open(ARM)
        r = self.call["PlanMotion"](controls="controls/base.cntr", init=BASE_A, goal=BASE_B)
        self.assertTrue(r.response, r.message)
        self.assertEqual(r.columns, len(self.call["PathDofNames"]().dofnames))
        rows = [r.rows[k:k + r.columns] for k in range(0, len(r.rows), r.columns)]
        self.assertGreaterEqual(len(rows), 2)
        self.assertGreater(r.planning_time, 0)
        for row in rows[::10] + rows[-1:]:
            res = self.call["CheckCollision"](config=row)
            self.assertTrue(res.collisionFree, res.msg)
        # Full precision: the end row is the goal's own, not a float32 of it.
        self.assertAlmostEqual(rows[-1][1], 0.85, delta=1e-3)
        self.assertNotEqual(rows[-1][1], float(__import__("numpy").float32(rows[-1][1])))
        # The robots are left at the goal, under the control file asked for.
        at_goal = self.call["GetRobotPos"](index=0, setPos=[]).getPos
        self.assertAlmostEqual(at_goal[1], rows[-1][1], delta=1e-5)
        self.assertTrue(self.call["CheckCollision"](config=BASE_A).response, "base.cntr in use")
        # Refusals say why; the robots stay where they were.
        r = self.call["PlanMotion"](controls="controls/none.cntr", init=BASE_A, goal=BASE_B)
        self.assertFalse(r.response)
        self.assertIn("PlanMotion: ", r.message)
        self.assertIn("none.cntr", r.message)
        r = self.call["PlanMotion"](controls="", init=BASE_A, goal=BASE_A_FORWARD + [0.0])
        self.assertFalse(r.response)
        self.assertIn("goal has 4 values; the control set", r.message)
        self.assertAlmostEqual(self.call["GetRobotPos"](index=0, setPos=[]).getPos[1], at_goal[1], delta=1e-6)

    def link_pose(self, link, config):
        res = self.call["GetLinkPose"](robot=0, link=link, config=config)
        self.assertTrue(res.response, self.last_error())
        return list(res.pose)

    def assert_reaches(self, link, conf, target):
        reached = self.link_pose(link, conf)
        self.assertLess(math.dist(reached[:3], target[:3]), 2e-3, (reached, target))
        dot = abs(sum(a * b for a, b in zip(reached[3:], target[3:])))
        self.assertGreater(dot, math.cos(0.02 / 2), (reached, target))  # within 0.02 rad
        res = self.call["CheckCollision"](config=conf)
        self.assertTrue(res.collisionFree, res.msg)

    def test_find_ik_reaches_the_pose_it_is_given(self):
        self.open(ARM)
        init, goal = self.query()
        # A pose the tool reaches: where it is at the query's goal.
        target = self.link_pose("arm_tool_link", goal)
        res = self.call["FindLinkIK"](pos=target, robIndx=0, link="arm_tool_link", conf=init, time_limit=5)
        self.assertTrue(res.response, self.last_error())
        self.assertEqual(res.link, "arm_tool_link")
        self.assertEqual(len(res.conf), 9)
        self.assert_reaches("arm_tool_link", res.conf, target)
        # Kautham's FindIK places the problem's IK link; FindLinkIK with no link says which that is.
        default = self.call["FindLinkIK"](pos=target, robIndx=0, link="", conf=init, time_limit=0.05).link
        self.assertTrue(default, self.last_error())
        target = self.link_pose(default, goal)
        res = self.call["FindIK"](pos=target, robIndx=0, armType=False, maintSameWrist=False, conf=init)
        self.assertTrue(res.response, self.last_error())
        self.assert_reaches(default, res.conf, target)
        self.assert_fails(self.call["FindIK"](pos=[0, 0, 5, 0, 0, 0, 1], robIndx=0, armType=False, maintSameWrist=False,
                                              conf=init).response, "no IK solution")

    def test_get_link_pose_names_the_index_measures_the_grip_and_lists_the_links(self):
        # issue 25, items 1 and 9
        self.open(ARM)
        init, goal = self.query()
        res = self.call["GetLinkPose"](robot=0, link="arm_tool_link", config=init, obstacle="")
        self.assertEqual((res.index, res.gap), (14, 0.0))
        near = self.call["GetLinkPose"](robot=0, link="14", config=init, obstacle="redcan")
        self.assertTrue(near.response, self.last_error())
        self.assertGreater(near.gap, 0.1)   # the arm folded, the gripper away from the can
        wrong = self.call["GetLinkPose"](robot=0, link="arm_tol_link", config=init, obstacle="")
        self.assertFalse(wrong.response)
        self.assertIn("has no link 'arm_tol_link' (its links, by index: 0 base_link, 1 ", wrong.message)
        self.assertIn("14 arm_tool_link", wrong.message)
        self.assert_fails(self.call["GetLinkPose"](robot=0, link="14", config=init, obstacle="bluecan").response, "bluecan")

    def test_get_shapes_answers_the_geometry_of_an_obstacle_and_of_a_link_and_names_what_is_not_there(self):
        # issue 21: what the client computes grasps and placements from. Each mesh's vertices and
        # triangles follow the previous mesh's, its triangles counting from its own first vertex.
        self.open(MESH_ARM)
        can = self.call["GetShapes"](robot=-1, name="can", config=[])
        self.assertTrue(can.response, can.message)
        self.assertEqual((list(can.links), list(can.kinds), list(can.poses)), (["body"], ["mesh"], [0, 0, 0, 0, 0, 0, 1]))
        [nv], [nt] = can.vertex_counts, can.triangle_counts
        self.assertEqual((len(can.vertices), len(can.triangles)), (3 * nv, 3 * nt))
        self.assertLess(max(can.triangles), nv)
        z = can.vertices[2::3]
        x = can.vertices[0::3]
        # The fixture's can: 66 mm across, 122 mm high, its frame at the middle of its bottom.
        self.assertAlmostEqual(min(z), 0, delta=1e-4)
        self.assertAlmostEqual(max(z), 0.122, delta=1e-4)
        self.assertAlmostEqual(max(x) - min(x), 0.066, delta=1e-4)
        folded = [0.724137931, 0.375, 0.942307692, 0.634615385, 0.5, 0.5, 0.8]   # the query's Init
        palm = self.call["GetShapes"](robot=0, name="gripper_palm", config=folded)
        self.assertTrue(palm.response, palm.message)
        self.assertEqual(list(palm.links), ["gripper_palm", "left_finger", "right_finger"])
        meshes, v0, t0 = [], 0, 0
        for nv, nt in zip(palm.vertex_counts, palm.triangle_counts):
            vertices = [tuple(palm.vertices[3 * k:3 * k + 3]) for k in range(v0, v0 + nv)]
            triangles = palm.triangles[3 * t0:3 * (t0 + nt)]
            self.assertLess(max(triangles), nv)
            meshes.append(sorted(tuple(vertices[i] for i in triangles[3 * k:3 * k + 3]) for k in range(nt)))
            v0, t0 = v0 + nv, t0 + nt
        self.assertEqual((3 * v0, 3 * t0), (len(palm.vertices), len(palm.triangles)))
        self.assertEqual(meshes[1], meshes[2])   # both fingers are the one STL
        self.assertNotEqual(meshes[0], meshes[1])
        # The fingers 41 mm in front of the palm, each 10 mm + its joint's travel off its middle
        # (config is float32: 0.8 to 6e-8).
        q = 0.045 * folded[6]
        self.assertEqual(list(palm.joint_links), ["left_finger", "right_finger"])
        self.assertEqual(list(palm.joint_types), ["prismatic", "prismatic"])
        self.assertEqual(list(palm.joint_limits), [0, 0.045, 0, 0.045])
        for k, side in enumerate((1, -1)):
            self.assertEqual([round(a, 9) for a in palm.joint_axes[3 * k:3 * k + 3]], [0, side, 0])
            self.assertAlmostEqual(palm.joint_values[k], q, delta=1e-8)
            for got, expected in zip(palm.poses[7 * (k + 1):7 * (k + 1) + 3], (0, side * (0.01 + q), 0.041)):
                self.assertAlmostEqual(got, expected, delta=1e-8)
        # The kitchen's red can is a cylinder; the TIAGo's tool link holds the gripper and its fingers.
        self.open(ARM)
        init, _ = self.query()
        redcan = self.call["GetShapes"](robot=-1, name="redcan", config=[])
        self.assertEqual((list(redcan.kinds), list(redcan.sizes), list(redcan.poses)),
                         (["cylinder"], [0.03, 0.11, 0], [0, 0, 0.055, 0, 0, 0, 1]))
        tool = self.call["GetShapes"](robot=0, name="arm_tool_link", config=init)
        self.assertEqual(list(tool.joint_links), ["gripper_link", "gripper_right_finger_link", "gripper_left_finger_link"])
        self.assertEqual(list(tool.joint_types), ["fixed", "prismatic", "prismatic"])
        self.assertEqual((len(tool.kinds), set(tool.kinds), sum(tool.vertex_counts), len(tool.vertices)), (4, {"box"}, 0, 0))
        # What is not there is refused by name, with what is.
        wrong = self.call["GetShapes"](robot=-1, name="bluecan", config=[])
        self.assertFalse(wrong.response)
        self.assertEqual((list(wrong.kinds), list(wrong.joint_links)), ([], []))
        self.assertIn("GetShapes: unknown obstacle 'bluecan' (known: counterA, counterB, redcan, greencan", wrong.message)
        self.assertEqual(wrong.message, self.last_error())
        wrong = self.call["GetShapes"](robot=0, name="gripper_thumb_link", config=init)
        self.assertFalse(wrong.response)
        self.assertIn("has no link 'gripper_thumb_link' (its links, by index: 0 base_link, ", wrong.message)
        self.assert_fails(self.call["GetShapes"](robot=2, name="arm_tool_link", config=init).response, "no robot 2")

    def test_a_path_after_an_obstacle_moves_onto_it_is_planned_again(self):
        self.open(BASE)
        self.assertTrue(self.call["SetQuery"](init=BASE_A, goal=BASE_B).response, self.last_error())
        self.assertTrue(self.call["Solve"]().response, self.last_error())
        rows = self.call["GetPath"]().response
        middle = rows[len(rows) // 2].v
        box = [middle[0], middle[1], 0.3, 0, 0, 1, 0]
        self.assertTrue(self.call["SetObstaclePos"](obsname="glassB", setPos=box).response, self.last_error())
        self.assertFalse(self.call["CheckCollision"](config=middle).collisionFree, "the glass blocks the old path")
        after = self.call["GetPath"]().response
        if not after:
            self.assertIn("GetPath", self.last_error())  # a clear failure, not the old path
        for row in after:
            res = self.call["CheckCollision"](config=row.v)
            self.assertTrue(res.collisionFree, res.msg)

    def test_robot_pose_follows_set_robot_pos(self):
        self.open(ARM)
        init, _ = self.query()  # where the robots stand after OpenProblem
        moved = self.call["SetRobotPos"](index=0, setPos=[1, 2, 0, 0, 0, 0, 1])
        self.assertTrue(moved.response, self.last_error())
        after = self.call["GetRobotPos"](index=0, setPos=[]).getPos
        self.assertEqual(list(moved.getPos), list(after))
        # The base where the core's parametrisation puts it for the same controls from the new Home.
        base = self.call["SetRobotsConfig"](controls=init).config[0].base
        expected = [base.position.x, base.position.y, base.position.z,
                    base.orientation.x, base.orientation.y, base.orientation.z, base.orientation.w]
        for a, b in zip(after, expected):
            self.assertAlmostEqual(a, b, delta=1e-5)

    def test_bad_requests_are_refused_and_explained(self):
        self.call["CloseProblem"]()
        self.assertFalse(self.call["ProblemOpened"]().response)
        self.assert_fails(self.call["SetQuery"](init=[0.5], goal=[0.5]).response, "no problem is open")
        self.assert_fails(self.call["OpenProblem"](problem="/nonexistent.xml", dir=[]).response, "cannot open problem file")
        self.open(ARM)
        init, goal = self.query()
        self.assert_fails(self.call["SetQuery"](init=init[:3], goal=goal).response, "init has 3 values")
        self.assert_fails(self.call["SetQuery"](init=init[:-1] + [math.nan], goal=goal).response, "not a finite number")
        self.assert_fails(self.call["SetQuery"](init=init[:-1] + [1.5], goal=goal).response, "expected a value in [0, 1]")
        colliding = [0.0, 0.5, 0.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
        if not self.call["CheckCollision"](config=colliding).collisionFree:
            self.assert_fails(self.call["SetQuery"](init=colliding, goal=goal).response, "init configuration is in collision")
        self.assert_fails(self.call["SetPlannerByName"](name="omplMagic").response, "unknown planner 'omplMagic' (known:")
        self.assert_fails(self.call["SetPlannerParameter"](parameter="_Max Planning Time", value="x").response, "expected a number")
        self.assert_fails(self.call["DetachObstacle"](obsname="spoon").response, "unknown obstacle 'spoon' (known:")
        self.assert_fails(self.call["AttachObstacle2RobotLink"](robot=3, link=0, obs="redcan").response, "no robot 3")
        self.assert_fails(self.call["AttachObstacle2RobotLink"](robot=0, link=99, obs="redcan").response, "no link 99")
        self.assert_fails(self.call["AttachObstacle2RobotLink"](robot=0, link=4294967310, obs="redcan").response,
                          "no link 4294967310")
        self.assert_fails(self.call["AttachObstacle2RobotLink"](robot=4294967296, link=0, obs="redcan").response,
                          "no robot 4294967296")
        self.assert_fails(self.call["SetObstaclePos"](obsname="redcan", setPos=[1, 2]).response, "setPos needs 7 values")
        # A zero axis is no rotation, as Kautham reads it (a warning when the angle is not 0).
        self.assertTrue(self.call["SetObstaclePos"](obsname="redcan", setPos=[1, 2, 0, 0, 0, 0, 1]).response, self.last_error())
        self.assertAlmostEqual(self.call["GetObstaclePos"](obsname="redcan", setPos=[]).getPos[6], 0, delta=1e-6)
        self.assert_fails(self.call["SetRobControlsNoQuery"](controls="controls/missing.cntr").response, "not found")
        self.assert_fails(self.call["CheckCollision"](config=[0.5] * 5).response, "config has 5 values")
        self.assertEqual(self.call["AddObstacle"](obsname="models/nothing.urdf", scale=1, home=[0] * 7).response, -1)
        self.assert_fails(self.call["SetObsControls"](controls="x.cntr", initObs=[]).response, "file 'x.cntr' not found")
        failed = self.call["FindLinkIK"](pos=[0, 0, 5, 0, 0, 0, 1], robIndx=0, link="arm_tool_link", conf=[], time_limit=0.05)
        self.assertFalse(failed.response)
        self.assertEqual(failed.message, self.last_error())  # the reason in the answer itself
        # ... and after all that, good requests work.
        self.assertTrue(self.call["SetQuery"](init=init, goal=goal).response, self.last_error())
        self.assertGreaterEqual(len(self.call["GetPath"]().response), 2)
        index = self.call["AddObstacle"](obsname="models/glass.urdf", scale=1, home=[0.5, -1.0, 0, 0, 0, 1, 0]).response
        self.assertGreaterEqual(index, 0, self.last_error())
        self.assertTrue(self.call["RemoveObstacle"](obsname="glass").response, self.last_error())

    def test_every_kautham_service_is_served_or_refused_with_a_reason(self):
        served = {"OpenProblemStream": srv.OpenProblemStream, "SetRobControlsStream": srv.SetRobControlsStream,
                  "SetDefaultRobControls": srv.SetDefaultRobControls, "SetObsControlsStream": srv.SetObsControlsStream,
                  "SetInitObs": srv.SetInitObs, "SetObstaclesConfig": srv.SetObstaclesConfig,
                  "SetFixedObsControls": srv.SetFixedObsControls, "GetRobotHomePos": srv.RobPos, "Connect": srv.Connect,
                  "GetNumVertices": srv.GetNumVertices, "GetNumEdges": srv.GetNumEdges, "ClearSampleSet": srv.ClearSampleSet,
                  "SetPlanner": srv.SetPlanner, "SetPlannerStream": srv.SetPlannerStream, "LoadObstacles": srv.LoadObstacles,
                  "AddRobot": srv.AddRobot, "RemoveRobot": srv.RemoveRobot, "LoadRobots": srv.LoadRobots,
                  "VisualizeScene": srv.VisualizeScene}
        proxy = {}
        for name, kind in served.items():
            rospy.wait_for_service(NS + name, timeout=5)
            proxy[name] = rospy.ServiceProxy(NS + name, kind)
        with open(ARM) as f:
            text = f.read()
        self.assertTrue(proxy["OpenProblemStream"](problem=text.replace('"models/', '"' + DEMO + '/models/')
                                                   .replace('"controls/', '"' + DEMO + '/controls/')).response, self.last_error())
        init, goal = self.query()
        self.assertTrue(self.call["SetQuery"](init=init, goal=goal).response, self.last_error())
        self.assertTrue(self.call["Solve"]().response, self.last_error())
        self.assertGreater(proxy["GetNumVertices"]().num, 1)
        self.assertTrue(proxy["ClearSampleSet"]().response)
        self.assertTrue(proxy["Connect"](sample1=init, sample2=init).response, self.last_error())
        home = proxy["GetRobotHomePos"](index=0, setPos=[]).getPos
        self.assertEqual(list(home), [0, 0, 0, 0, 0, 0, 1])
        self.assertTrue(proxy["SetPlannerStream"](planner="<Planner><Parameters><Name>omplRRT</Name>"
                                                  "<Parameter name=\"Goal Bias\">0.1</Parameter></Parameters></Planner>").response,
                        self.last_error())
        self.assertTrue(self.call["Solve"]().response, self.last_error())
        with open(os.path.join(DEMO, "controls/base.cntr")) as f:
            base = f.read()
        self.assertTrue(proxy["SetRobControlsStream"](controls=base, init=BASE_A, goal=BASE_B).response, self.last_error())
        # One default control per moving DOF: X and Y (Z is fixed) and the 12 joints that move; the
        # base in a corner of the kitchen, away from the counters.
        corner = [0.0, 0.0] + [0.5] * 12
        self.assertTrue(proxy["SetDefaultRobControls"](init=corner, goal=corner).response, self.last_error())
        self.assertTrue(proxy["SetFixedObsControls"]().response, self.last_error())
        self.assertFalse(proxy["SetInitObs"](initObs=[0.5]).response)
        self.assertIn("obstacle controls has 1 values", self.last_error())
        for name in ("AddRobot", "RemoveRobot", "LoadRobots"):  # VisualizeScene: test_rviz.py
            request = served[name]._request_class()
            self.assertIn(proxy[name](request).response, (False, -1), name)
            self.assertIn(name + ": not supported: ", self.last_error())

    def test_a_client_of_another_package_with_kauthams_fields(self):
        # Existing Kautham clients use type kautham/CheckCollision: same fields, same md5sum.
        class Request(srv.CheckCollisionRequest):
            _type = "kautham/CheckCollisionRequest"

        class Response(srv.CheckCollisionResponse):
            _type = "kautham/CheckCollisionResponse"

        class KauthamCheckCollision:
            _type = "kautham/CheckCollision"
            _md5sum = srv.CheckCollision._md5sum
            _request_class = Request
            _response_class = Response

        self.open(ARM)
        proxy = rospy.ServiceProxy(NS + "CheckCollision", KauthamCheckCollision)
        res = proxy(Request(config=ARM_INIT))
        self.assertTrue(res.response)
        self.assertTrue(res.collisionFree, res.msg)

    # Issue 24, item 1: two clients on one node.
    def test_a_scene_lease_refuses_other_callers_changes_and_a_lapsed_one_is_never_taken_for_held(self):
        self.open(ARM)
        self.addCleanup(lambda: self.call["LeaseScene"](release=True, idle_time=0))
        lease = self.call["LeaseScene"](release=False, idle_time=6)  # outlasts starting another node under load
        self.assertTrue(lease.response, lease.message)
        self.assertEqual((lease.holder, lease.idle_time), ("/test_kautham_node", 6))
        pose = list(self.call["GetObstaclePos"](obsname="redcan", setPos=[]).getPos)
        moved = pose[:2] + [pose[2] + 0.3] + pose[3:]
        self.assert_fails(self.call["SetObstaclePos"](obsname="nothing", setPos=pose).response, "unknown obstacle 'nothing'")
        (refused, why), (read, _) = other_caller(("SetObstaclePos", "ObsPos", {"obsname": "redcan", "setPos": moved}),
                                                 ("GetObstaclePos", "ObsPos", {"obsname": "redcan", "setPos": []}))
        self.assertFalse(refused)
        self.assertRegex(why, r"^SetObstaclePos: scene lease: the scene is leased to /test_kautham_node \(LeaseScene\): changes "
                              r"from other callers are refused until it gives it back or makes no request for 6.0 s")
        self.assertTrue(read)
        self.assertIn("unknown obstacle 'nothing'", self.last_error())  # the other caller's failure is its own
        self.assertEqual(list(self.call["GetObstaclePos"](obsname="redcan", setPos=[]).getPos), pose)
        time.sleep(6.5)  # the lease lapses; another caller changes the scene
        [(changed, why)] = other_caller(("SetObstaclePos", "ObsPos", {"obsname": "redcan", "setPos": moved}))
        self.assertTrue(changed, why)
        self.assert_fails(self.call["CheckCollision"](config=ARM_INIT).response,
                          "CheckCollision: scene lease: the scene is no longer yours: your lease lapsed after 6.0 s without "
                          "a request and /other_caller called SetObstaclePos")
        gone = self.call["LeaseScene"](release=True, idle_time=0)
        self.assertFalse(gone.response)
        self.assertIn("scene lease: the scene was not yours throughout: your lease lapsed", gone.message)
        self.assertTrue(self.call["LeaseScene"](release=False, idle_time=5).response)  # starting again works
        self.assertTrue(self.call["CheckCollision"](config=ARM_INIT).response, self.last_error())
        self.assertTrue(self.call["LeaseScene"](release=True, idle_time=0).response)
        [(changed, why)] = other_caller(("SetObstaclePos", "ObsPos", {"obsname": "redcan", "setPos": pose}))
        self.assertTrue(changed, why)  # no lease held: every caller is served, as in Kautham

    def test_a_lapsed_lease_nobody_else_used_is_still_the_holders(self):
        self.open(ARM)
        self.addCleanup(lambda: self.call["LeaseScene"](release=True, idle_time=0))
        self.assertTrue(self.call["LeaseScene"](release=False, idle_time=0.5).response)
        time.sleep(1)
        self.assertTrue(self.call["SetRobotsConfig"](controls=ARM_INIT).response, self.last_error())
        done = threading.Event()
        busy = rospy.ServiceProxy(NS + "CheckCollision", srv.CheckCollision, persistent=True)

        def keep_calling():  # requests closer than the idle time keep the lease
            while not done.wait(0.1):
                busy(config=ARM_INIT)
        thread = threading.Thread(target=keep_calling)
        thread.start()
        try:
            [(refused, why)] = other_caller(("SetRobotsConfig", "SetRobotsConfig", {"controls": ARM_INIT}))
        finally:
            done.set()
            thread.join()
        self.assertFalse(refused)
        self.assertIn("scene lease: the scene is leased to /test_kautham_node", why)
        self.assertTrue(self.call["LeaseScene"](release=True, idle_time=0).response)

    # Issue 24, item 3: no request holds the node longer than ~max_time_limit.
    def test_an_unbounded_ik_time_limit_is_capped_and_other_callers_are_answered(self):
        node = subprocess.Popen([find_node("flextamp", "kautham_node")[0], "__name:=capped_kautham", "_max_time_limit:=1.5"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.addCleanup(node.kill)
        rospy.wait_for_service("/capped_kautham/FindLinkIK", timeout=30)
        call = {name: rospy.ServiceProxy("/capped_kautham/" + name, kind) for name, kind in SERVICES.items()}
        self.assertTrue(call["OpenProblem"](problem=ARM, dir=[]).response)
        waited = []

        def another_caller():
            time.sleep(0.3)
            start = time.monotonic()
            call["ProblemOpened"]()
            waited.append(time.monotonic() - start)
        for limit in (math.inf, 1e300):
            thread = threading.Thread(target=another_caller)
            thread.start()
            start = time.monotonic()
            # out of the arm's reach but within the quick bound (1.91 of 1.97 m from torso_fixed_link): searched
            res = deadline.call(call["FindLinkIK"], 20, pos=[2.0, 0, 0.9, 0, 0, 0, 1], robIndx=0, link="arm_tool_link", conf=[],
                                time_limit=limit)
            elapsed = time.monotonic() - start
            thread.join()
            self.assertFalse(res.response)
            self.assertLess(elapsed, 3, f"time_limit {limit}")
            self.assertLess(waited[-1], 3)
            self.assertIn("no solution within 1.5", res.message)


    # Issue 24, item 5: what callers send is quoted short and printable, in answers and in the log.
    def test_caller_text_is_quoted_short_and_printable(self):
        from rosgraph_msgs.msg import Log
        logged = []
        subscriber = rospy.Subscriber("/rosout", Log, lambda m: m.name == "/kautham_node" and logged.append(m.msg))
        self.addCleanup(subscriber.unregister)
        time.sleep(1)
        self.open(ARM)
        huge = "\x1b[2J" + "n" * 10_000_000
        self.call["SetPlannerParameter"](parameter=huge, value="1")
        for name, request in (("SetPlannerParameter", dict(parameter="Range", value=huge)),
                              ("SetPlannerByName", dict(name=huge)), ("DetachObstacle", dict(obsname=huge)),
                              ("SetRobControlsNoQuery", dict(controls=huge))):
            self.assertFalse(self.call[name](**request).response, name)
            error = self.last_error()
            self.assertTrue(error.startswith(name + ": "), error[:200])
            self.assertLess(len(error), 1100, name)
            self.assertNotIn("\x1b", error)
        deadline_at = time.monotonic() + 5
        while len([m for m in logged if "SetRobControlsNoQuery" in m]) < 1 and time.monotonic() < deadline_at:
            time.sleep(0.1)
        self.assertTrue([m for m in logged if m.startswith("kautham_node: SetPlannerByName: ")], logged[-5:])
        for m in logged:
            self.assertLess(len(m), 1200, m[:200])
            self.assertNotIn("\x1b", m)

    # Issue 24, item 7: kautham_console writes no path over a file the problem reads.
    def test_the_console_refuses_an_out_that_is_an_input(self):
        import shutil
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            problem = shutil.copy(ARM, os.path.join(tmp, "P.xml"))
            with open(problem) as f:
                text = f.read()
            console = find_node("flextamp", "kautham_console")[0]
            result = subprocess.run([console, problem, "--dir", DEMO, "--out", problem, "--time", "5"],
                                    capture_output=True, text=True, timeout=120)
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertIn(f"kautham_console: error: --out {problem}: is {problem}, which the problem reads: it would be "
                          "overwritten", result.stderr)
            with open(problem) as f:
                self.assertEqual(f.read(), text)

    # Issue 20, item 4: a long plan holds up no read, no joint state; PlanPath's feedback, cancel, reason.
    def start_long_plan(self, seconds=4):
        """A PlanPath with RRT*, which plans for all of its _Max Planning Time; returns once it sent feedback."""
        import actionlib
        from flextamp.msg import PlanPathAction, PlanPathGoal
        self.open(ARM)
        self.assertTrue(self.call["SetPlannerByName"](name="omplRRTStar").response, self.last_error())
        self.assertTrue(self.call["SetPlannerParameter"](parameter="_Max Planning Time", value=str(seconds)).response, self.last_error())
        self.assertTrue(self.call["SetQuery"](*self.query()).response, self.last_error())
        client = actionlib.SimpleActionClient(NS + "PlanPath", PlanPathAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        feedback, fed = [], threading.Event()
        client.send_goal(PlanPathGoal(), feedback_cb=lambda f: (feedback.append(f), fed.set()))
        self.assertTrue(fed.wait(30), "no PlanPath feedback")
        return client, feedback

    def test_reads_and_joint_states_are_served_while_a_plan_runs(self):
        from actionlib_msgs.msg import GoalStatus
        from sensor_msgs.msg import JointState
        client, feedback = self.start_long_plan()
        states = []
        subscriber = rospy.Subscriber("/joint_states", JointState, states.append)
        self.addCleanup(subscriber.unregister)
        check = rospy.ServiceProxy(NS + "CheckCollision", srv.CheckCollision)(config=ARM_INIT)
        pose = rospy.ServiceProxy(NS + "GetLinkPose", srv.GetLinkPose)(robot=0, link="arm_tool_link", config=[], obstacle="")
        while not states and client.get_state() == GoalStatus.ACTIVE:
            time.sleep(0.05)
        # Answered, and a joint state came, while the plan still runs (one thread would answer after it).
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE)
        self.assertTrue(check.response and pose.response)
        self.assertTrue(states)
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertIn(client.get_state(), (GoalStatus.SUCCEEDED, GoalStatus.ABORTED))  # RRT* may find none in 4 s
        self.assertGreater(feedback[0].elapsed, 0)
        self.assertEqual([f.elapsed for f in feedback], sorted(f.elapsed for f in feedback))

    def test_plan_path_gives_get_paths_rows(self):
        import actionlib
        from actionlib_msgs.msg import GoalStatus
        from flextamp.msg import PlanPathAction, PlanPathGoal
        self.open(ARM)
        self.assertTrue(self.call["SetQuery"](*self.query()).response, self.last_error())
        client = actionlib.SimpleActionClient(NS + "PlanPath", PlanPathAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(PlanPathGoal())  # quick: it may end before its first feedback
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        result = client.get_result()
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, result.message)
        self.assertTrue(result.response)
        self.assertEqual(result.columns, 24)
        self.assertEqual(len(result.rows) % 24, 0)
        self.assertGreaterEqual(len(result.rows) // 24, 2)
        self.assertGreater(result.planning_time, 0)
        self.assertAlmostEqual(result.planning_time, self.call["GetLastPlanComputationTime"]().time, places=5)
        path = [x for row in self.call["GetPath"]().response for x in row.v]  # the same path, not planned again
        self.assertEqual(len(path), len(result.rows))
        for a, b in zip(path, result.rows):
            self.assertAlmostEqual(a, b, places=4)

    def test_a_canceled_plan_path_ends_canceled_and_says_so(self):
        from actionlib_msgs.msg import GoalStatus
        client, _ = self.start_long_plan(seconds=40)
        client.cancel_goal()
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertEqual(client.get_state(), GoalStatus.PREEMPTED)
        message = client.get_result().message
        self.assertTrue(message.startswith("canceled: ") and "stopped (canceled) after" in message, message)
        self.assertLess(self.call["GetLastPlanComputationTime"]().time, 40, "the plan ran to its limit: the cancel did not stop it")
        self.assertTrue(self.call["ProblemOpened"]().response)  # the node goes on

    def test_each_answer_carries_its_own_reason(self):
        import actionlib
        from actionlib_msgs.msg import GoalStatus
        from flextamp.msg import PlanPathAction, PlanPathGoal
        self.call["CloseProblem"]()
        client = actionlib.SimpleActionClient(NS + "PlanPath", PlanPathAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(PlanPathGoal())
        self.assertTrue(client.wait_for_result(rospy.Duration(30)))
        self.assertEqual(client.get_state(), GoalStatus.ABORTED)
        result = client.get_result()
        self.assertFalse(result.response)
        self.assertTrue(result.message.startswith("PlanPath: "), result.message)
        self.assertEqual(result.message, self.last_error())
        # Another caller's failure meanwhile leaves this caller's reason as it was, and tells it its own.
        [(ok, why)] = other_caller(("Rollback", "Rollback", {"id": 99}))
        self.assertFalse(ok)
        self.assertTrue(why.startswith("Rollback: "), why)
        self.assertEqual(self.last_error(), result.message)

if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_kautham_node", KauthamNodeTest)
