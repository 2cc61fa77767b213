"""Grasps and placements from geometry (issue 21, items 1 and 2), on the shapes GetShapes answers:
a TIAGo-like parallel gripper (its fingers two prismatic joints below the link), a box, the
kitchen's can and a mesh can of 1.5k triangles; placements on a counter's top and on a block."""
import math

import numpy as np
import pytest

from flextamp import grasps, placements
from flextamp.errors import ConfigError
from flextamp.geometry import Shape, first_hits, inside_polygon, matrix, surface_points, transform

FINGER_TRAVEL = 0.045


def box_pose(x=0.0, y=0.0, z=0.0, yaw=0.0):
    m = np.eye(4)
    m[:3, :3] = [[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]]
    m[:3, 3] = [x, y, z]
    return m


def tiago_gripper_parts(opening_value=0.0405):
    """The shapes and joints GetShapes gives for TIAGo's gripper_link (its frame is the link's):
    the palm box and two finger boxes moving along ±x, open to opening_value each."""
    palm = Shape("box", np.array([0.05, 0.12, 0.09]), box_pose(z=-0.06), "gripper_link")
    right = Shape("box", np.array([0.01, 0.05, 0.11]), box_pose(0.011 + opening_value, 0, -0.165), "gripper_right_finger_link")
    left = Shape("box", np.array([0.01, 0.05, 0.11]), box_pose(-0.011 - opening_value, 0, -0.165), "gripper_left_finger_link")
    joints = [{"link": "gripper_right_finger_link", "type": "prismatic", "axis": [1, 0, 0], "lower": 0, "upper": FINGER_TRAVEL,
               "value": opening_value},
              {"link": "gripper_left_finger_link", "type": "prismatic", "axis": [-1, 0, 0], "lower": 0, "upper": FINGER_TRAVEL,
               "value": opening_value}]
    return [palm, right, left], joints


def open_parts_in_link():
    """The same parts with the fingers at their open limit: what must stay clear of the object."""
    return tiago_gripper_parts(FINGER_TRAVEL)[0]


def mesh_can(radius=0.033, height=0.122, segments=64, rows=10, fillet=0.004):
    """A closed drink can: a cylinder with rounded rims, its bottom at z = 0 (about 1.5k triangles)."""
    rings = [(radius - fillet + fillet * math.cos(a), fillet - fillet * math.sin(a)) for a in np.linspace(math.pi / 2, 0, 4)]
    rings += [(radius, fillet + (height - 2 * fillet) * k / rows) for k in range(1, rows)]
    rings += [(radius - fillet + fillet * math.cos(a), height - fillet + fillet * math.sin(a)) for a in np.linspace(0, math.pi / 2, 4)]
    angles = np.linspace(0, 2 * math.pi, segments, endpoint=False)
    vertices = [[r * math.cos(a), r * math.sin(a), z] for r, z in rings for a in angles] + [[0, 0, 0], [0, 0, height]]
    bottom, top = len(vertices) - 2, len(vertices) - 1
    triangles = []
    for i in range(len(rings) - 1):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            triangles += [(a, b, b + segments), (a, b + segments, a + segments)]
    last = (len(rings) - 1) * segments
    for j in range(segments):
        triangles += [(bottom, (j + 1) % segments, j), (top, last + j, last + (j + 1) % segments)]
    return Shape("mesh", np.ones(3), np.eye(4), "body", np.array(vertices, dtype=float), np.array(triangles))


GRIPPER = grasps.gripper_from_robot(*tiago_gripper_parts(), "test")
BOX = [Shape("box", np.array([0.05, 0.08, 0.2]), box_pose(z=0.1), "body")]   # a cereal box, standing
CAN = [Shape("cylinder", np.array([0.03, 0.11, 0]), box_pose(z=0.055), "body")]  # the kitchen's can
MESH_CAN = [mesh_can()]


def test_the_gripper_is_read_from_the_finger_joints():
    g = GRIPPER
    assert g.opening == pytest.approx(2 * (0.006 + FINGER_TRAVEL))   # inner faces, fingers at their open limit
    assert g.depth == pytest.approx(0.11) and g.width == pytest.approx(0.05)
    assert np.allclose(g.frame[:3, 2], [0, 0, -1])                    # the approach: toward the fingertips
    assert abs(g.frame[:3, 0] @ [1, 0, 0]) == pytest.approx(1)        # the closing axis: the fingers' joints
    assert np.allclose(g.frame[:3, 3], [0, 0, -0.165])
    assert g.palm == pytest.approx(0.165 - 0.105)


def test_a_link_without_two_finger_joints_asks_for_a_gripper_element():
    shapes, joints = tiago_gripper_parts()
    with pytest.raises(ConfigError, match=r"two prismatic finger joints below <Link>; found 1 .*give a <Gripper> element"):
        grasps.gripper_from_robot(shapes, joints[:1], "test")


def closing_line_hits(shapes, grasp):
    """Where the fingers' closing line, through the grasp centre, leaves the object both ways: the
    distances and the surface normals there (rays from the centre against the object's triangles)."""
    meshes = [s.mesh() for s in shapes]
    vertices = np.vstack([v for v, _ in meshes])
    offsets = np.cumsum([0] + [len(v) for v, _ in meshes])[:-1]
    triangles = np.vstack([t + o for (_, t), o in zip(meshes, offsets)])
    x, centre = grasp.pose[:3, 0], grasp.pose[:3, 3]
    # The centre goes as deep as the palm allows: cast from the point of the pads' line that lies in the object.
    along = grasp.pose[:3, 2]
    inside = next(centre + along * s for s in np.linspace(0, GRIPPER.depth / 2, 12)
                  if np.isfinite(first_hits([centre + along * s], [x], vertices, triangles)[0][0])
                  and np.isfinite(first_hits([centre + along * s], [-x], vertices, triangles)[0][0]))
    d, n = first_hits(np.array([inside, inside]), np.array([x, -x]), vertices, triangles, skip=0)
    return d, n, x


def gripper_meets_object(shapes, grasp):
    """Whether the open gripper (its parts as written in the fixture) holds any of the object's
    surface points (drawn here, independently of the generator's own test)."""
    link_in_object = grasp.pose @ np.linalg.inv(GRIPPER.frame)
    points, _ = surface_points(shapes, 6000, seed=7)
    for part in open_parts_in_link():
        local = transform(np.linalg.inv(link_in_object @ part.pose), points)
        if np.all(np.abs(local) < part.size / 2 - 1e-4, axis=1).any():
            return True
    return False


@pytest.mark.parametrize("shapes", [BOX, CAN, MESH_CAN], ids=["box", "cylinder", "mesh can"])
def test_every_grasp_is_antipodal_within_the_opening_and_clear_when_open(shapes):
    found = grasps.candidates(shapes, GRIPPER)
    assert len(found) >= 8
    cone = 1 / math.sqrt(1 + grasps.FRICTION ** 2)
    for g in found:
        d, normals, x = closing_line_hits(shapes, g)
        assert np.all(np.isfinite(d)), g.name
        assert d.sum() <= GRIPPER.opening - 2 * grasps.MARGIN + 1e-6, g.name     # fits between the open fingers
        assert abs(normals[0] @ x) >= cone - 1e-6 and abs(normals[1] @ x) >= cone - 1e-6, g.name   # antipodal
        assert not gripper_meets_object(shapes, g), g.name


def test_grasps_of_a_can_from_the_side_and_from_above():
    names = {g.name.split()[1] for g in grasps.candidates(CAN, GRIPPER)}
    assert names == {"side", "top", "bottom"}
    tall = [Shape("cylinder", np.array([0.06, 0.11, 0]), box_pose(z=0.055), "body")]   # 12 cm across: wider than the opening
    assert grasps.candidates(tall, GRIPPER) == []


def test_grasps_are_cached_per_shape():
    again = [Shape("box", np.array([0.05, 0.08, 0.2]), box_pose(z=0.1), "other")]   # another object of the same shape
    assert grasps.candidates(again, GRIPPER) is grasps.candidates(BOX, GRIPPER)


def test_ranked_grasps_face_away_from_the_robot_and_never_reach_below_the_object():
    can_world = box_pose(0.8, -0.05, 0.905)
    points = np.vstack([s.hull_points() for s in CAN])
    order = grasps.ranked(grasps.candidates(CAN, GRIPPER), GRIPPER, can_world, points, [0.2, -0.05])
    best = can_world @ order[0].pose
    assert best[:3, 2] @ [1, 0, 0] > 0.98                 # from the robot's side, toward +x
    assert [g.score for g in order] == sorted((g.score for g in order), reverse=True)
    assert not any("bottom" in g.name for g in order)     # under the can is the counter
    assert all(grasps.gripper_corners(GRIPPER, can_world @ g.pose)[:, 2].min() >= 0.905 - grasps.TOUCH for g in order)


COUNTER = [Shape("box", np.array([0.6, 1.2, 0.9]), box_pose(z=0.45), "body")]
COUNTER_WORLD = box_pose(0.0, 1.6, 0.0, math.pi / 2)


def lowest_and_footprint(shapes, pose):
    points = transform(matrix(pose), np.vstack([s.mesh()[0] for s in shapes]))
    return points[:, 2].min(), points[:, :2]


def test_placements_rest_on_the_counter_top_within_its_face_clear_of_what_stands_there():
    surface = placements.top_face(COUNTER, COUNTER_WORLD, "counterB")
    assert surface.z == pytest.approx(0.9)
    assert np.allclose(sorted(surface.polygon[:, 0]), [-0.6, -0.6, 0.6, 0.6]) and np.allclose(sorted(surface.polygon[:, 1]), [1.3, 1.3, 1.9, 1.9])
    glass = ((0.3, 1.45), 0.035)
    held = box_pose(-0.175, 0, 0.08)   # a lateral grasp's link, beside the can
    found = list(placements.placements(CAN, surface, placements.resting_orientations(CAN, np.eye(3)), [0.0, 0.8], held, [glass],
                                       np.random.default_rng(1)))
    assert len(found) >= 30
    for name, pose in found:
        lowest, footprint = lowest_and_footprint(CAN, pose)
        # resting on it, not in it (a can on its side: on the polygon around its circle, 0.1 mm out)
        assert 0.9 <= lowest <= 0.9 + placements.GAP + 2e-4, name
        assert np.all((np.abs(footprint[:, 0]) <= 0.6) & (footprint[:, 1] >= 1.3) & (footprint[:, 1] <= 1.9)), name
        assert np.linalg.norm(np.array(pose[:2]) - glass[0]) > 0.03 + glass[1], name
    first = matrix(found[0][1])
    wrist = first @ held
    assert np.linalg.norm(wrist[:2, 3] - [0.0, 0.8]) < np.linalg.norm(first[:2, 3] - [0.0, 0.8])   # the gripper faces the robot
    upright = [p for name, p in found if "face" not in name]
    distances = [np.linalg.norm(np.array(p[:2]) - [0, 0.8]) for p in upright[::3]]
    assert distances == sorted(distances)                                   # nearest the robot first


def test_a_box_rests_on_each_of_its_faces_the_one_it_stood_on_first():
    lying = box_pose(0, 0, 0)
    lying[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]   # it stood on its side at the start
    orientations = placements.resting_orientations(BOX, lying[:3, :3])
    assert len(orientations) == 6
    assert np.allclose(orientations[0], lying[:3, :3])


def test_stacking_on_a_block_where_it_stands_now():
    block = [Shape("box", np.array([0.05, 0.05, 0.05]), box_pose(z=0.025), "body")]
    below = box_pose(0.5, 0.1, 0.78, 0.3)   # at its run-time pose, turned
    surface = placements.top_face(block, below, "blockB")
    assert surface.z == pytest.approx(0.83)
    found = list(placements.placements(block, surface, [np.eye(3)], [0.0, 0.0], None, [], np.random.default_rng(0)))
    assert found
    for name, pose in found:
        lowest, footprint = lowest_and_footprint(block, pose)
        assert lowest == pytest.approx(0.83 + placements.GAP)
        centre = matrix(pose)[:3, :3] @ [0, 0, 0.025] + pose[:3]
        assert inside_polygon(surface.polygon, centre[None])[0], name   # its centre of volume over the block below
    assert np.linalg.norm(np.array(found[0][1][:2]) - [0.5, 0.1]) < 0.01   # centred first


def test_a_region_box_off_the_support_gives_no_placement():
    surface = placements.top_face(COUNTER, COUNTER_WORLD, "counterB")
    assert list(placements.placements(CAN, surface, [np.eye(3)], [0, 0], None, [], np.random.default_rng(0), box=[0.7, 1.3, -0.6, 0.6])) == []
