"""Placements (issue 21, item 2): stable poses of an object on a support surface, for a Place
that gives no placement of its own (no <Graspconf>, <Pose> or <Poseregion>).

    <Support obstacle="counterB"/>          the named obstacle's top face, where it stands now
    <Support object="?below"/>              another object's top at its run-time pose (stacking);
                                            a PDDL name, or a variable of the element's attributes
    <Support region="COUNTERB"/>            the <Facts> <Region> box of that region on the top face
                                            of the highest obstacle under the box's centre
    <Support region="?r" obstacle="..."/>   the obstacle's top face within the region's box

A Place with no <Support> rests the object on its step's region when <Facts> gives that region a
box. The support's top face is the highest flat upward face of its collision geometry (GetShapes)
in the world. The object rests on one of its stable faces: first the one it stood on at the start,
then each face of its shapes' boxes whose contact polygon holds the centre of its volume. Positions
are sampled in the face (the object's footprint within it, clear of what already stands there),
nearest the robot's base first; the object's yaw turns the held gripper toward the robot; it is
put GAP above the face. Inverse kinematics of the held grasp and the motion server's collision
checks, the object attached, then take the first feasible one.
"""
import math
from dataclasses import dataclass
from typing import Dict, Iterator, List, Optional

import numpy as np

from flextamp.errors import ConfigError
from flextamp.geometry import convex_hull_2d, inside_polygon, pose7, transform

GAP = 0.002          # m above the support: resting on it (the collision checks count a touch as a collision)
FLAT = 0.001         # m: points this close to a face's height are on it
SAMPLES = 24         # positions tried on the support
DRAWS = 400          # random points drawn to find them
YAWS = (0.0, math.radians(20), -math.radians(20))   # turns about the yaw that faces the gripper to the robot


@dataclass
class Surface:
    polygon: np.ndarray      # x y, counter-clockwise, in the world
    z: float
    what: str


def top_face(shapes, world, what) -> Optional[Surface]:
    """The highest flat upward face of the shapes placed at world (4x4): the convex hull of their
    points within FLAT of the highest; None when that top is a point or an edge."""
    best = None
    for s in shapes:
        points = transform(world, s.hull_points())
        top = points[points[:, 2] >= points[:, 2].max() - FLAT]
        polygon = convex_hull_2d(top)
        if len(polygon) >= 3 and _area(polygon) > 1e-6 and (best is None or top[:, 2].max() > best.z):
            best = Surface(polygon, float(points[:, 2].max()), what)
    return best


def _area(polygon):
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _rotation_to_down(d):
    """The least rotation taking the unit vector d to -z."""
    target = np.array([0.0, 0.0, -1.0])
    axis, c = np.cross(d, target), float(d @ target)
    if np.linalg.norm(axis) < 1e-9:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + k + k @ k / (1 + c)


def centre_of_volume(shapes) -> np.ndarray:
    weights = np.array([max(s.volume(), 1e-12) for s in shapes])
    centres = np.array([s.hull_points().mean(axis=0) for s in shapes])
    return weights @ centres / weights.sum()


def resting_orientations(shapes, standing) -> List[np.ndarray]:
    """Rotations (3x3, object frame to world, before a yaw) that rest the object on a stable face:
    `standing` (its rotation at the start) first, then each stable face of its shapes' boxes."""
    points, centre = np.vstack([s.hull_points() for s in shapes]), centre_of_volume(shapes)
    found = [np.asarray(standing)]
    for s in shapes:
        for axis in s.pose[:3, :3].T:
            for d in (axis, -axis):
                r = _rotation_to_down(d / np.linalg.norm(d))
                rested = points @ r.T
                contact = rested[rested[:, 2] <= rested[:, 2].min() + FLAT]
                polygon = convex_hull_2d(contact)
                if len(polygon) < 3 or not inside_polygon(polygon, (r @ centre)[None])[0]:
                    continue
                if all(np.linalg.norm(r[2] - f[2]) > 1e-3 for f in found):   # a face not yet found
                    found.append(r)
    return found


def _yaw(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def placements(shapes, surface: Surface, orientations, base_xy, held, others, rng, box=None, reach=None) -> Iterator[tuple]:
    """(name, world pose x y z qx qy qz qw) of the object resting on the surface, in the order they
    are tried, found as they are asked for. held: the gripper's link in the object's frame (4x4) or
    None; others: (x y, radius) of what already stands on the surface; box: xmin xmax ymin ymax the
    positions keep to; reach: how far from the base the arm held the object when it took it
    (positions at that distance first; None: nearest the base first). The object's footprint keeps
    within the face; on a face too small for that (a block on a block of its size), its centre of
    volume does: those come, centred first, when none keeps within."""
    points, centre = np.vstack([s.hull_points() for s in shapes]), centre_of_volume(shapes)
    lo, hi = surface.polygon.min(axis=0), surface.polygon.max(axis=0)
    if box is not None:
        lo, hi = np.maximum(lo, [box[0], box[2]]), np.minimum(hi, [box[1], box[3]])
    if np.any(hi <= lo):
        return
    drawn = lo + rng.random((DRAWS, 2)) * (hi - lo)
    drawn = drawn[inside_polygon(surface.polygon, drawn)]
    base = np.asarray(base_xy[:2])
    distance = np.linalg.norm(drawn - base, axis=1)
    drawn = drawn[np.argsort(distance if reach is None else np.abs(distance - reach))]
    within, over = 0, []   # how many kept within the face; those only with the centre of volume over it
    for k, rest in enumerate(orientations):   # the face it stood on everywhere first
        wrist = rest @ held[:3, 3] if held is not None else np.zeros(3)
        for xy in drawn:
            if within >= SAMPLES * len(YAWS) * (k + 1):
                break
            towards_robot = math.atan2(*(base - xy)[::-1])
            facing = towards_robot - math.atan2(wrist[1], wrist[0]) if np.linalg.norm(wrist[:2]) > 1e-3 else 0.0
            for turn in YAWS:
                rotation = _yaw(facing + turn) @ rest
                placed = points @ rotation.T + [xy[0], xy[1], 0]
                radius = float(np.linalg.norm(placed[:, :2] - xy, axis=1).max())
                if any(np.linalg.norm(xy - np.asarray(c)) <= radius + r for c, r in others):
                    continue
                m = np.eye(4)
                m[:3, :3] = rotation
                m[:3, 3] = [xy[0], xy[1], surface.z - placed[:, 2].min() + GAP]
                suffix = (f" face {k + 1}" if k else "") + (f" yaw {math.degrees(turn):+.0f}" if turn else "")
                if inside_polygon(surface.polygon, placed).all():
                    within += 1   # numbered in the order they are tried
                    yield f"on {surface.what} {within}{suffix}", pose7(m)
                elif not within and inside_polygon(surface.polygon, (rotation @ centre)[None] + [xy[0], xy[1], 0])[0]:
                    over.append((suffix, pose7(m)))
    if within:
        return
    middle = surface.polygon.mean(axis=0)   # over a small face: centred first
    over.sort(key=lambda o: np.linalg.norm(np.array(o[1][:2]) - middle))
    for n, (suffix, pose) in enumerate(over[:SAMPLES * len(YAWS)]):
        yield f"on {surface.what} {n + 1}{suffix}", pose


def footprint(shapes, world):
    """(x y of the centre, radius) of what the shapes at world cover, seen from above."""
    points = transform(world, np.vstack([s.hull_points() for s in shapes]))
    centre = (points[:, :2].min(axis=0) + points[:, :2].max(axis=0)) / 2
    return centre, float(np.linalg.norm(points[:, :2] - centre, axis=1).max())


def support_spec(action, regions: Dict[str, List[float]], step_region, where) -> Dict[str, str]:
    """What the object is put on: the element's <Support>, else its step's region when <Facts> gives it a box."""
    if action.support is not None:
        return dict(action.support)
    if step_region and step_region.upper() in regions:
        return {"region": step_region}
    raise ConfigError(f"{where}: needs <Graspconf> configurations, a <Pose>, a <Poseregion>, or a <Support> (or a <Facts> "
                      f"<Region> of its region{' ' + step_region if step_region else ''}) to place the object on")
