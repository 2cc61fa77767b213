"""The <Gripper> element of a Pick (issue 21, item 1): read from the configuration (its sizes and its
frame in the link's frame, or an error naming the file, the line and the attribute), the gripper
gripper_from_element makes of it, and a Pick that grasps by it where the robot's links give none."""
import math

import numpy as np
import pytest

from fake_motion import FakeMotion
from fake_planner import FakePlanner
from flextamp import grasps
from flextamp.config import read_config
from flextamp.errors import ConfigError, MotionError
from flextamp.geometry import matrix, surface_points, transform
from flextamp.runner import TampRunner
from test_actions_runner import DESCRIBED, pick, write
from test_grasps_placements import BOX, CAN, MESH_CAN, closing_line_hits

# A parallel gripper of a link whose frame is at the wrist: the pads 0.16 m out along the link's x,
# approaching along it, closing along the link's y (a quarter turn about x, then about y).
GRIPPER_XML = '<Gripper opening="0.085" depth="0.045" width="0.022">0.16 0 0 0.5 0.5 0.5 0.5</Gripper>'
LINK_X = np.array([1.0, 0, 0])


def read_pick(tmp_path, gripper):
    return write(tmp_path, pick(grasp=gripper)).actions[0]


def test_a_gripper_element_gives_its_sizes_and_its_frame_in_the_links_frame(tmp_path):
    a = read_pick(tmp_path, GRIPPER_XML)
    opening, depth, width, frame = a.gripper
    assert (opening, depth, width) == (0.085, 0.045, 0.022)
    assert frame == [0.16, 0, 0, 0.5, 0.5, 0.5, 0.5]
    assert a.lines["Gripper"] == 12
    g = grasps.gripper_from_element(opening, depth, width, matrix(frame), "c.xml:12: <Gripper>")
    assert np.allclose(g.frame[:3, 3], [0.16, 0, 0])
    assert np.allclose(g.frame[:3, 2], LINK_X)          # the approach: out of the wrist
    assert np.allclose(g.frame[:3, 0], [0, 1, 0])       # the closing axis
    assert (g.opening, g.depth, g.width, g.palm) == (0.085, 0.045, 0.022, 0.0225)


@pytest.mark.parametrize("gripper, message", [
    ('<Gripper opening="0" depth="0.045" width="0.022">0 0 0 0 0 0 1</Gripper>',
     'c.xml:12: <Gripper opening="0">: expected a length in metres above 0'),
    ('<Gripper opening="0.085" depth="-0.045" width="0.022">0 0 0 0 0 0 1</Gripper>',
     'c.xml:12: <Gripper depth="-0.045">: expected a length in metres above 0'),
    ('<Gripper opening="0.085" depth="0.045" width="wide">0 0 0 0 0 0 1</Gripper>',
     'c.xml:12: <Gripper width="wide">: expected a length in metres above 0'),
    ('<Gripper opening="inf" depth="0.045" width="0.022">0 0 0 0 0 0 1</Gripper>',
     'c.xml:12: <Gripper opening="inf">: expected a length in metres above 0'),
    ('<Gripper opening="0.085" depth="nan" width="0.022">0 0 0 0 0 0 1</Gripper>',
     'c.xml:12: <Gripper depth="nan">: expected a length in metres above 0'),
    ('<Gripper opening="0.085" depth="0.045">0 0 0 0 0 0 1</Gripper>',
     "c.xml:12: <Gripper>: missing attribute width (it takes opening, depth, width; required: opening, depth, width)"),
    ('<Gripper opening="0.085" depth="0.045" width="0.022" palm="0.03">0 0 0 0 0 0 1</Gripper>',
     "c.xml:12: <Gripper>: no attribute palm (it takes opening, depth, width)"),
    ('<Gripper opening="0.085" depth="0.045" width="0.022">0.16 0 0 0.5 0.5 0.5</Gripper>',
     "c.xml:12: <Gripper> needs 7 numbers, has 6"),
    ('<Gripper opening="0.085" depth="0.045" width="0.022">0.16 0 0 0 0 0 x</Gripper>',
     "c.xml:12: <Gripper> holds '0.16 0 0 0 0 0 x': expected finite numbers"),
    ('<Gripper opening="0.085" depth="0.045" width="0.022">0.16 0 0 0 0 0 0</Gripper>',
     "c.xml:12: <Gripper>: the quaternion qx qy qz qw is zero"),
    (GRIPPER_XML + "\n      " + GRIPPER_XML, "c.xml:13: a second <Gripper> in <Pick>: it takes one"),
])
def test_a_malformed_gripper_element_is_refused_naming_the_file_line_and_attribute(tmp_path, gripper, message):
    with pytest.raises(ConfigError) as e:
        read_pick(tmp_path, gripper)
    assert message in str(e.value)
    assert str(e.value).startswith(str(tmp_path / "c.xml") + ":"), str(e.value)


def element_gripper(opening=0.085, depth=0.045, width=0.022):
    return grasps.gripper_from_element(opening, depth, width, matrix([0.16, 0, 0, 0.5, 0.5, 0.5, 0.5]), "test")


def parts_as_documented(opening, depth, width):
    """The open gripper as the docs state a <Gripper>'s (in G): fingers 1 cm thick outside the
    opening, as wide and as long as the pads, and a palm right behind the pads."""
    x, y, z, t = opening / 2, width / 2, depth / 2, 0.01
    return [(np.array([-x - t, -y, -z]), np.array([-x, y, z])), (np.array([x, -y, -z]), np.array([x + t, y, z])),
            (np.array([-x - t, -y, -z - 2 * t]), np.array([x + t, y, -z]))]


@pytest.mark.parametrize("shapes", [BOX, CAN, MESH_CAN], ids=["box", "cylinder", "mesh can"])
def test_the_element_grippers_grasps_fit_its_opening_and_leave_its_parts_clear(shapes):
    g = element_gripper()
    found = grasps.candidates(shapes, g)
    assert found
    points, _ = surface_points(shapes, 6000, seed=11)
    for c in found:
        d, _, _ = closing_line_hits(shapes, c)
        assert d.sum() <= g.opening - 2 * grasps.MARGIN + 1e-6, c.name
        in_grasp = transform(np.linalg.inv(c.pose), points)
        for lo, hi in parts_as_documented(g.opening, g.depth, g.width):
            assert not np.all((in_grasp > lo + 1e-4) & (in_grasp < hi - 1e-4), axis=1).any(), c.name


def test_a_narrower_element_gripper_grasps_only_what_fits_it():
    # The kitchen's can is 6 cm across: a 5 cm opening takes it neither from the side nor from above.
    assert grasps.candidates(CAN, element_gripper(opening=0.05)) == []
    assert {c.name.split()[1] for c in grasps.candidates(CAN, element_gripper(opening=0.075))} >= {"side", "top"}


class ObjectShapesOnly(FakeMotion):
    """A motion server that answers GetShapes for obstacles (the kitchen's can) and refuses a robot
    link's: a Pick must take its gripper from its <Gripper>. Its IK puts the link where asked."""
    def shapes(self, robot, name, controls=()):
        self.calls.append(("shapes", robot, name))
        if robot >= 0:
            raise MotionError("GetShapes: robot links are not served here")
        return CAN, []

    def ik(self, robot, link, pose, seed, time_limit=0):
        controls = super().ik(robot, link, pose, seed, time_limit)
        self.link_at[tuple(controls)] = list(pose)
        return controls


def test_a_pick_grasps_by_its_gripper_element_at_the_object_where_it_stands(tmp_path):
    config = write(tmp_path, pick(grasp=GRIPPER_XML))
    motion = ObjectShapesOnly()
    result = TampRunner(config, motion, FakePlanner(["PICK TIAGO REDCAN COUNTERA"], domain=DESCRIBED), log=lambda *_: None).run()
    assert [s.kind for s in result.segments] == ["Transit", "Transfer"]
    assert ("attach", 0, 15, "redcan") in motion.calls
    assert not [c for c in motion.calls if c[0] == "shapes" and c[1] >= 0]   # the robot's links were not asked
    # The link's IK targets put the element's grasp centre (0.16 m out of the wrist) inside the
    # can at (0.8, 0, 0.9), the wrist that far back along the approach.
    targets = [c[2] for c in motion.calls if c[0] == "ik"]
    assert targets
    for t in targets:
        link = matrix(t)
        centre = transform(link, [[0.16, 0, 0]])[0] - [0.8, 0, 0.9]
        assert math.hypot(centre[0], centre[1]) <= 0.03 + 1e-6 and -1e-6 <= centre[2] <= 0.11 + 1e-6, t
        assert np.linalg.norm(link[:3, 3] - [0.8, 0, 0.9]) > 0.16 - 0.03 - 1e-6, t
