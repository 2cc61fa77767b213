"""The initial state from tf (issue 21, item 6): <Object frame=".."> and <Initial world_frame="..">
parsed and refused with their line; poses read from a tf2 buffer (tf2's own BufferCore, which
tf2_ros.Buffer is, filled as a TransformListener fills it) through a camera's frames; missing
frames reported at once after one timeout."""
import math
import threading
import time

import numpy as np
import pytest
import rospy
import tf2_py
from geometry_msgs.msg import TransformStamped

from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.perception import take_initial_poses
from flextamp.poses import axis_angle_from_quaternion, compose, from_axis_angle_pose, quaternion_from_axis_angle

CONFIG = """<?xml version="1.0"?>
<Config>
  <Problemfiles>
    <pddldomain name="d.pddl"/> <pddlproblem name="p.pddl"/> <kautham name="k.xml"/>
  </Problemfiles>
  <States><Initial{initial}>
    <Object name="REDCAN" kthname="redcan" {red}</Object>
    <Object name="GREENCAN" kthname="greencan">0.75 -0.3 0.905 0 0 1 0</Object>
    <Object name="GLASS" kthindex="4">0.8 0.3 0.905 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="controls/base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>
    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont> <Conf>0.1 0.1 0</Conf> <Conf>0.9 0.9 0.25</Conf>
    </Move>
  </Actions>
</Config>
"""
DETECTED = 'frame="redcan_detected">'


def config(tmp_path, red=DETECTED, initial=""):
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (tmp_path / name).write_text("x")
    (tmp_path / "c.xml").write_text(CONFIG.format(red=red, initial=initial))
    return read_config(str(tmp_path / "c.xml"))


def transform(parent, child, pose):
    """A TransformStamped parent -> child of a pose x y z qx qy qz qw, as a detection node sends it."""
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = parent, rospy.Time(10), child
    (t.transform.translation.x, t.transform.translation.y, t.transform.translation.z,
     t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w) = pose
    return t


def tf_buffer(*transforms):
    buffer = tf2_py.BufferCore()
    for t in transforms:
        buffer.set_transform(t, "detector")
    return buffer


# The camera 1.2 m up above the counter, looking down (180 degrees about x), seeing the can 0.3 m
# below it, turned 30 degrees about the camera's z.
CAMERA = [0.9, 0.1, 1.2] + list(quaternion_from_axis_angle(1, 0, 0, math.pi))
CAN_IN_CAMERA = [0.05, -0.02, 0.295] + list(quaternion_from_axis_angle(0, 0, 1, math.pi / 6))
CAN = compose(CAMERA, CAN_IN_CAMERA)


def same_pose(axis_angle_pose, pose, tolerance=1e-9):
    got = from_axis_angle_pose(axis_angle_pose)
    return np.allclose(got[:3], pose[:3], atol=tolerance) and abs(abs(np.dot(got[3:], pose[3:])) - 1) < tolerance


def test_frame_alone_and_frame_with_numbers_and_world_frame_are_read(tmp_path):
    c = config(tmp_path)
    red, green, glass = c.objects
    assert (red.pose, red.frame, red.line) == (None, "redcan_detected", 7)
    assert green.frame is None and green.pose[0] == 0.75
    assert c.world_frame == "world"
    c = config(tmp_path, red='frame="can_1">0.8 -0.05 0.905 0 0 1 0', initial=' world_frame="map"')
    assert c.objects[0].frame == "can_1" and c.objects[0].pose[:3] == [0.8, -0.05, 0.905]
    assert c.world_frame == "map"


@pytest.mark.parametrize("red, initial, message", [
    ('frame="">', "", r'c.xml:7: <Object name="REDCAN"> frame="": expected a tf frame id \(no blanks\)'),
    ('frame="red can">', "", r'c.xml:7: <Object name="REDCAN"> frame="red can": expected a tf frame id'),
    ('frame="/redcan">', "", r"c.xml:7: <Object name=\"REDCAN\"> frame=\"/redcan\": tf2 frame ids do not begin with '/': write redcan"),
    (DETECTED, ' world_frame="/map"', r"c.xml:6: <Initial> world_frame=\"/map\": tf2 frame ids do not begin with '/'"),
    (DETECTED, ' world_frame=" "', r'c.xml:6: <Initial> world_frame=" ": expected a tf frame id'),
    (">", "", r'c.xml:7: <Object name="REDCAN"> needs 7 numbers \(x y z ax ay az angle\), or frame="..." to take its pose from tf'),
    ('frame="redcan_detected">0.8 0 0.9', "", r"c.xml:7: <Object> needs 7 numbers, has 3"),
    ('frames="redcan_detected">', "", r"c.xml:7: <Object>: no attribute frames \(it takes kthname, kthindex, frame\)"),
])
def test_malformed_frames_are_refused_with_their_line(tmp_path, red, initial, message):
    with pytest.raises(ConfigError, match=message):
        config(tmp_path, red, initial)


def test_a_pose_through_the_cameras_frames_in_the_world_frame(tmp_path):
    c = config(tmp_path, initial=' world_frame="map"')
    logged = []
    buffer = tf_buffer(transform("map", "head_camera", CAMERA), transform("head_camera", "redcan_detected", CAN_IN_CAMERA))
    assert take_initial_poses(c, buffer=buffer, timeout=1, log=logged.append) == [c.objects[0]]
    assert same_pose(c.objects[0].pose, CAN)
    assert c.objects[1].pose == [0.75, -0.3, 0.905, 0, 0, 1, 0]   # as written: no frame, no --initial-from-tf
    assert logged == [f"initial state from tf: <Object name=\"REDCAN\"> at ({CAN[0]:.4g}, {CAN[1]:.4g}, {CAN[2]:.4g}) "
                      "in 'map', frame 'redcan_detected'"]


def test_initial_from_tf_takes_every_object_by_its_frame_or_its_name(tmp_path):
    c = config(tmp_path, red='frame="redcan_detected">0.8 -0.05 0.905 0 0 1 0')
    green, glass = [0.6, -0.2, 0.905, 0, 0, 0, 1], [1.1, 0.4, 0.905] + list(quaternion_from_axis_angle(0, 0, 1, math.pi / 4))
    buffer = tf_buffer(transform("world", "redcan_detected", CAN), transform("world", "greencan", green),
                       transform("world", "GLASS", glass))   # kthindex="4" names no frame: the PDDL name does
    take_initial_poses(c, all_objects=True, buffer=buffer, timeout=1, log=lambda _: None)
    for o, pose in zip(c.objects, (CAN, green, glass)):
        assert same_pose(o.pose, pose), o.name


def test_no_object_from_tf_reads_no_tf(tmp_path):
    c = config(tmp_path, red=">0.8 -0.05 0.905 0 0 1 0")
    assert take_initial_poses(c, buffer="no buffer is touched") == []


def test_a_frame_arriving_during_the_wait_is_taken(tmp_path):
    c = config(tmp_path)
    buffer = tf_buffer(transform("world", "base_footprint", [0.5, 0.5, 0, 0, 0, 0, 1]))
    later = threading.Timer(0.3, buffer.set_transform, (transform("world", "redcan_detected", CAN), "detector"))
    later.start()
    take_initial_poses(c, buffer=buffer, timeout=5, log=lambda _: None)
    assert same_pose(c.objects[0].pose, CAN)


def test_missing_frames_are_one_error_after_one_timeout(tmp_path):
    """Two frames missing, one in a tree of its own: both named, with their objects, elements and
    lines, tf2's reason, and the frames tf knows, after the timeout once (not once per frame)."""
    c = config(tmp_path)
    buffer = tf_buffer(transform("world", "base_footprint", [0.5, 0.5, 0, 0, 0, 0, 1]),
                       transform("odom", "greencan", [0.1, 0, 0, 0, 0, 0, 1]))
    start = time.monotonic()
    with pytest.raises(ConfigError) as error:
        take_initial_poses(c, all_objects=True, buffer=buffer, timeout=0.5)
    assert 0.5 <= time.monotonic() - start < 0.9
    text = str(error.value)
    assert text.startswith("the initial state from tf (3 of the objects' frames missing):\n")
    assert (f"c.xml:7: <Object name=\"REDCAN\"> (frame=\"redcan_detected\"): frame 'redcan_detected' did not arrive "
            "within 0.5 s: no transform to 'world' (tf2: canTransform: source_frame redcan_detected does not exist.)") in text
    assert ("c.xml:8: <Object name=\"GREENCAN\"> (--initial-from-tf: frame 'greencan', named after its Kautham name): "
            "frame 'greencan' did not arrive within 0.5 s: no transform to 'world' (tf2: Could not find a connection "
            "between 'world' and 'greencan' because they are not part of the same tree.") in text
    assert "c.xml:9: <Object name=\"GLASS\"> (--initial-from-tf: frame 'GLASS', named after its name)" in text
    assert text.endswith("known frames: base_footprint, greencan, odom, world")
    assert c.objects[1].pose == [0.75, -0.3, 0.905, 0, 0, 1, 0]   # nothing set when frames are missing


def test_no_frame_at_all_says_so(tmp_path):
    with pytest.raises(ConfigError, match=r"tf knows no frame at all \(does anything publish on /tf or /tf_static\?\)"):
        take_initial_poses(config(tmp_path), buffer=tf_buffer(), timeout=0.1)


def test_axis_angle_from_quaternion_inverts_kautham_rule():
    rng = np.random.default_rng(3)
    for _ in range(200):
        axis, angle = rng.normal(size=3), rng.uniform(-2 * math.pi, 2 * math.pi)
        q = quaternion_from_axis_angle(*axis, angle)
        back = quaternion_from_axis_angle(*axis_angle_from_quaternion(*(q * 1.001)))   # not of unit length, as tf's
        assert abs(abs(np.dot(q, back)) - 1) < 1e-12
        assert 0 <= axis_angle_from_quaternion(*q)[3] <= math.pi + 1e-12
    assert axis_angle_from_quaternion(0, 0, 0, 1) == [0.0, 0.0, 1.0, 0.0]
