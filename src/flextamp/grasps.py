"""Grasps from geometry (issue 21, item 1): candidate grasps of a parallel gripper on an object,
computed from the object's collision geometry as the motion server reads it (GetShapes).

The gripper is its grasp frame G in the frame of the link the object attaches to (<Link>): its
origin midway between the finger pads, z along the approach (from the palm toward the fingertips),
x the closing axis; the open fingers' inner faces `opening` apart, the pads `depth` long (along z,
centred on G) and `width` wide (along y); the palm `palm` behind G's origin. It is read from the
robot (the two prismatic joints below the link are the fingers; their limits open them) or from a
<Gripper> element.

Candidates, in the object's frame (they follow the object): boxes, cylinders and spheres
analytically (the closing axis across two opposite faces, or through a cylinder's or sphere's
axis, at several approach directions and offsets), meshes by antipodal sampling (pairs of surface
points whose normals lie within the friction cone of the line joining them). The object enters
the fingers as deep as the palm allows. A candidate whose open gripper meets the object's surface
is dropped. Each is scored, when the step runs, by

    score = 2 * approach + centring + clearance
    approach  = cos(angle between the approach and the horizontal from the robot's base to the
                object) - 2 * (the approach's upward component, when it has one)
    centring  = 1 - the grasp centre's offset from the shape's centre along the pads, over the
                shape's half extent there (antipodal: from the mesh's centroid, over its radius)
    clearance = (opening - the object's width between the fingers) / opening

highest first; a candidate whose gripper would reach below the object's lowest point (into what
it stands on) is left out. Inverse kinematics and the motion server's collision checks then take
the first feasible one, as the paper does. Candidates are cached per object shape and gripper.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

from flextamp.errors import ConfigError
from flextamp.geometry import fibonacci_directions, first_hits, surface_points, transform

MARGIN = 0.005          # m: the least room between an open finger and the object, each side
MIN_CONTACT = 0.01      # m: the least length of the pads along the object (less when it is thinner)
TOUCH = 0.001           # m: an object point this far inside a gripper part is not a collision
SIDE_ANGLES = 16        # approach directions about a cylinder's axis
CAP_ANGLES = 8          # closing directions across a cylinder's cap
SPHERE_DIRECTIONS = 24
ANTIPODAL_SAMPLES = 400
FRICTION = 0.5          # the friction coefficient of the antipodal test (a cone of atan 0.5 = 26.6 degrees)
ROLLS = 8               # approach directions about an antipodal pair's closing axis
MAX_CANDIDATES = 64     # of a mesh, after the antipodal test
FINGER = 0.01           # m: finger thickness of a <Gripper> element's gripper
W_APPROACH, W_CENTRE, W_CLEARANCE = 2.0, 1.0, 1.0


@dataclass
class Gripper:
    frame: np.ndarray        # G in the link's frame, 4x4
    opening: float
    depth: float
    width: float
    palm: float              # m from G's origin back to the palm, >= depth / 2
    boxes: List[Tuple[np.ndarray, np.ndarray]]   # (min, max) corners in G of the open fingers and the palm parts
    source: str

    def key(self):
        return (tuple(np.round(self.frame, 5).ravel()), round(self.opening, 5), round(self.depth, 5), round(self.width, 5),
                round(self.palm, 5), tuple(tuple(np.round(np.concatenate(b), 5)) for b in self.boxes))

    def meets(self, points) -> np.ndarray:
        """Whether each point (in G) lies inside some part of the open gripper, deeper than TOUCH."""
        hit = np.zeros(len(points), dtype=bool)
        for lo, hi in self.boxes:
            hit |= np.all((points > lo + TOUCH) & (points < hi - TOUCH), axis=1)
        return hit


def gripper_from_robot(shapes, joints, where) -> Gripper:
    """The gripper of a link from its shapes and joints below it (motion.shapes of the link, at a
    configuration): the two prismatic joints' links are the fingers, opened to their limits."""
    fingers = [j for j in joints if j["type"] == "prismatic"]
    if len(fingers) != 2:
        raise ConfigError(f"{where}: a parallel gripper has two prismatic finger joints below <Link>; found "
                          f"{len(fingers)} ({', '.join(j['link'] for j in fingers) or 'none'}): give a <Gripper> element")
    points = []
    for j in fingers:
        held = [s for s in shapes if s.link == j["link"]]
        if not held:
            raise ConfigError(f"{where}: the finger link {j['link']} has no geometry: give a <Gripper> element")
        points.append(np.vstack([s.hull_points() for s in held]))
    palm = [s for s in shapes if s.link not in (fingers[0]["link"], fingers[1]["link"])]
    closing = points[1].mean(axis=0) - points[0].mean(axis=0)
    closing /= np.linalg.norm(closing)
    opened = []
    for j, p, outward in zip(fingers, points, (-closing, closing)):   # each finger moved to the limit that opens it
        axis = np.array(j["axis"]) / np.linalg.norm(j["axis"])
        limit = j["upper"] if axis @ outward > 0 else j["lower"]
        opened.append(p + axis * (limit - j["value"]))
    centre = (opened[0].mean(axis=0) + opened[1].mean(axis=0)) / 2
    behind = np.vstack([s.hull_points() for s in palm]).mean(axis=0) if palm else np.zeros(3)
    approach = centre - behind
    approach -= (approach @ closing) * closing
    if np.linalg.norm(approach) < 1e-6:
        raise ConfigError(f"{where}: the fingers {fingers[0]['link']} and {fingers[1]['link']} give no approach direction: give a <Gripper> element")
    approach /= np.linalg.norm(approach)
    side = np.cross(approach, closing)
    basis = np.column_stack([closing, side, approach])
    inner = [opened[0] @ closing, opened[1] @ closing]
    a1, a2 = inner[0].max(), inner[1].min()
    if a2 - a1 <= 0:
        raise ConfigError(f"{where}: the fingers {fingers[0]['link']} and {fingers[1]['link']} do not open (their inner faces "
                          "overlap at their limits): give a <Gripper> element")
    along = [o @ approach for o in opened]
    across = [o @ side for o in opened]
    front = max((s.hull_points() @ approach).max() for s in palm) if palm else -math.inf
    z_lo, z_hi = max(along[0].min(), along[1].min(), front), min(along[0].max(), along[1].max())
    y_lo, y_hi = max(across[0].min(), across[1].min()), min(across[0].max(), across[1].max())
    if z_hi <= z_lo or y_hi <= y_lo:
        raise ConfigError(f"{where}: the fingers' pads do not face each other: give a <Gripper> element")
    frame = np.eye(4)
    frame[:3, :3] = basis
    frame[:3, 3] = closing * (a1 + a2) / 2 + side * (y_lo + y_hi) / 2 + approach * (z_lo + z_hi) / 2
    to_grasp = np.linalg.inv(frame)
    boxes = [(transform(to_grasp, p).min(axis=0), transform(to_grasp, p).max(axis=0)) for p in opened]
    boxes += [(transform(to_grasp, s.hull_points()).min(axis=0), transform(to_grasp, s.hull_points()).max(axis=0)) for s in palm]
    depth = z_hi - z_lo
    palm_distance = (z_lo + z_hi) / 2 - front if palm else math.inf
    return Gripper(frame, float(a2 - a1), float(depth), float(y_hi - y_lo), float(palm_distance), boxes,
                   f"fingers {fingers[0]['link']} and {fingers[1]['link']}")


def gripper_from_element(opening, depth, width, frame, where) -> Gripper:
    """A <Gripper>: fingers FINGER thick at ±opening/2, the palm right behind the pads."""
    half_x, half_y, half_z = opening / 2, width / 2, depth / 2
    boxes = [(np.array([-half_x - FINGER, -half_y, -half_z]), np.array([-half_x, half_y, half_z])),
             (np.array([half_x, -half_y, -half_z]), np.array([half_x + FINGER, half_y, half_z])),
             (np.array([-half_x - FINGER, -half_y, -half_z - 2 * FINGER]), np.array([half_x + FINGER, half_y, -half_z]))]
    return Gripper(frame, opening, depth, width, half_z, boxes, where)


@dataclass
class Grasp:
    name: str
    pose: np.ndarray          # G in the object's frame, 4x4
    width: float              # of the object between the fingers
    centring: float
    clearance: float
    score: float = 0.0        # set when ranked


def _frame(x, z, origin):
    m = np.eye(4)
    m[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    m[:3, 3] = origin
    return m


def _entry(gripper, near, far):
    """How far beyond G's origin, along the approach, the object's centre goes: as deep as the palm
    allows (its near side MARGIN from the palm); None when the pads would hold too little of it."""
    q = max(0.0, near - gripper.palm + MARGIN)
    overlap = min(q + far, gripper.depth / 2) - max(q - near, -gripper.depth / 2)
    return q if overlap >= min(MIN_CONTACT, near + far) - 1e-9 else None


def _offsets(extent, width):
    """Grasp centres along the pads' width: the middle, and toward both ends when the object is longer."""
    reach = max(0.0, (extent - width) / 2) * 0.8
    return [0.0] if reach < 1e-3 else [-reach, 0.0, reach]


def _box(shape, gripper, grasps):
    axes, centre, size = shape.pose[:3, :3], shape.pose[:3, 3], shape.size
    for i in range(3):
        if size[i] > gripper.opening - 2 * MARGIN:
            continue
        for j in (k for k in range(3) if k != i):
            k = 3 - i - j
            q = _entry(gripper, size[j] / 2, size[j] / 2)
            if q is None:
                continue
            for sign in (1, -1):
                z = -sign * axes[:, j]
                for roll in (1, -1):
                    x = roll * axes[:, i]
                    y = np.cross(z, x)
                    for t in _offsets(size[k], gripper.width):
                        origin = centre + y * t - z * q
                        grasps.append(Grasp(f"box side {len(grasps) + 1}", _frame(x, z, origin), size[i],
                                            1 - abs(t) / (size[k] / 2), (gripper.opening - size[i]) / gripper.opening))


def _cylinder(shape, gripper, grasps):
    u0, v0, axis, centre = shape.pose[:3, 0], shape.pose[:3, 1], shape.pose[:3, 2], shape.pose[:3, 3]
    r, length = shape.size[0], shape.size[1]
    if 2 * r > gripper.opening - 2 * MARGIN:
        return
    clearance = (gripper.opening - 2 * r) / gripper.opening
    q = _entry(gripper, r, r)
    for theta in np.linspace(0, 2 * math.pi, SIDE_ANGLES, endpoint=False) if q is not None else ():
        z = -(math.cos(theta) * u0 + math.sin(theta) * v0)
        for y in (axis, -axis):
            x = np.cross(y, z)
            for t in _offsets(length, gripper.width):
                grasps.append(Grasp(f"cylinder side {len(grasps) + 1}", _frame(x, z, centre + axis * t - z * q), 2 * r,
                                    1 - abs(t) / (length / 2), clearance))
    q = _entry(gripper, length / 2, length / 2)
    for sign, face in ((1, "top"), (-1, "bottom")) if q is not None else ():
        z = -sign * axis
        for phi in np.linspace(0, 2 * math.pi, CAP_ANGLES, endpoint=False):
            x = math.cos(phi) * u0 + math.sin(phi) * v0
            grasps.append(Grasp(f"cylinder {face} {len(grasps) + 1}", _frame(x, z, centre - z * q), 2 * r, 1.0, clearance))


def _sphere(shape, gripper, grasps):
    r, centre = shape.size[0], shape.pose[:3, 3]
    q = _entry(gripper, r, r)
    if 2 * r > gripper.opening - 2 * MARGIN or q is None:
        return
    for z in fibonacci_directions(SPHERE_DIRECTIONS):
        x = np.cross(z, [0, 0, 1] if abs(z[2]) < 0.9 else [1, 0, 0])
        x /= np.linalg.norm(x)
        for x in (x, np.cross(z, x)):
            grasps.append(Grasp(f"sphere {len(grasps) + 1}", _frame(x, z, centre - z * q), 2 * r, 1.0,
                                (gripper.opening - 2 * r) / gripper.opening))


def _mesh(shape, gripper, grasps, seed):
    vertices, triangles = shape.mesh()
    points, normals = surface_points([shape], ANTIPODAL_SAMPLES, seed)
    distances, far_normals = first_hits(points, -normals, vertices, triangles)
    outward = first_hits(points, normals, vertices, triangles)   # a mesh wound inside out: its normals point in
    inverted = ~np.isfinite(distances) & np.isfinite(outward[0])
    distances[inverted], far_normals[inverted], normals[inverted] = outward[0][inverted], outward[1][inverted], -normals[inverted]
    cone = 1 / math.sqrt(1 + FRICTION ** 2)
    centroid = vertices.mean(axis=0)
    radius = np.linalg.norm(vertices - centroid, axis=1).max()
    found = []
    for p, n, d, m in zip(points, normals, distances, far_normals):
        if not np.isfinite(d) or d > gripper.opening - 2 * MARGIN:
            continue
        x = -n / np.linalg.norm(n)           # from p into the object, to the far side
        if abs(m @ x) < cone:                # the far side's normal outside the cone of the line (the near one is on it)
            continue
        centre = p + x * d / 2
        if any(np.linalg.norm(centre - c) < 0.005 and abs(x @ e) > 0.98 for c, e, _ in found):
            continue
        found.append((centre, x, d))
    found.sort(key=lambda f: np.linalg.norm(f[0] - centroid))
    for centre, x, d in found[:MAX_CANDIDATES // ROLLS]:
        e1 = np.cross(x, [0, 0, 1] if abs(x[2]) < 0.9 else [1, 0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(x, e1)
        for alpha in np.linspace(0, 2 * math.pi, ROLLS, endpoint=False):
            z = math.cos(alpha) * e1 + math.sin(alpha) * e2
            s = (vertices - centre) @ z
            q = _entry(gripper, -s.min(), s.max())
            if q is not None:
                grasps.append(Grasp(f"mesh antipodal {len(grasps) + 1}", _frame(x, z, centre - z * q), d,
                                    1 - min(1.0, np.linalg.norm(centre - centroid) / radius), (gripper.opening - d) / gripper.opening))


_CACHE: Dict[tuple, List[Grasp]] = {}


def candidates(shapes, gripper: Gripper, seed=0) -> List[Grasp]:
    """Every grasp of the object (its shapes in its frame) whose open gripper is clear of it, in the
    object's frame, by centring + clearance; cached per object shape and gripper."""
    key = (tuple(s.key() for s in shapes), gripper.key(), seed)
    if key not in _CACHE:
        grasps = []
        for s in shapes:
            {"box": _box, "cylinder": _cylinder, "sphere": _sphere}.get(s.kind, lambda *a: _mesh(*a, seed))(s, gripper, grasps)
        surface, _ = surface_points(shapes, 3000, seed)
        clear = [g for g in grasps if not gripper.meets(transform(np.linalg.inv(g.pose), surface)).any()]
        _CACHE[key] = sorted(clear, key=lambda g: -(W_CENTRE * g.centring + W_CLEARANCE * g.clearance))
    return _CACHE[key]


def gripper_corners(gripper, grasp_in_world) -> np.ndarray:
    """The corners of the open gripper's parts in the world, with G at grasp_in_world."""
    corners = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    return np.vstack([transform(grasp_in_world, lo + corners * (hi - lo)) for lo, hi in gripper.boxes])


def ranked(grasps: List[Grasp], gripper: Gripper, object_world, object_points, base_xy) -> List[Grasp]:
    """The grasps by score (see the module's docstring) for the object at object_world (4x4) and the
    robot's base at base_xy, those reaching below the object's lowest point (object_points, in its
    frame) left out."""
    heading = np.append(object_world[:2, 3] - np.asarray(base_xy[:2]), 0.0)
    heading /= max(np.linalg.norm(heading), 1e-9)
    lowest = transform(object_world, object_points)[:, 2].min()
    kept = []
    for g in grasps:
        world = object_world @ g.pose
        if gripper_corners(gripper, world)[:, 2].min() < lowest - TOUCH:   # it will be put down as low
            continue
        z = world[:3, 2]
        approach = heading @ z - 2 * max(0.0, z[2])
        kept.append(Grasp(g.name, g.pose, g.width, g.centring, g.clearance,
                          W_APPROACH * approach + W_CENTRE * g.centring + W_CLEARANCE * g.clearance))
    return sorted(kept, key=lambda g: -g.score)
