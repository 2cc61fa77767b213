"""Collision geometry as the motion server reads it (its GetShapes service: URDF primitives and
meshes, loaded by the core as its collision checks load them), in a frame, and what grasps and
placements ask of it: points on the surfaces, the points whose convex hull holds a shape, rays
cast against its triangles. Rigid transforms are 4x4 numpy matrices here."""
import hashlib
import math
import weakref
from dataclasses import dataclass, field
from typing import List

import numpy as np

from flextamp.errors import ConfigError, MotionError
from flextamp.poses import from_axis_angle_pose

RING = 32   # points of a cylinder's rim (its hull points and tessellation)


def matrix(pose) -> np.ndarray:
    """The 4x4 transform of a pose x y z qx qy qz qw."""
    x, y, z, w = (np.array(pose[3:7], dtype=float) / np.linalg.norm(pose[3:7]))
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = pose[:3]
    return m


def pose7(m) -> List[float]:
    """x y z qx qy qz qw of a 4x4 transform."""
    r = m[:3, :3]
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    q = np.array([x, y, z, w]) / np.linalg.norm([x, y, z, w])
    return [float(v) for v in m[:3, 3]] + [float(v) for v in q]


def transform(m, points) -> np.ndarray:
    return np.asarray(points) @ m[:3, :3].T + m[:3, 3]


@dataclass
class Shape:
    kind: str                      # box, cylinder (about its z), sphere, mesh
    size: np.ndarray               # box x y z; cylinder radius, length; sphere radius
    pose: np.ndarray               # 4x4, in the frame the shapes were asked in
    link: str = ""
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))   # mesh, in the shape's frame
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), dtype=int))

    def key(self):
        """What makes two shapes the same (to the tenth of a millimetre): the cache key of what is computed from them."""
        mesh = hashlib.sha1(np.round(self.vertices, 4).tobytes() + self.triangles.tobytes()).hexdigest() if self.kind == "mesh" else ""
        return (self.kind, tuple(np.round(self.size, 4)), tuple(np.round(self.pose, 4).ravel()), mesh)

    def hull_points(self) -> np.ndarray:
        """Points, in the frame, whose convex hull holds the shape."""
        if self.kind == "mesh":
            local = self.vertices
        elif self.kind == "box":
            local = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * self.size / 2
        elif self.kind == "cylinder":
            r, half = self.size[0], self.size[1] / 2
            a = np.linspace(0, 2 * math.pi, RING, endpoint=False)
            ring = np.stack([r * np.cos(a) / math.cos(math.pi / RING), r * np.sin(a) / math.cos(math.pi / RING)], axis=1)
            local = np.vstack([np.column_stack([ring, np.full(RING, z)]) for z in (-half, half)])
        else:
            local = fibonacci_directions(64) * self.size[0] / math.cos(math.pi / 8)
        return transform(self.pose, local)

    def mesh(self):
        """(vertices in the frame, triangles): the mesh, or a tessellation of the primitive."""
        if self.kind == "mesh":
            return transform(self.pose, self.vertices), self.triangles
        if self.kind == "box":
            v = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * self.size / 2
            t = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6),
                 (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
            return transform(self.pose, v), np.array(t)
        if self.kind == "cylinder":
            r, half = self.size[0], self.size[1] / 2
            a = np.linspace(0, 2 * math.pi, RING, endpoint=False)
            ring = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
            v = np.vstack([np.column_stack([ring, np.full(RING, -half)]), np.column_stack([ring, np.full(RING, half)]),
                           [[0, 0, -half], [0, 0, half]]])
            t = []
            for i in range(RING):
                j = (i + 1) % RING
                t += [(i, j, RING + j), (i, RING + j, RING + i), (2 * RING, j, i), (2 * RING + 1, RING + i, RING + j)]
            return transform(self.pose, v), np.array(t)
        d = fibonacci_directions(200)
        return transform(self.pose, d * self.size[0]), None   # a sphere: points only (see surface_points)

    def volume(self) -> float:
        if self.kind == "box":
            return float(np.prod(self.size))
        if self.kind == "cylinder":
            return math.pi * self.size[0] ** 2 * self.size[1]
        if self.kind == "sphere":
            return 4 / 3 * math.pi * self.size[0] ** 3
        extent = self.vertices.max(axis=0) - self.vertices.min(axis=0) if len(self.vertices) else np.zeros(3)
        return float(np.prod(extent))


def fibonacci_directions(n) -> np.ndarray:
    """n unit vectors spread evenly over the sphere."""
    k = np.arange(n) + 0.5
    polar = np.arccos(1 - 2 * k / n)
    azimuth = math.pi * (1 + 5 ** 0.5) * k
    return np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)], axis=1)


def surface_points(shapes, count=4000, seed=0):
    """(points, outward normals) spread over the shapes' surfaces, area-weighted, in their frame."""
    rng = np.random.default_rng(seed)
    points, normals = [], []
    for s in shapes:
        if s.kind == "sphere":
            d = fibonacci_directions(count // max(1, len(shapes)))
            points.append(transform(s.pose, d * s.size[0]))
            normals.append(d @ s.pose[:3, :3].T)
            continue
        v, t = s.mesh()
        a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
        cross = np.cross(b - a, c - a)
        area = np.linalg.norm(cross, axis=1)
        keep = area > 1e-14
        a, b, c, cross, area = a[keep], b[keep], c[keep], cross[keep], area[keep]
        if not len(area):
            continue
        pick = rng.choice(len(area), size=count // max(1, len(shapes)), p=area / area.sum())
        u, w = rng.random((2, len(pick)))
        flip = u + w > 1
        u[flip], w[flip] = 1 - u[flip], 1 - w[flip]
        points.append(a[pick] + u[:, None] * (b[pick] - a[pick]) + w[:, None] * (c[pick] - a[pick]))
        normals.append(cross[pick] / area[pick, None])
    if not points:
        return np.zeros((0, 3)), np.zeros((0, 3))
    return np.vstack(points), np.vstack(normals)


def first_hits(origins, directions, vertices, triangles, skip=1e-6):
    """Per ray: (distance to the first triangle it meets beyond `skip`, that triangle's unit normal);
    inf and zeros where it meets none (Moller-Trumbore, every ray against every triangle)."""
    a, b, c = vertices[triangles[:, 0]], vertices[triangles[:, 1]], vertices[triangles[:, 2]]
    e1, e2 = b - a, c - a
    normal = np.cross(e1, e2)
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    distances = np.full(len(origins), np.inf)
    hit_normals = np.zeros((len(origins), 3))
    for k, (o, d) in enumerate(zip(origins, directions)):
        p = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, p)
        ok = np.abs(det) > 1e-14
        inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
        s = o - a
        u = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, e1)
        v = (q @ d) * inv
        t = np.einsum("ij,ij->i", e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > skip)
        if hit.any():
            i = np.flatnonzero(hit)[np.argmin(t[hit])]
            distances[k], hit_normals[k] = t[i], normal[i]
    return distances, hit_normals


def convex_hull_2d(points) -> np.ndarray:
    """The convex hull of 2-D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(map(tuple, np.round(np.asarray(points)[:, :2], 9))))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and np.cross(np.subtract(chain[-1], chain[-2]), np.subtract(p, chain[-2])) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]
    return np.array(half(pts) + half(pts[::-1]))


def inside_polygon(polygon, points, margin=0.0) -> np.ndarray:
    """Whether each 2-D point lies in the convex counter-clockwise polygon, at least margin from its edges."""
    points = np.atleast_2d(points)[:, :2]
    inside = np.ones(len(points), dtype=bool)
    for p, q in zip(polygon, np.roll(polygon, -1, axis=0)):
        edge = q - p
        length = np.linalg.norm(edge)
        if length < 1e-12:
            continue
        inside &= (edge[0] * (points[:, 1] - p[1]) - edge[1] * (points[:, 0] - p[0])) / length >= margin
    return inside


def from_response(r) -> List[Shape]:
    """The shapes of a GetShapes answer."""
    shapes, vertex, triangle = [], 0, 0
    for k, kind in enumerate(r.kinds):
        nv, nt = r.vertex_counts[k], r.triangle_counts[k]
        vertices = np.array(r.vertices[3 * vertex:3 * (vertex + nv)], dtype=float).reshape(-1, 3)
        triangles = np.array(r.triangles[3 * triangle:3 * (triangle + nt)], dtype=int).reshape(-1, 3)
        shapes.append(Shape(kind, np.array(r.sizes[3 * k:3 * k + 3], dtype=float), matrix(r.poses[7 * k:7 * k + 7]),
                            r.links[k], vertices, triangles))
        vertex, triangle = vertex + nv, triangle + nt
    return shapes


# The shapes each run asked the motion server for, by obstacle: a run's obstacles keep their shapes.
_ASKED = weakref.WeakKeyDictionary()


def obstacle_shapes(run, name, where) -> List[Shape]:
    """The obstacle's shapes in its own frame, asked of the motion server once per run."""
    asked = _ASKED.setdefault(run, {})
    if name not in asked:
        try:
            asked[name] = run.motion.shapes(-1, name)[0]
        except MotionError as e:
            raise ConfigError(f"{where}: the geometry of '{name}': {e}") from None
        if not asked[name]:
            raise ConfigError(f"{where}: the obstacle '{name}' has no geometry to grasp or place it by")
    return asked[name]


def world_pose(run, name) -> np.ndarray:
    """An obstacle's pose where the motion server has it now."""
    return matrix(from_axis_angle_pose(run.motion.object_pose(name)))
