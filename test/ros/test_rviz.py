#!/usr/bin/python3
"""rostest of what kautham_node publishes for RViz: the scene markers against GetObstaclePos, the
joint states against the URDF, and the tool link's tf (robot_state_publisher on our joint states
and base tf) against the core's forward kinematics, at a configuration play_task.py played."""
import math
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np
import rospkg
import rospy
import rostest
import tf2_ros
from lxml import etree
from roslib.packages import find_node
from sensor_msgs.msg import JointState
from visualization_msgs.msg import Marker, MarkerArray

from flextamp import srv
from flextamp.poses import quaternion_from_axis_angle, quaternion_multiply, rotate
from flextamp.taskfile import read_task

PKG = rospkg.RosPack().get_path("flextamp")
DEMO = os.path.join(PKG, "demo/tiago_kitchen")
BASE = os.path.join(DEMO, "tiago_kitchen_base.xml")
TASK = os.path.join(PKG, "test/data/task/redcan_a_to_b.xml")  # tamp_client.py on configs/1_redcan_a_to_b.xml
PLAYER = find_node("flextamp", "play_task.py")[0]  # the first found: install space before the sources
WALL = os.path.join(PKG, "test/data/kautham/freeflyer/wall.urdf")  # four boxes, no material
NS = "/kautham_node/"
SERVICES = {"OpenProblem": srv.OpenProblem, "GetObstaclesNames": srv.GetObstaclesNames, "GetObstaclePos": srv.ObsPos,
            "SetObstaclePos": srv.ObsPos, "SetRobotsConfig": srv.SetRobotsConfig, "GetLinkPose": srv.GetLinkPose,
            "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink, "DetachObstacle": srv.DetachObstacle,
            "AddObstacle": srv.AddObstacle, "RemoveObstacle": srv.RemoveObstacle, "VisualizeScene": srv.VisualizeScene, "CloseProblem": srv.CloseProblem,
            "GetLastError": srv.GetLastError}
BASE_AT_COUNTER_A = [0.541667, 0.5, 0.0]
TOOL_LINK = "arm_tool_link"
REAL_MODELS = os.path.join(PKG, "test/data/kautham/real/models")  # the real arm's meshes, package://flextamp_real/...
# A hand as robot descriptions ship one: the palm's visual mesh (a finer export) is missing, the
# finger has no <visual>.
HAND = """<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/visual/gripper_palm_fine.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_palm.dae"/></geometry></collision>
  </link>
  <link name="finger">
    <collision><origin xyz="0 0.007 0.0375"/><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_finger.stl"/></geometry></collision>
  </link>
  <joint name="finger_joint" type="prismatic"><parent link="palm"/><child link="finger"/><origin xyz="0 0.01 0.041"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.045" effort="40" velocity="0.1"/></joint>
</robot>
"""
TOOL_LINK_INDEX = 14


def collision_origins(urdf):
    """(xyz, quaternion) of every collision element of a single-link URDF whose origins have no rpy."""
    origins = []
    for c in etree.parse(urdf).iter("collision"):
        o = c.find("origin")
        assert o is None or o.get("rpy", "0 0 0").split() == ["0", "0", "0"], f"{urdf}: the test reads no rpy"
        origins.append((np.array([float(x) for x in (o.get("xyz") if o is not None else "0 0 0").split()]), np.array([0.0, 0.0, 0.0, 1.0])))
    return origins


class Latest:
    """The messages of a topic, to wait for the first one after a request."""

    def __init__(self, topic, kind):
        self._condition = threading.Condition()
        self._messages = []
        self._subscriber = rospy.Subscriber(topic, kind, self._received, queue_size=50)

    def _received(self, message):
        with self._condition:
            self._messages.append(message)
            self._condition.notify_all()

    def count(self):
        with self._condition:
            return len(self._messages)

    def after(self, count, timeout=10.0):
        """The newest message once more than `count` have arrived."""
        with self._condition:
            if not self._condition.wait_for(lambda: len(self._messages) > count, timeout):
                raise AssertionError(f"no message on {self._subscriber.name} within {timeout} s")
            return self._messages[-1]


class RVizTopicsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz")
        cls.call = {}
        for name, kind in SERVICES.items():
            rospy.wait_for_service(NS + name, timeout=30)
            cls.call[name] = rospy.ServiceProxy(NS + name, kind, persistent=True)
        cls.scene = Latest(NS + "scene", MarkerArray)
        cls.joints = Latest("/joint_states", JointState)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        # robot_state_publisher reads /robot_description once, when it first appears: the TIAGo's
        # must be the one it reads (a later test opens a hand of its own; under load the publisher
        # started only then, and had no arm_tool_link).
        assert cls.call["OpenProblem"](problem=BASE, dir=[]).response, "the kitchen problem opens"
        cls.tf.lookup_transform("world", TOOL_LINK, rospy.Time(0), rospy.Duration(60))

    def last_error(self):
        return self.call["GetLastError"]().message

    def markers_after(self, name, **request):
        """The scene published by a service call: {namespace: [markers]} of the ADD markers."""
        seen = self.scene.count()
        response = self.call[name](**request)
        self.assertIsNot(getattr(response, "response", True), False, self.last_error())
        message = self.scene.after(seen)
        self.assertEqual(message.markers[0].action, Marker.DELETEALL, "each scene replaces the one before")
        shapes = {}
        for m in message.markers[1:]:
            self.assertEqual(m.action, Marker.ADD)
            self.assertEqual(m.header.frame_id, "world")
            shapes.setdefault(m.ns, []).append(m)
        return shapes

    def assert_marker_at(self, marker, obstacle, origin):
        """The marker at the obstacle's pose (GetObstaclePos) composed with the shape's origin in the URDF."""
        x, y, z, ax, ay, az, angle = self.call["GetObstaclePos"](obsname=obstacle, setPos=[]).getPos
        q = quaternion_from_axis_angle(ax, ay, az, angle)
        position = np.array([x, y, z]) + rotate(q, origin[0])
        orientation = quaternion_multiply(q, origin[1])
        p, o = marker.pose.position, marker.pose.orientation
        np.testing.assert_allclose([p.x, p.y, p.z], position, atol=1e-5, err_msg=obstacle)
        got = np.array([o.x, o.y, o.z, o.w])
        self.assertLess(min(np.abs(got - orientation).max(), np.abs(got + orientation).max()), 1e-5, obstacle)

    def test_scene_markers_follow_the_obstacles(self):
        shapes = self.markers_after("OpenProblem", problem=BASE, dir=[])
        names = list(self.call["GetObstaclesNames"]().obsnames)
        self.assertEqual(sorted(shapes), sorted(names), "one namespace per obstacle")
        urdfs = {"counterA": "counter", "counterB": "counter", "redcan": "can", "greencan": "can", "glassA": "glass", "glassB": "glass"}
        for name in names:
            self.assertEqual(len(shapes[name]), 1, f"{name}: one shape, one marker")
            self.assert_marker_at(shapes[name][0], name, collision_origins(os.path.join(DEMO, "models", urdfs[name] + ".urdf"))[0])
        counter = shapes["counterA"][0]
        self.assertEqual((counter.type, counter.scale.x, counter.scale.y, counter.scale.z), (Marker.CUBE, 0.6, 1.2, 0.9))
        np.testing.assert_allclose([counter.color.r, counter.color.g, counter.color.b], [0.6, 0.45, 0.3], atol=1e-6,
                                   err_msg="the URDF's material")
        can = shapes["redcan"][0]
        np.testing.assert_allclose([can.type, can.scale.x, can.scale.y, can.scale.z], [Marker.CYLINDER, 0.06, 0.06, 0.11], atol=1e-9)

        moved = [0.3, -0.4, 0.905, 0, 0, 1, 0.7]
        shapes = self.markers_after("SetObstaclePos", obsname="redcan", setPos=moved)
        self.assert_marker_at(shapes["redcan"][0], "redcan", collision_origins(os.path.join(DEMO, "models/can.urdf"))[0])
        np.testing.assert_allclose([shapes["redcan"][0].pose.position.x, shapes["redcan"][0].pose.position.y], moved[:2], atol=1e-5)

        shapes = self.markers_after("AddObstacle", obsname=WALL, scale=0.01, home=[2, 2, 1, 0, 0, 1, 0.3])
        self.assertEqual(len(shapes["wall"]), 4, "one marker per shape of an obstacle")
        for marker, origin in zip(sorted(shapes["wall"], key=lambda m: m.id), collision_origins(WALL)):
            self.assert_marker_at(marker, "wall", (origin[0] * 0.01, origin[1]))
        shapes = self.markers_after("RemoveObstacle", obsname="wall")
        self.assertNotIn("wall", shapes)

    def test_a_carried_object_is_drawn_where_its_link_holds_it(self):
        self.markers_after("OpenProblem", problem=BASE, dir=[])
        objects, segments = read_task(TASK)
        transfer = next(s for s in segments if s.kind == "Transfer")
        self.markers_after("SetRobotsConfig", controls=transfer.rows[0])
        self.markers_after("AttachObstacle2RobotLink", robot=0, link=transfer.link, obs=transfer.obj)
        before = self.markers_after("SetRobotsConfig", controls=transfer.rows[0])[transfer.obj][0].pose.position
        carried = self.markers_after("SetRobotsConfig", controls=transfer.rows[-1])[transfer.obj][0]
        self.assertGreater(math.dist([before.x, before.y], [carried.pose.position.x, carried.pose.position.y]), 0.5, "it moved with the robot")
        self.assert_marker_at(carried, transfer.obj, collision_origins(os.path.join(DEMO, "models/can.urdf"))[0])
        self.markers_after("DetachObstacle", obsname=transfer.obj)

    def test_joint_states_name_the_robots_moving_joints(self):
        seen = self.joints.count()
        self.markers_after("OpenProblem", problem=BASE, dir=[])
        urdf = etree.fromstring(rospy.get_param("/robot_description").encode())
        moving = [j.get("name") for j in urdf.iter("joint") if j.get("type") != "fixed"]
        self.assertEqual(self.joints.after(seen).name, moving)
        meshes = list(urdf.iter("mesh"))
        self.assertTrue(meshes)
        for mesh in meshes:  # RViz reads meshes by URI, as STL of the triangles the core checks
            self.assertTrue(mesh.get("filename").startswith("file:///"), mesh.get("filename"))
            self.assertTrue(os.path.isfile(mesh.get("filename")[len("file://"):]), mesh.get("filename"))
            self.assertTrue(mesh.get("filename").endswith(".stl"), mesh.get("filename"))

    def test_links_without_a_drawable_visual_are_drawn_with_their_collision_geometry(self):
        folder = tempfile.mkdtemp(dir=os.environ.get("ROS_HOME"))
        with open(os.path.join(folder, "hand.urdf"), "w") as f:
            f.write(HAND)
        problem = os.path.join(folder, "hand.xml")
        with open(problem, "w") as f:
            f.write('<?xml version="1.0"?><Problem name="hand"><Robot robot="hand.urdf" scale="1">'
                    '<Home X="0" Y="0" Z="1" WX="0" WY="0" WZ="1" TH="0"/></Robot></Problem>')
        self.markers_after("OpenProblem", problem=problem, dir=[REAL_MODELS])
        urdf = etree.fromstring(rospy.get_param("/robot_description").encode())
        for link in ("palm", "finger"):
            element = urdf.find(f"link[@name='{link}']")
            visuals, collisions = element.findall("visual"), element.findall("collision")
            self.assertEqual(len(visuals), len(collisions), link)
            for visual, collision in zip(visuals, collisions):
                self.assertEqual([(e.tag, dict(e.attrib)) for e in visual.iterdescendants()],
                                 [(e.tag, dict(e.attrib)) for e in collision.iterdescendants()], link)
                mesh = visual.find("geometry/mesh").get("filename")
                self.assertTrue(mesh.startswith("file:///") and os.path.isfile(mesh[len("file://"):]), mesh)

    def test_tool_link_tf_matches_forward_kinematics(self):
        _, segments = read_task(TASK)
        rows = [row for s in segments for row in s.rows]
        moving = max(range(len(segments)), key=lambda i: math.dist(segments[i].rows[0][:2], segments[i].rows[-1][:2]))
        played = sum(len(s.rows) for s in segments[:moving]) + len(segments[moving].rows) // 2
        row = rows[played - 1]  # halfway from counter A to counter B, the can in the gripper
        player = subprocess.run([PLAYER, BASE, TASK, "--rate", "100", "--until", str(played)],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(player.returncode, 0, player.stderr)
        self.assertIn(f"{played} configurations", player.stdout)
        x, y, z, qx, qy, qz, qw = self.call["GetLinkPose"](robot=0, link=TOOL_LINK, config=row).pose
        deadline = rospy.Time.now() + rospy.Duration(10)
        while True:  # until robot_state_publisher has turned the last joint state into tf
            t = self.tf.lookup_transform("world", TOOL_LINK, rospy.Time(0), rospy.Duration(5)).transform
            got = [t.translation.x, t.translation.y, t.translation.z]
            if np.abs(np.array(got) - [x, y, z]).max() < 1e-5 or rospy.Time.now() > deadline:
                break
            rospy.sleep(0.1)
        np.testing.assert_allclose(got, [x, y, z], atol=1e-5)
        r, expected = t.rotation, np.array([qx, qy, qz, qw])
        got = np.array([r.x, r.y, r.z, r.w])
        self.assertLess(min(np.abs(got - expected).max(), np.abs(got + expected).max()), 1e-5)
        base = self.tf.lookup_transform("world", "base_link", rospy.Time(0)).transform.translation  # the URDF's root
        np.testing.assert_allclose([base.x, base.y, base.z], row[:3], atol=1e-5)
        self.assertGreater(math.dist(row[:2], rows[0][:2]), 0.3, "a configuration away from the start")

    def test_visualize_scene_writes_our_config_or_uses_the_one_given(self):
        self.markers_after("OpenProblem", problem=BASE, dir=[])
        target = os.path.join(os.environ.get("ROS_HOME", "/tmp"), "visualize_scene_test.rviz")
        if os.path.exists(target):
            os.unlink(target)
        self.markers_after("VisualizeScene", guisliders=False, rvizfile=target)
        with open(target) as f, open(os.path.join(PKG, "rviz/flextamp.rviz")) as ours:
            self.assertEqual(f.read(), ours.read())
        with open(target, "w") as f:
            f.write("# the user's own\n")
        self.markers_after("VisualizeScene", guisliders=False, rvizfile=target)
        with open(target) as f:
            self.assertEqual(f.read(), "# the user's own\n")
        self.assertFalse(self.call["VisualizeScene"](guisliders=False, rvizfile="/nonexistent/folder/x.rviz").response)
        self.assertIn("cannot write", self.last_error())

    def test_closing_the_problem_clears_the_scene(self):
        self.markers_after("OpenProblem", problem=BASE, dir=[])
        self.assertEqual(self.markers_after("CloseProblem"), {})
        self.assertFalse(self.call["VisualizeScene"](guisliders=False, rvizfile="").response)
        self.assertIn("no problem is open", self.last_error())


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_rviz", RVizTopicsTest)
