#!/usr/bin/python3
"""Writes the "real material" Kautham fixtures of this folder: meshes as users' CAD exports are
(binary STL, COLLADA 1.4, Open Inventor 2.1 ASCII, VRML 2; 5,000 to 50,000 triangles each), the
URDFs that use them (robot meshes through package:// names), control sets, and five problems:
arm_grasp, arm_place, base_columns, maze_prm and body_through_hole.

Deterministic (no random numbers), numpy only. Run once, from anywhere: python3 make_fixtures.py.
It prints every mesh's triangle count and the contact gaps it built, measured on the vertices as
written (point-to-triangle distances between the meshes, both ways).
"""
import math
import os
import struct

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "models")
PACKAGE = "package://flextamp_real/"  # resolved as meshes/... next to the URDFs (models/)


# ---------------------------------------------------------------------------------------------
# Meshes: (vertices (n, 3) float, faces (m, 3) int), outward-facing triangles.

class Mesh:
    def __init__(self, vertices, faces):
        self.v = np.asarray(vertices, dtype=float).reshape(-1, 3)
        self.f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)

    def moved(self, rotation=None, offset=(0, 0, 0)):
        v = self.v if rotation is None else self.v @ np.asarray(rotation, dtype=float).T
        return Mesh(v + np.asarray(offset, dtype=float), self.f)

    def scaled(self, s):
        return Mesh(self.v * s, self.f)


def merge(*meshes):
    vertices, faces, base = [], [], 0
    for m in meshes:
        vertices.append(m.v)
        faces.append(m.f + base)
        base += len(m.v)
    return Mesh(np.vstack(vertices), np.vstack(faces))


def weld(mesh, grid=1e-9):
    """Joins vertices closer than the grid and drops the triangles that collapse."""
    keys = np.round(mesh.v / grid).astype(np.int64)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    f = inverse[mesh.f]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    return Mesh(mesh.v[first], f[keep])


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return snap(np.array([[1, 0, 0], [0, c, -s], [0, s, c]]))


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return snap(np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]))


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return snap(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]))


def snap(a):
    a = np.array(a, dtype=float)
    a[np.abs(a) < 1e-13] = 0.0
    return a


def quads(grid_index, periodic_u=False):
    """Two triangles per cell of a (nu, nv) index grid: (i, j) (i+1, j) (i+1, j+1), (i, j) (i+1, j+1) (i, j+1)."""
    g = grid_index
    if periodic_u:
        g = np.vstack([g, g[:1]])
    a, b, c, d = g[:-1, :-1], g[1:, :-1], g[1:, 1:], g[:-1, 1:]
    return np.vstack([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])


def revolve(profile, n, phase=0.0):
    """Surface of revolution about z of a polyline of (r, z) points; r = 0 is a point on the axis.
    A profile going up the outside (bottom pole, out, up, in, top pole) faces outward. n should be
    a multiple of 4 so that the x and y axes hold vertices."""
    theta = phase + 2 * np.pi * np.arange(n) / n
    c, s = snap(np.cos(theta)), snap(np.sin(theta))
    vertices, rings = [], []
    count = 0
    for r, z in profile:
        if r == 0:
            vertices.append([[0.0, 0.0, z]])
            rings.append(np.full(n, count))
            count += 1
        else:
            vertices.append(np.stack([r * c, r * s, np.full(n, float(z))], -1))
            rings.append(count + np.arange(n))
            count += n
    faces = []
    for k in range(len(rings) - 1):
        a, d = rings[k], rings[k + 1]
        b, cc = np.roll(a, -1), np.roll(d, -1)
        pole_a, pole_d = profile[k][0] == 0, profile[k + 1][0] == 0
        if not pole_a:
            faces.append(np.stack([a, b, cc], -1))
        if not pole_d:
            faces.append(np.stack([a, cc, d], -1))
    return weld(Mesh(np.vstack(vertices), np.vstack(faces)))


def arc(center, radius, a0, a1, steps):
    """Points (r, z) of a circular arc, angles in degrees measured from +r towards +z, both ends included."""
    t = np.radians(np.linspace(a0, a1, steps + 1))
    return [(center[0] + radius * math.cos(x), center[1] + radius * math.sin(x)) for x in t]


def dedupe(points, eps=1e-12):
    out = []
    for p in points:
        p = (0.0 if abs(p[0]) < eps else float(p[0]), float(p[1]))
        if not out or abs(out[-1][0] - p[0]) > eps or abs(out[-1][1] - p[1]) > eps:
            out.append(p)
    return out


def rounded_cylinder(radius, z0, z1, fillet, n, rows=1, fillet_steps=6):
    """A closed cylinder about z from z0 to z1 with rounded rims."""
    prof = [(0, z0)]
    prof += list(zip(np.linspace(0, radius - fillet, 4)[1:], [z0] * 3))
    prof += arc((radius - fillet, z0 + fillet), fillet, -90, 0, fillet_steps)[1:]
    zs = np.linspace(z0 + fillet, z1 - fillet, rows + 1)
    prof += [(radius, z) for z in zs[1:]]
    prof += arc((radius - fillet, z1 - fillet), fillet, 0, 90, fillet_steps)[1:]
    prof += list(zip(np.linspace(radius - fillet, 0, 4)[1:], [z1] * 3))
    return revolve(dedupe(prof), n)


def box_axis(h, r, spacing, k):
    inner = h - r
    m = max(1, int(round(2 * inner / spacing)))
    lin = np.linspace(-inner, inner, m + 1)
    if r <= 0 or k <= 0:
        return lin
    fil = inner + r * np.tan((np.pi / 4) * np.arange(1, k + 1) / k)
    fil[-1] = h
    return np.concatenate([-fil[::-1], lin, fil])


def rounded_box(size, r, spacing, k=4, chamfer=False, center=(0, 0, 0)):
    """A box with rounded (or, chamfer=True, bevelled) edges and corners, its faces subdivided by
    about `spacing`: a cube grid pushed onto the rounded surface."""
    h = np.asarray(size, dtype=float) / 2
    coords = [box_axis(h[a], r, spacing, k) for a in range(3)]
    inner = h - r
    parts = []
    for a in range(3):
        u, v = (a + 1) % 3, (a + 2) % 3
        for sign in (1, -1):
            U, V = np.meshgrid(coords[u], coords[v], indexing="ij")
            p = np.zeros(U.shape + (3,))
            p[..., a] = sign * h[a]
            p[..., u], p[..., v] = U, V
            c = np.clip(p, -inner, inner)
            d = p - c
            norm = np.abs(d).sum(-1) if chamfer else np.linalg.norm(d, axis=-1)
            q = c + r * d / np.maximum(norm, 1e-300)[..., None] if r > 0 else p
            idx = np.arange(U.size).reshape(U.shape)
            f = quads(idx)
            if sign < 0:
                f = f[:, ::-1]
            parts.append(Mesh(q.reshape(-1, 3), f))
    return weld(merge(*parts)).moved(offset=center)


def fluted_shaft(radius, z0, z1, flutes, depth, n_per_flute, rows, taper=0.0):
    """An open tube about z whose radius has `flutes` grooves (fading out at both ends) and an
    entasis (radius shrinking by `taper` towards the top)."""
    n = flutes * n_per_flute
    theta = 2 * np.pi * np.arange(n) / n
    z = np.linspace(z0, z1, rows + 1)
    t = (z - z0) / (z1 - z0)
    fade = np.clip(np.minimum(t, 1 - t) / 0.06, 0, 1)
    groove = (0.5 + 0.5 * np.cos(flutes * theta)) ** 2
    R = radius - taper * t[None, :] - depth * groove[:, None] * fade[None, :]
    v = np.stack([R * np.cos(theta)[:, None], R * np.sin(theta)[:, None], np.broadcast_to(z, R.shape)], -1)
    idx = np.arange(n * (rows + 1)).reshape(n, rows + 1)
    return Mesh(v.reshape(-1, 3), quads(idx, periodic_u=True))


def plate_cell(cx, cy, half, hole, thickness, chamfer, n_theta, n_s, wall_rows, sides):
    """One square cell (half-width `half`) of a plate lying in z in [-t/2, t/2], with a round hole of
    radius `hole` (chamfered at both faces); `sides` lists which outer sides (+x, -x, +y, -y) get a rim."""
    t2 = thickness / 2
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    c, s = snap(np.cos(theta)), snap(np.sin(theta))
    rho = half / np.maximum(np.abs(c), np.abs(s))
    sfrac = np.linspace(0, 1, n_s + 1) ** 1.4
    rad = (hole + chamfer) + sfrac[None, :] * (rho[:, None] - hole - chamfer)
    parts = []
    for z, flip in ((t2, True), (-t2, False)):
        v = np.stack([cx + rad * c[:, None], cy + rad * s[:, None], np.full(rad.shape, z)], -1)
        f = quads(np.arange(rad.size).reshape(rad.shape), periodic_u=True)
        parts.append(Mesh(v.reshape(-1, 3), f[:, ::-1] if flip else f))
    # The hole's wall, from the top face down: chamfer, straight, chamfer.
    wall = [(hole + chamfer, t2), (hole, t2 - chamfer)]
    wall += [(hole, z) for z in np.linspace(t2 - chamfer, -t2 + chamfer, wall_rows + 1)[1:]]
    wall += [(hole + chamfer, -t2)]
    r = np.array([w[0] for w in wall])
    z = np.array([w[1] for w in wall])
    v = np.stack([cx + r[None, :] * c[:, None], cy + r[None, :] * s[:, None], np.broadcast_to(z, (n_theta, len(z)))], -1)
    parts.append(Mesh(v.reshape(-1, 3), quads(np.arange(n_theta * len(z)).reshape(n_theta, len(z)), periodic_u=True)))
    # Outer rims of the plate.
    outer = np.stack([cx + rho * c, cy + rho * s], -1)
    for side in sides:
        axis, sign = {"+x": (0, 1), "-x": (0, -1), "+y": (1, 1), "-y": (1, -1)}[side]
        on = np.abs(outer[:, axis] - ([cx, cy][axis] + sign * half)) < 1e-9
        for i in range(n_theta):
            j = (i + 1) % n_theta
            if not (on[i] and on[j]):
                continue
            zs = np.linspace(t2, -t2, 3)
            v = np.array([[outer[i, 0], outer[i, 1], zz] for zz in zs] + [[outer[j, 0], outer[j, 1], zz] for zz in zs])
            f = quads(np.arange(6).reshape(2, 3))[:, ::-1]
            parts.append(Mesh(v, f))
    return merge(*parts)


def perforated_plate(cells_x, cells_y, cell, holes, thickness, chamfer, n_theta=96, n_s=5, wall_rows=4):
    """A plate in the xy plane made of square cells, each with a round hole (holes[iy][ix] radii)."""
    parts = []
    for iy in range(cells_y):
        for ix in range(cells_x):
            cx = (ix - (cells_x - 1) / 2) * cell
            cy = (iy - (cells_y - 1) / 2) * cell
            sides = (["+x"] if ix == cells_x - 1 else []) + (["-x"] if ix == 0 else []) + \
                    (["+y"] if iy == cells_y - 1 else []) + (["-y"] if iy == 0 else [])
            parts.append(plate_cell(cx, cy, cell / 2, holes[iy][ix], thickness, chamfer, n_theta, n_s, wall_rows, sides))
    return weld(merge(*parts), grid=1e-7)


# ---------------------------------------------------------------------------------------------
# Writers. Each returns the mesh as the file holds it (float32 or the printed decimals), which is
# what the gap checks below measure.

def write_stl(path, mesh, unit_note="metres"):
    v = mesh.v.astype(np.float32)
    tri = v[mesh.f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]).astype(np.float64)
    n /= np.maximum(np.linalg.norm(n, axis=1), 1e-300)[:, None]
    record = np.zeros(len(mesh.f), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    record["n"], record["v"] = n.astype(np.float32), tri
    header = ("binary STL from make_fixtures.py (flextamp), " + unit_note).encode()[:80].ljust(80, b" ")
    with open(path, "wb") as out:
        out.write(header)
        out.write(struct.pack("<I", len(mesh.f)))
        out.write(record.tobytes())
    return Mesh(v.astype(float), mesh.f)


def decimals(mesh, digits):
    return Mesh(np.round(mesh.v, digits) + 0.0, mesh.f)


def number_rows(values, per_line, fmt):
    rows = []
    for k in range(0, len(values), per_line):
        rows.append(" ".join(fmt % x for x in values[k:k + per_line]))
    return rows


def write_dae(path, mesh, name, digits=6):
    m = decimals(mesh, digits)
    fmt = "%." + str(digits) + "f"
    points = "\n".join(number_rows(m.v.reshape(-1), 12, fmt))
    indices = "\n".join(number_rows(m.f.reshape(-1), 24, "%d"))
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><author>flextamp</author><authoring_tool>make_fixtures.py</authoring_tool></contributor>
    <created>2024-05-01T12:00:00</created>
    <modified>2024-05-01T12:00:00</modified>
    <unit name="meter" meter="1"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_effects>
    <effect id="{name}-effect"><profile_COMMON><technique sid="common"><lambert><diffuse><color>0.7 0.7 0.72 1</color></diffuse></lambert></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials>
    <material id="{name}-material" name="{name}-material"><instance_effect url="#{name}-effect"/></material>
  </library_materials>
  <library_geometries>
    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{m.v.size}">
{points}
          </float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{len(m.v)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
        <triangles material="{name}-material" count="{len(m.f)}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>
{indices}
          </p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="{name}" name="{name}" type="NODE">
        <instance_geometry url="#{name}-mesh">
          <bind_material><technique_common><instance_material symbol="{name}-material" target="#{name}-material"/></technique_common></bind_material>
        </instance_geometry>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"""
    with open(path, "w") as out:
        out.write(text)
    return m


def write_iv(path, mesh, colour=(0.8, 0.1, 0.1), digits=6):
    m = decimals(mesh, digits)
    fmt = "%." + str(digits) + "f"
    points = ",\n      ".join(fmt % x + " " + fmt % y + " " + fmt % z for x, y, z in m.v)
    faces = ",\n      ".join("%d, %d, %d, -1" % tuple(f) for f in m.f)
    text = f"""#Inventor V2.1 ascii

# Made by make_fixtures.py (flextamp). Metres.
Separator {{
  Material {{ diffuseColor {colour[0]} {colour[1]} {colour[2]} }}
  Coordinate3 {{
    point [
      {points}
    ]
  }}
  IndexedFaceSet {{
    coordIndex [
      {faces}
    ]
  }}
}}
"""
    with open(path, "w") as out:
        out.write(text)
    return m


def write_wrl(path, mesh, colour=(0.55, 0.4, 0.25), digits=6):
    m = decimals(mesh, digits)
    fmt = "%." + str(digits) + "f"
    points = ",\n          ".join(fmt % x + " " + fmt % y + " " + fmt % z for x, y, z in m.v)
    faces = ",\n        ".join("%d, %d, %d, -1" % tuple(f) for f in m.f)
    text = f"""#VRML V2.0 utf8
# Made by make_fixtures.py (flextamp). Metres.
Shape {{
  appearance Appearance {{ material Material {{ diffuseColor {colour[0]} {colour[1]} {colour[2]} }} }}
  geometry IndexedFaceSet {{
    coord Coordinate {{
      point [
          {points}
      ]
    }}
    coordIndex [
        {faces}
    ]
  }}
}}
"""
    with open(path, "w") as out:
        out.write(text)
    return m


WRITTEN = {}


def save(mesh, rel, **kw):
    """Writes mesh to models/meshes/<rel> in the format its extension names; prints its size."""
    path = os.path.join(MODELS, "meshes", rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    ext = os.path.splitext(rel)[1]
    name = os.path.splitext(os.path.basename(rel))[0]
    if ext == ".stl":
        stored = write_stl(path, mesh, **kw)
    elif ext == ".dae":
        stored = write_dae(path, mesh, name, **kw)
    elif ext == ".iv":
        stored = write_iv(path, mesh, **kw)
    elif ext == ".wrl":
        stored = write_wrl(path, mesh, **kw)
    else:
        raise ValueError(rel)
    n = len(stored.f)
    assert 5000 <= n <= 50000, f"{rel}: {n} triangles"
    print(f"  {rel:34s} {n:6d} triangles  {os.path.getsize(path) / 1024:7.0f} KiB")
    WRITTEN[rel] = stored
    return stored


# ---------------------------------------------------------------------------------------------
# Distances between meshes, to check the contact gaps as built.

def point_triangle_distance(p, a, b, c):
    """Distances from points p (n, 3) to triangles (a, b, c) (m, 3): an (n, m) array (Ericson's method)."""
    p = p[:, None, :]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp = p - b
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    cp = p - c
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    denom = np.where(np.abs(denom) < 1e-300, 1e-300, denom)
    v = vb / denom
    w = vc / denom
    closest = a + ab * v[..., None] + ac * w[..., None]
    cases = [
        ((d1 <= 0) & (d2 <= 0), a + 0 * ap),
        ((d3 >= 0) & (d4 <= d3), b + 0 * ap),
        ((d6 >= 0) & (d5 <= d6), c + 0 * ap),
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + ab * (d1 / np.where(d1 - d3 == 0, 1, d1 - d3))[..., None]),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + ac * (d2 / np.where(d2 - d6 == 0, 1, d2 - d6))[..., None]),
        ((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0),
         b + (c - b) * ((d4 - d3) / np.where((d4 - d3) + (d5 - d6) == 0, 1, (d4 - d3) + (d5 - d6)))[..., None]),
    ]
    done = np.zeros(d1.shape, dtype=bool)
    result = closest.copy()
    for cond, q in cases:
        use = cond & ~done
        result[use] = q[use]
        done |= cond
    return np.linalg.norm(p - result, axis=-1)


def one_way(points, mesh, reach):
    """Smallest distance from the points to mesh's triangles, looking only within `reach`."""
    tri = mesh.v[mesh.f]
    lo, hi = points.min(0) - reach, points.max(0) + reach
    near = np.all((tri.max(1) >= lo) & (tri.min(1) <= hi), axis=1)
    tri = tri[near]
    if len(tri) == 0:
        return np.inf
    tlo, thi = tri.min((0, 1)) - reach, tri.max((0, 1)) + reach
    points = points[np.all((points >= tlo) & (points <= thi), axis=1)]
    if len(points) == 0 or len(tri) == 0:
        return np.inf
    best = np.inf
    for k in range(0, len(points), 256):
        d = point_triangle_distance(points[k:k + 256], tri[:, 0], tri[:, 1], tri[:, 2])
        best = min(best, float(d.min()))
    return best


def mesh_gap(a, b, reach=0.005):
    """Vertex-to-triangle distance between two placed meshes, both ways (edge-edge pairs left out:
    the contacts built here are a vertex line or ring against a flat face)."""
    return min(one_way(a.v, b, reach), one_way(b.v, a, reach))


def inside_count(points, mesh):
    """How many points lie inside the closed mesh (ray casting along +z, odd crossings)."""
    tri = mesh.v[mesh.f]
    count = 0
    for p in points:
        x, y = p[0] + 1.234e-7, p[1] + 2.345e-7  # off vertices and edges
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
        ok = np.abs(det) > 1e-18
        l1 = ((b[:, 0] - x) * (c[:, 1] - y) - (c[:, 0] - x) * (b[:, 1] - y)) / np.where(ok, det, 1)
        l2 = ((c[:, 0] - x) * (a[:, 1] - y) - (a[:, 0] - x) * (c[:, 1] - y)) / np.where(ok, det, 1)
        l3 = 1 - l1 - l2
        hit = ok & (l1 >= 0) & (l2 >= 0) & (l3 >= 0)
        z = l1 * a[:, 2] + l2 * b[:, 2] + l3 * c[:, 2]
        count += int(np.count_nonzero(hit & (z > p[2])) % 2)
    return count


def volume(mesh):
    t = mesh.v[mesh.f]
    return float(np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6)


# ---------------------------------------------------------------------------------------------
# URDF and control files.

def write_text(rel, text):
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as out:
        out.write(text)


def geometry(uri, scale=None):
    s = "" if scale is None else ' scale="%g %g %g"' % (scale, scale, scale)
    return f'<geometry><mesh filename="{uri}"{s}/></geometry>'


def mesh_link(name, uri, colour, scale=None, indent="  "):
    g = geometry(uri, scale)
    return (f'{indent}<link name="{name}">\n'
            f'{indent}  <visual>{g}<material name="{name}_colour"><color rgba="{colour}"/></material></visual>\n'
            f'{indent}  <collision>{g}</collision>\n'
            f'{indent}</link>\n')


def one_link_urdf(robot, link, uri, colour, comment, scale=None):
    return (f'<?xml version="1.0"?>\n<!-- {comment} -->\n<robot name="{robot}">\n'
            + mesh_link(link, uri, colour, scale) + '</robot>\n')


# ---------------------------------------------------------------------------------------------
# The arm: a pedestal, six revolute joints (pan, shoulder, elbow, three wrist joints), a palm and
# two fingers sliding apart on prismatic joints, the right one following the left by its URDF
# <mimic> (as a Franka Panda's second finger does); arm.cntr drives both with one control, as a
# Kautham control file writes it, arm_mimic.cntr the left one only.

BASE_Z = 0.76          # the pedestal's foot stands on the floor, the base frame is 0.76 m up
GRASP_Z = 0.089        # the point between the fingers where a held can's axis is, palm frame
FINGER_Y0 = 0.010      # each finger's inner face is FINGER_Y0 + q from the palm's middle
CAN_R = 0.033
CAN_HEIGHT = 0.122
TABLE_TOP = 0.74
CAN_ON_TABLE = 0.0002  # the can's bottom above the table top
FINGER_GAP = 0.0004    # each closed finger's inner face off the can's side

ARM_JOINTS = [  # name, parent, child, type, xyz, rpy, axis, limits
    ("shoulder_pan_joint", "base_link", "shoulder_link", "revolute", (0, 0, 0.12), (0, 0, 0), (0, 0, 1), (-2.9, 2.9)),
    ("shoulder_lift_joint", "shoulder_link", "upper_arm_link", "revolute", (0, 0, 0.16), (0, 0, 0), (0, 1, 0), (-2.0, 2.0)),
    ("elbow_joint", "upper_arm_link", "forearm_link", "revolute", (0, 0, 0.40), (0, 0, 0), (0, 1, 0), (-2.6, 2.6)),
    ("wrist_1_joint", "forearm_link", "wrist_1_link", "revolute", (0, 0, 0.35), (0, 0, 0), (0, 1, 0), (-2.6, 2.6)),
    ("wrist_2_joint", "wrist_1_link", "wrist_2_link", "revolute", (0, 0, 0.10), (0, 0, 0), (1, 0, 0), (-2.0, 2.0)),
    ("wrist_3_joint", "wrist_2_link", "wrist_3_link", "revolute", (0, 0, 0.06), (0, 0, 0), (0, 0, 1), (-2.9, 2.9)),
    ("palm_joint", "wrist_3_link", "gripper_palm", "fixed", (0, 0, 0.015), (0, 0, 0), None, None),
    ("left_finger_joint", "gripper_palm", "left_finger", "prismatic", (0, FINGER_Y0, 0.041), (0, 0, 0), (0, 1, 0), (0, 0.045)),
    ("right_finger_joint", "gripper_palm", "right_finger", "prismatic", (0, -FINGER_Y0, 0.041), (0, 0, math.pi), (0, 1, 0), (0, 0.045)),
]
ARM_LINKS = [  # link, mesh (under meshes/arm/), colour
    ("base_link", "base_link.stl", "0.25 0.25 0.28 1"),
    ("shoulder_link", "shoulder_link.dae", "0.85 0.55 0.1 1"),
    ("upper_arm_link", "upper_arm_link.stl", "0.85 0.55 0.1 1"),
    ("forearm_link", "forearm_link.dae", "0.85 0.55 0.1 1"),
    ("wrist_1_link", "wrist_1_link.stl", "0.3 0.3 0.32 1"),
    ("wrist_2_link", "wrist_2_link.stl", "0.3 0.3 0.32 1"),
    ("wrist_3_link", "wrist_3_link.stl", "0.6 0.6 0.62 1"),
    ("gripper_palm", "gripper_palm.dae", "0.15 0.15 0.15 1"),
    ("left_finger", "gripper_finger.stl", "0.9 0.9 0.9 1"),
    ("right_finger", "gripper_finger.stl", "0.9 0.9 0.9 1"),
]
MOVING = [j for j in ARM_JOINTS if j[3] != "fixed"]
MIMICS = {"right_finger_joint": ("left_finger_joint", 1, 0)}  # follower: leader, multiplier, offset


def boss(radius, half_length, fillet, n, axis, at=(0, 0, 0), rows=3):
    """A rounded cylinder across a joint, its axis along 'x' or 'y'."""
    m = rounded_cylinder(radius, -half_length, half_length, fillet, n, rows)
    return m.moved(rot_x(math.pi / 2) if axis == "y" else rot_y(math.pi / 2), at)


def arm_meshes():
    n = 96
    foot = [(0, -BASE_Z), (0.12, -BASE_Z)] + arc((0.19, -BASE_Z + 0.01), 0.01, -90, 0, 5)
    foot += arc((0.19, -BASE_Z + 0.03), 0.01, 0, 90, 5)[1:]
    foot += arc((0.085, -BASE_Z + 0.055), 0.015, -90, -180, 6)
    foot += [(0.07, z) for z in np.linspace(-BASE_Z + 0.06, 0.06, 9)[1:]]
    foot += arc((0.085, 0.065), 0.015, 180, 90, 5)[1:]
    foot += arc((0.082, 0.088), 0.008, -90, 0, 5)[1:] + arc((0.082, 0.112), 0.008, 0, 90, 5)[1:]
    foot += [(0.04, 0.12), (0, 0.12)]
    save(revolve(dedupe(foot), 96), "arm/base_link.stl")
    save(merge(rounded_cylinder(0.07, 0.004, 0.2, 0.012, n, rows=4), boss(0.06, 0.075, 0.01, n, "y", (0, 0, 0.16), rows=2)),
         "arm/shoulder_link.dae")
    save(merge(boss(0.055, 0.07, 0.01, n, "y", rows=2), rounded_cylinder(0.04, 0.0, 0.40, 0.006, n, rows=5),
               boss(0.05, 0.065, 0.01, n, "y", (0, 0, 0.40), rows=2)), "arm/upper_arm_link.stl")
    save(merge(boss(0.048, 0.06, 0.008, n, "y", rows=3), rounded_cylinder(0.035, 0.0, 0.35, 0.006, n, rows=12)),
         "arm/forearm_link.dae")
    save(merge(boss(0.042, 0.05, 0.008, n, "y", rows=3), rounded_cylinder(0.032, 0.0, 0.06, 0.005, n, rows=3)),
         "arm/wrist_1_link.stl")
    save(merge(boss(0.036, 0.045, 0.007, n, "x", rows=3), rounded_cylinder(0.03, 0.0, 0.045, 0.005, n, rows=3)),
         "arm/wrist_2_link.stl")
    save(rounded_cylinder(0.035, 0.0, 0.015, 0.003, 128, rows=4, fillet_steps=7), "arm/wrist_3_link.stl")
    save(rounded_box((0.07, 0.13, 0.04), 0.004, 0.0038, k=2, chamfer=True, center=(0, 0, 0.02)), "arm/gripper_palm.dae")
    save(rounded_box((0.022, 0.014, 0.075), 0.003, 0.0016, k=3, center=(0, 0.007, 0.0375)), "arm/gripper_finger.stl")


def arm_urdf():
    text = ('<?xml version="1.0"?>\n'
            '<!-- A six-joint arm on a pedestal (base frame 0.76 m above its foot) with a parallel gripper: two\n'
            '     fingers on prismatic joints, the right one turned half a turn so that both open for positive\n'
            '     values, and following the left one by its <mimic>. Meshes as exported: STL and COLLADA, by\n'
            '     package:// names. -->\n'
            '<robot name="arm">\n')
    for link, mesh, colour in ARM_LINKS:
        text += mesh_link(link, PACKAGE + "meshes/arm/" + mesh, colour)
    for name, parent, child, kind, xyz, rpy, axis, limits in ARM_JOINTS:
        text += f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        text += '    <origin xyz="%.17g %.17g %.17g" rpy="%.17g %.17g %.17g"/>\n' % (tuple(xyz) + tuple(rpy))
        if axis is not None:
            text += '    <axis xyz="%g %g %g"/>\n' % axis
            effort, velocity = (40, 0.1) if kind == "prismatic" else (150, 3.15)
            text += f'    <limit lower="{limits[0]}" upper="{limits[1]}" effort="{effort}" velocity="{velocity}"/>\n'
        if name in MIMICS:
            text += '    <mimic joint="%s" multiplier="%g" offset="%g"/>\n' % MIMICS[name]
        text += '  </joint>\n'
    return text + '</robot>\n'


def arm_cntr(mimic=False):
    """The arm's controls: one per revolute joint and one for the gripper, which names both fingers
    (as a Kautham control file does, agreeing with the mimic) or, with mimic, the left one only."""
    names = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
    if mimic:
        what = ('one for the gripper that drives the left\n'
                '     finger: the right one follows it by its URDF <mimic>')
    else:
        what = ('one for the gripper that opens both\n'
                '     fingers together (each finger\'s axis points away from the other)')
    text = f'<?xml version="1.0"?>\n<!-- The arm: one control per revolute joint, and {what}. -->\n<ControlSet>\n'
    for control, joint in zip(names, MOVING[:6]):
        text += f'  <Control name="{control}" eigValue="1"><DOF name="arm/{joint[2]}" value="1"/></Control>\n'
    text += '  <Control name="gripper" eigValue="1">\n    <DOF name="arm/left_finger" value="1"/>\n'
    if not mimic:
        text += '    <DOF name="arm/right_finger" value="1"/>\n'
    return text + '  </Control>\n</ControlSet>\n'


def transform(rotation=np.eye(3), offset=(0, 0, 0)):
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = rotation, offset
    return t


def rpy_matrix(rpy):
    return rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0])


def axis_rotation(axis, q):
    a = np.asarray(axis, dtype=float)
    a /= np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(q) * k + (1 - math.cos(q)) * k @ k


def arm_fk(q, home=(0, 0, BASE_Z)):
    """World poses of the arm's links for the 8 joint values (6 revolute, 2 fingers), as URDF reads."""
    poses = {"base_link": transform(offset=home)}
    values = dict(zip([j[0] for j in MOVING], q))
    for name, parent, child, kind, xyz, rpy, axis, limits in ARM_JOINTS:
        t = poses[parent] @ transform(rpy_matrix(rpy), xyz)
        if kind == "revolute":
            t = t @ transform(axis_rotation(axis, values[name]))
        elif kind == "prismatic":
            t = t @ transform(offset=np.asarray(axis, dtype=float) * values[name])
        poses[child] = t
    return poses


def arm_controls(joints, finger):
    """Control values (7) of joint values: c = (q - lower) / (upper - lower); printed with 9 decimals."""
    qs = list(joints) + [finger]
    lims = [j[7] for j in MOVING[:6]] + [MOVING[6][7]]
    return ["%.9f" % ((q - lo) / (hi - lo)) for q, (lo, hi) in zip(qs, lims)]


def arm_joints_of(controls):
    """The joint values (8) the core gets from printed controls."""
    c = [float(x) for x in controls]
    lims = [j[7] for j in MOVING]
    q = [lo + v * (hi - lo) for v, (lo, hi) in zip(c[:6], lims[:6])]
    f = lims[6][0] + c[6] * (lims[6][1] - lims[6][0])
    return q + [f, f]


def arm_ik_side_grasp(d, z, pan):
    """Joint values putting the grasp point at horizontal distance d along the direction `pan`, at
    height z, the gripper horizontal and its fingers closing horizontally (elbow up)."""
    zs = BASE_Z + 0.12 + 0.16
    l2, l3 = 0.40, 0.35
    reach = 0.10 + 0.06 + 0.015 + GRASP_Z
    px, pz = d - reach, z - zs
    c3 = (px * px + pz * pz - l2 * l2 - l3 * l3) / (2 * l2 * l3)
    best = None
    for q3 in (math.acos(c3), -math.acos(c3)):
        q2 = math.atan2(px, pz) - math.atan2(l3 * math.sin(q3), l2 + l3 * math.cos(q3))
        elbow_height = l2 * math.cos(q2)
        if best is None or elbow_height > best[0]:
            best = (elbow_height, q2, q3)
    _, q2, q3 = best
    return [pan, q2, q3, math.pi / 2 - q2 - q3, 0.0, 0.0]


def placed(mesh, pose):
    return Mesh(mesh.v @ pose[:3, :3].T + pose[:3, 3], mesh.f)


# ---------------------------------------------------------------------------------------------
# Objects of the arm's scenes.

def can_mesh():
    """A drink can's profile turned with 128 facets: a domed bottom standing on a flat ring at z = 0
    (r 24 to 27 mm), a straight side of radius CAN_R from 12 to 104 mm, a neck, a rolled rim and a
    recessed lid."""
    p = arc((0, -0.0415), 0.0525, 90, 65.2, 8)
    p += [(0.0235, 0.0015), (0.024, 0.0), (0.0255, 0.0), (0.027, 0.0)]
    p += [(0.027 + 0.006 * math.cos(t), 0.012 + 0.012 * math.sin(t)) for t in np.radians(np.linspace(-90, 0, 8))[1:]]
    p += [(CAN_R, z) for z in np.linspace(0.012, 0.104, 13)[1:]]
    p += arc((0.029, 0.104), 0.004, 0, 60, 4)[1:]
    p += [(0.0295, 0.114), (0.029, 0.117)]
    p += arc((0.0285, 0.1195), 0.0025, -60, 180, 10)[1:]
    p += [(0.0255, 0.1185), (0.0245, 0.1172), (0.012, 0.1172), (0, 0.1172)]
    return revolve(dedupe(p), 128)


def table_mesh():
    top = rounded_box((0.7, 0.9, 0.03), 0.006, 0.02, k=3, center=(0, 0, TABLE_TOP - 0.015))
    legs = [rounded_cylinder(0.025, 0.0, TABLE_TOP - 0.028, 0.004, 48, rows=8).moved(offset=(x, y, 0))
            for x in (-0.30, 0.30) for y in (-0.40, 0.40)]
    return merge(top, *legs)


def crate_mesh():
    return rounded_box((0.2, 0.26, 0.3), 0.012, 0.011, k=4, center=(0, 0, 0.15))


def arm_scene():
    print("arm, table, can, crate:")
    arm_meshes()
    can = save(can_mesh(), "objects/can.iv", colour=(0.8, 0.05, 0.05))
    table = save(table_mesh(), "objects/table.dae")
    save(crate_mesh(), "objects/crate.wrl")
    write_text("models/arm.urdf", arm_urdf())
    write_text("controls/arm.cntr", arm_cntr())
    write_text("controls/arm_mimic.cntr", arm_cntr(mimic=True))
    write_text("models/table.urdf", one_link_urdf("table", "top_and_legs", PACKAGE + "meshes/objects/table.dae", "0.6 0.45 0.3 1",
                                                  "A table, 0.7 x 0.9 m, its top at 0.74 m (COLLADA, Z_UP, metres)."))
    write_text("models/can.urdf", one_link_urdf("can", "body", "meshes/objects/can.iv", "0.8 0.05 0.05 1",
                                                "A drink can, 66 mm across and 122 mm high, its frame at the middle of its bottom (Open Inventor)."))
    write_text("models/crate.urdf", one_link_urdf("crate", "body", "meshes/objects/crate.wrl", "0.55 0.4 0.25 1",
                                                  "A closed crate, 0.2 x 0.26 x 0.3 m, its frame at the middle of its bottom (VRML 2)."))
    return can, table


# ---------------------------------------------------------------------------------------------
# The mobile base's room: a floor slab, outer walls, a partition with a doorway, ten columns.

WHEEL_R = 0.08
FLOOR_GAP = 0.0005     # the floor's top below the wheels' lowest points


def wheel_mesh():
    half, fillet = 0.025, 0.01
    p = [(0, -half), (0.035, -half), (0.06, -half)] + arc((WHEEL_R - fillet, -half + fillet), fillet, -90, 0, 4)[1:]
    p += [(WHEEL_R, z) for z in np.linspace(-half + fillet, half - fillet, 5)[1:]]
    p += arc((WHEEL_R - fillet, half - fillet), fillet, 0, 90, 4)[1:] + [(0.06, half), (0.035, half), (0, half)]
    return revolve(dedupe(p), 80).moved(rot_x(-math.pi / 2))  # axis along y; a vertex ring row at the bottom


def rover_mesh():
    body = rounded_box((0.6, 0.44, 0.26), 0.02, 0.025, k=2, chamfer=True, center=(0, 0, 0.17))
    wheels = [wheel_mesh().moved(offset=(x, y, WHEEL_R)) for x in (-0.2, 0.2) for y in (-0.245, 0.245)]
    lidar = revolve(dedupe([(0, 0.30), (0.05, 0.30)] + [(0.05, z) for z in np.linspace(0.30, 0.34, 4)[1:]]
                           + arc((0, 0.34), 0.05, 0, 90, 10)[1:]), 64).moved(offset=(0.18, 0, 0))
    return merge(body, *wheels, lidar)


def fluted_column_mm():
    """A fluted column in millimetres (as a CAD export would be), 2.5 m high, its frame at the
    middle of its foot."""
    n = 80
    plinth = [(0, 0), (120, 0), (200, 0)] + [(200, z) for z in (20, 40, 60)]
    plinth += arc((175, 85), 25, -90, 90, 12)[1:]  # a torus moulding
    plinth += [(160, 112), (150, 112), (0, 112)]
    capital = [(0, 2290), (150, 2290)] + arc((150, 2320), 30, -90, 0, 6)[1:]
    capital += [(180 + 30 * math.cos(t), 2400 + 80 * math.sin(t)) for t in np.radians(np.linspace(-90, 0, 7))[1:]]
    capital += [(210, 2440), (210, 2470), (210, 2500), (100, 2500), (0, 2500)]
    shaft = fluted_shaft(150, 100, 2300, flutes=20, depth=9, n_per_flute=8, rows=26, taper=12)
    return merge(revolve(dedupe(plinth), n), shaft, revolve(dedupe(capital), n))


def tuscan_column():
    """A plain column in metres, 2.5 m high, with a torus at its foot and an astragal under the capital."""
    p = [(0, 0), (0.1, 0), (0.2, 0), (0.2, 0.03), (0.2, 0.06)] + arc((0.17, 0.09), 0.03, -90, 90, 14)[1:]
    p += arc((0.165, 0.135), 0.015, -90, -180, 5)[1:]
    p += [(0.15 - 0.02 * t * t, 0.135 + t * (2.22 - 0.135)) for t in np.linspace(0, 1, 32)[1:]]
    p += arc((0.13, 2.24), 0.02, -90, 90, 10)[1:]
    p += arc((0.13, 2.32), 0.06, -90, 0, 8)[1:] + [(0.21, 2.38), (0.21, 2.44), (0.21, 2.5), (0.1, 2.5), (0, 2.5)]
    return revolve(dedupe(p), 96)


def room_scene():
    print("mobile base, room, columns:")
    rover = save(rover_mesh(), "rover/rover.stl")
    floor = save(rounded_box((8.6, 5.6, 0.05), 0.005, 0.2, k=2, center=(0, 0, -0.025)), "room/floor_slab.stl")
    save(fluted_column_mm(), "room/column_fluted_mm.stl", unit_note="millimetres")
    save(tuscan_column(), "room/column_tuscan.dae")
    save(rounded_box((8.4, 0.12, 2.5), 0.01, 0.16, k=3, center=(0, 0, 1.25)), "room/wall_8400.stl")
    save(rounded_box((5.0, 0.12, 2.5), 0.01, 0.12, k=3, center=(0, 0, 1.25)), "room/wall_5000.stl")
    save(rounded_box((2.1, 0.12, 2.5), 0.01, 0.085, k=3, center=(0, 0, 1.25)), "room/wall_2100.stl")
    write_text("models/rover.urdf", one_link_urdf("rover", "chassis", PACKAGE + "meshes/rover/rover.stl", "0.2 0.3 0.6 1",
                                                  "A four-wheeled mobile base, 0.6 x 0.54 m, its frame on the ground under its middle: the wheels' "
                                                  "lowest points are at z = 0."))
    write_text("models/floor_slab.urdf", one_link_urdf("floor_slab", "slab", "meshes/room/floor_slab.stl", "0.5 0.5 0.5 1",
                                                       "A floor slab 8.6 x 5.6 x 0.05 m, its frame in the middle of its top face."))
    write_text("models/column_fluted.urdf", one_link_urdf("column_fluted", "column", "meshes/room/column_fluted_mm.stl", "0.9 0.88 0.8 1",
                                                          "A fluted column 2.5 m high, exported in millimetres (scale 0.001).", scale=0.001))
    write_text("models/column_tuscan.urdf", one_link_urdf("column_tuscan", "column", "meshes/room/column_tuscan.dae", "0.9 0.88 0.8 1",
                                                          "A plain column 2.5 m high (COLLADA)."))
    for length in (8400, 5000, 2100):
        write_text(f"models/wall_{length}.urdf", one_link_urdf(f"wall_{length}", "wall", f"meshes/room/wall_{length}.stl", "0.85 0.85 0.8 1",
                                                               f"A wall {length / 1000:g} m long (along x), 0.12 m thick, 2.5 m high."))
    write_text("controls/rover.cntr", '<?xml version="1.0"?>\n<!-- The mobile base: x, y and yaw (X1 = X2 = 0: upright). -->\n'
               '<ControlSet>\n  <Offset>\n    <DOF name="rover/X1" value="0"/>\n    <DOF name="rover/X2" value="0"/>\n  </Offset>\n'
               '  <Control name="x" eigValue="1"><DOF name="rover/X" value="1"/></Control>\n'
               '  <Control name="y" eigValue="1"><DOF name="rover/Y" value="1"/></Control>\n'
               '  <Control name="yaw" eigValue="1"><DOF name="rover/X3" value="1"/></Control>\n</ControlSet>\n')
    return rover, floor


# ---------------------------------------------------------------------------------------------
# The maze and the plate.

def maze_scene():
    print("maze:")
    save(rounded_cylinder(0.12, 0.02, 0.12, 0.015, 128, rows=8, fillet_steps=8), "maze/puck.stl")
    save(rounded_box((0.1, 3.4, 0.4), 0.008, 0.045, k=3, center=(0, 0, 0.15)), "maze/wall_long.stl")
    save(rounded_box((0.45, 0.1, 0.4), 0.008, 0.016, k=3, center=(0, 0, 0.15)), "maze/wall_short.stl")
    save(rounded_box((0.45, 0.1, 0.4), 0.01, 0.0125, k=2, chamfer=True, center=(0, 0, 0.15)), "maze/wall_short_chamfered.iv", colour=(0.3, 0.5, 0.3))
    write_text("models/puck.urdf", one_link_urdf("puck", "body", PACKAGE + "meshes/maze/puck.stl", "0.1 0.4 0.8 1",
                                                 "A small round robot, 0.24 m across, 0.1 m high."))
    write_text("models/maze_wall_long.urdf", one_link_urdf("maze_wall_long", "wall", "meshes/maze/wall_long.stl", "0.7 0.7 0.6 1",
                                                           "A maze wall 3.4 m long (along y), 0.1 m thick."))
    write_text("models/maze_wall_short.urdf", one_link_urdf("maze_wall_short", "wall", "meshes/maze/wall_short.stl", "0.7 0.7 0.6 1",
                                                            "A short maze wall 0.45 m long (along x)."))
    write_text("models/maze_wall_short_iv.urdf", one_link_urdf("maze_wall_short_iv", "wall", "meshes/maze/wall_short_chamfered.iv", "0.3 0.5 0.3 1",
                                                               "A short maze wall 0.45 m long (along x), chamfered (Open Inventor)."))
    write_text("controls/puck.cntr", '<?xml version="1.0"?>\n<!-- The puck: x and y; upright, no yaw. -->\n<ControlSet>\n  <Offset>\n'
               '    <DOF name="puck/X1" value="0"/>\n    <DOF name="puck/X2" value="0"/>\n    <DOF name="puck/X3" value="0"/>\n  </Offset>\n'
               '  <Control name="x" eigValue="1"><DOF name="puck/X" value="1"/></Control>\n'
               '  <Control name="y" eigValue="1"><DOF name="puck/Y" value="1"/></Control>\n</ControlSet>\n')


HOLE_R = 0.1
BAR = (0.3, 0.08, 0.08)
BAR_CHAMFER = 0.01


def flyer_scene():
    print("free-flying bar, perforated plate:")
    save(rounded_box(BAR, BAR_CHAMFER, 0.005, k=2, chamfer=True), "flyer/bar.dae")
    holes = [[0.05, 0.05, 0.05], [0.05, HOLE_R, 0.05], [0.05, 0.05, 0.05]]
    plate = perforated_plate(3, 3, 0.6, holes, 0.04, 0.004)
    save(plate.moved(rot_y(math.pi / 2)), "flyer/perforated_plate.stl")
    write_text("models/bar.urdf", one_link_urdf("bar", "body", PACKAGE + "meshes/flyer/bar.dae", "0.8 0.6 0.1 1",
                                                "A bar 0.3 x 0.08 x 0.08 m with chamfered edges (10 mm), its frame at its middle."))
    write_text("models/perforated_plate.urdf", one_link_urdf("perforated_plate", "plate", "meshes/flyer/perforated_plate.stl", "0.6 0.6 0.65 1",
                                                             "A plate 1.8 x 1.8 x 0.04 m standing in the yz plane: a hole of 0.2 m in its "
                                                             "middle, eight of 0.1 m around it, all chamfered (4 mm)."))
    write_text("controls/bar.cntr", '<?xml version="1.0"?>\n<!-- The bar: position and orientation, one control each. -->\n<ControlSet>\n'
               + "".join(f'  <Control name="{d.lower()}" eigValue="1"><DOF name="bar/{d}" value="1"/></Control>\n'
                         for d in ("X", "Y", "Z", "X1", "X2", "X3")) + '</ControlSet>\n')


# ---------------------------------------------------------------------------------------------
# Problems.

def planner_block(name, seconds, queries, extra=()):
    params = [("_Max Planning Time", seconds), ("_Speed Factor", 1), ("_Simplify Solution", 2), ("_Incremental (0/1)", 0)] + list(extra)
    text = "  <Planner>\n    <Parameters>\n      <Name>%s</Name>\n" % name
    text += "".join(f'      <Parameter name="{k}">{v}</Parameter>\n' for k, v in params)
    text += "    </Parameters>\n    <Queries>\n"
    for init, goal in queries:
        text += "      <Query>\n        <Init>%s</Init>\n        <Goal>%s</Goal>\n      </Query>\n" % (" ".join(init), " ".join(goal))
    return text + "    </Queries>\n  </Planner>\n"


def home(x, y, z, th=0.0, axis=(0, 0, 1)):
    return '<Home X="%.10g" Y="%.10g" Z="%.10g" WX="%g" WY="%g" WZ="%g" TH="%.12g"/>' % (x, y, z, axis[0], axis[1], axis[2], th)


def obstacle(urdf, name, pose):
    return f'  <Obstacle obstacle="models/{urdf}" scale="1">\n    {pose}\n    <KauthamName name="{name}"/>\n  </Obstacle>\n'


def problem(name, comment, robot, obstacles, controls, planner, extra=""):
    return (f'<?xml version="1.0"?>\n<!-- {comment} -->\n<Problem name="{name}">\n{robot}{"".join(obstacles)}{extra}'
            f'  <Controls robot="controls/{controls}"/>\n{planner}</Problem>\n')


def yaw_pose(x, y, z, yaw):
    return transform(rot_z(yaw), (x, y, z))


def show_gap(label, gap, low, high):
    ok = low <= gap <= high
    print(f"  {label:58s} {gap * 1000:8.4f} mm {'(ok)' if ok else '!! outside [%g, %g] mm' % (low * 1000, high * 1000)}")
    assert ok, label


TABLE1 = (0.65, 0.0, 0.0)         # table centre (x, y, yaw)
TABLE2 = (-0.05, -0.82, math.pi / 2)
CRATE = (0.62, 0.22)
GRASP = (0.55, -0.3)              # distance from the pedestal's axis, direction
PLACE = (0.60, -1.45)
FOLDED = [1.3, -0.5, 2.3, 0.7, 0.0, 0.0]
FOLDED_FINGERS = 0.8              # gripper control: fingers open


def arm_problems(can, table):
    z_grasp = TABLE_TOP + CAN_ON_TABLE + CAN_HEIGHT / 2
    finger = CAN_R + FINGER_GAP - FINGER_Y0
    grasp_q = arm_ik_side_grasp(GRASP[0], z_grasp, GRASP[1])
    place_q = arm_ik_side_grasp(PLACE[0], z_grasp, PLACE[1])
    folded = arm_controls(FOLDED, FOLDED_FINGERS * 0.045)
    grasp = arm_controls(grasp_q, finger)
    place = arm_controls(place_q, finger)
    can_at = {}
    for label, controls in (("grasp", grasp), ("place", place)):
        poses = arm_fk(arm_joints_of(controls))
        centre = poses["gripper_palm"] @ np.array([0, 0, GRASP_Z, 1])
        yaw = GRASP[1] if label == "grasp" else PLACE[1]
        can_at[label] = yaw_pose(centre[0], centre[1], TABLE_TOP + CAN_ON_TABLE, yaw)
        assert abs(centre[2] - z_grasp) < 1e-7, centre
    cx, cy = can_at["grasp"][0, 3], can_at["grasp"][1, 3]
    px, py = can_at["place"][0, 3], can_at["place"][1, 3]

    print("contact gaps (vertices as written, point-to-triangle both ways):")
    table_poses = {"table": yaw_pose(TABLE1[0], TABLE1[1], 0, TABLE1[2]), "table2": yaw_pose(TABLE2[0], TABLE2[1], 0, TABLE2[2])}
    for label, controls, support in (("grasp", grasp, "table"), ("place", place, "table2")):
        poses = arm_fk(arm_joints_of(controls))
        can_world = placed(can, can_at[label])
        table_world = placed(table, table_poses[support])
        show_gap(f"{label}: can bottom above {support} top", mesh_gap(can_world, table_world), 0.0, 0.0003)
        assert inside_count(can_world.v[can_world.v[:, 2] < TABLE_TOP + 0.003], table_world) == 0
        for side in ("left_finger", "right_finger"):
            f = placed(WRITTEN["arm/gripper_finger.stl"], poses[side])
            show_gap(f"{label}: {side} inner face off the can's side", mesh_gap(f, can_world), 0.00005, 0.0005)
            near = can_world.v[np.linalg.norm(can_world.v[:, :2] - f.v[:, :2].mean(0), axis=1) < 0.03]
            assert inside_count(near, f) == 0 and inside_count(f.v, can_world) == 0, side
        for link, mesh, _ in ARM_LINKS[:8]:
            g = mesh_gap(placed(WRITTEN["arm/" + mesh], poses[link]), can_world, reach=0.01)
            assert g > 0.01, (label, link, g)
    print("  (every other arm link is more than 10 mm from the can at the grasp and at the place)")

    robot = ('  <Robot robot="models/arm.urdf" scale="1">\n    ' + home(0, 0, BASE_Z) + '\n  </Robot>\n')
    tables = [obstacle("table.urdf", "table", home(TABLE1[0], TABLE1[1], 0, TABLE1[2]))]
    crate = obstacle("crate.urdf", "crate", home(CRATE[0], CRATE[1], TABLE_TOP + 0.0005))
    can_grasp = obstacle("can.urdf", "can", home(cx, cy, TABLE_TOP + CAN_ON_TABLE, GRASP[1]))
    write_text("arm_grasp.xml", problem(
        "arm_grasp",
        "Generated by make_fixtures.py. A six-joint arm on a pedestal with a parallel gripper (meshes:\n"
        "     STL and COLLADA) beside a table (COLLADA) holding a crate (VRML 2) and a drink can (Open Inventor,\n"
        "     128 facets). From folded, fingers open, to a side grasp of the can, fingers closed on it.\n"
        "     In contact at the goal: each finger's inner face %.2f mm from the can's side (the planner must\n"
        "     open the fingers to get there). The can stands %.2f mm above the table top (obstacle on obstacle,\n"
        "     not checked). The crate stands between the folded arm and the can." % (FINGER_GAP * 1000, CAN_ON_TABLE * 1000),
        robot, tables + [crate, can_grasp], "arm.cntr", planner_block("omplRRTConnect", 30, [(folded, grasp)])))
    tables.append(obstacle("table.urdf", "table2", home(TABLE2[0], TABLE2[1], 0, TABLE2[2])))
    write_text("arm_place.xml", problem(
        "arm_place",
        "Generated by make_fixtures.py. The arm of arm_grasp.xml holding the can (attached to the palm at the\n"
        "     first query's Init, the grasp): from the can resting on the table to the can resting on a second\n"
        "     table. In contact at both ends: the carried can's bottom %.2f mm above the table top it stands\n"
        "     on (the can is checked against both tables and the crate; not against the palm and fingers)." % (CAN_ON_TABLE * 1000),
        robot, tables + [crate, can_grasp], "arm.cntr", planner_block("omplRRTConnect", 10, [(grasp, place)]),
        extra='  <InitialAttachedObstacle robot="arm" link="gripper_palm" obstacle="can"/>\n'))
    return grasp, place


ROOM_X, ROOM_Y = (0.4, 7.6), (0.4, 4.6)
FLUTED = [(1.7, 1.0), (1.7, 4.0), (2.9, 1.75), (5.1, 3.25), (6.3, 2.5)]
TUSCAN = [(1.7, 2.5), (2.9, 3.25), (5.1, 1.75), (6.3, 1.0), (6.3, 4.0)]


def room_problem(rover, floor):
    def controls(x, y, yaw_turns):
        return ["%.9f" % ((x - ROOM_X[0]) / (ROOM_X[1] - ROOM_X[0])), "%.9f" % ((y - ROOM_Y[0]) / (ROOM_Y[1] - ROOM_Y[0])), "%.9f" % yaw_turns]
    start, goal = (0.8, 2.5, 0.0), (7.2, 2.5, 0.5)
    floor_world = floor.moved(offset=(4.0, 2.5, -FLOOR_GAP))
    for label, (x, y, turns) in (("start", start), ("goal", goal)):
        r = placed(rover, yaw_pose(x, y, 0, 2 * math.pi * turns))
        show_gap(f"{label}: mobile base's wheels above the floor slab", mesh_gap(r, floor_world), 0.0001, 0.001)
    print("  (the wheels' lowest points are at z = 0 whatever the yaw: a vertex ring row at the bottom)")
    robot = ('  <Robot robot="models/rover.urdf" scale="1">\n'
             f'    <Limits name="X" min="{ROOM_X[0]}" max="{ROOM_X[1]}"/>\n    <Limits name="Y" min="{ROOM_Y[0]}" max="{ROOM_Y[1]}"/>\n'
             '    <Limits name="Z" min="0" max="0"/>\n    ' + home(0, 0, 0) + '\n  </Robot>\n')
    z = -FLOOR_GAP
    obs = [obstacle("floor_slab.urdf", "floor", home(4.0, 2.5, z))]
    obs += [obstacle("wall_8400.urdf", "wall_south", home(4.0, -0.06, z)), obstacle("wall_8400.urdf", "wall_north", home(4.0, 5.06, z))]
    obs += [obstacle("wall_5000.urdf", "wall_west", home(-0.06, 2.5, z, math.pi / 2)),
            obstacle("wall_5000.urdf", "wall_east", home(8.06, 2.5, z, math.pi / 2))]
    obs += [obstacle("wall_2100.urdf", "partition_south", home(4.0, 1.05, z, math.pi / 2)),
            obstacle("wall_2100.urdf", "partition_north", home(4.0, 3.95, z, math.pi / 2))]
    obs += [obstacle("column_fluted.urdf", f"column_fluted_{k + 1}", home(x, y, z)) for k, (x, y) in enumerate(FLUTED)]
    obs += [obstacle("column_tuscan.urdf", f"column_tuscan_{k + 1}", home(x, y, z)) for k, (x, y) in enumerate(TUSCAN)]
    write_text("base_columns.xml", problem(
        "base_columns",
        "Generated by make_fixtures.py. A four-wheeled mobile base (one STL mesh; x, y, yaw) crosses a room\n"
        "     8 x 5 m from west to east, turning round, through a doorway 0.8 m wide in a partition, among ten\n"
        "     columns (five fluted, STL in millimetres with scale 0.001; five plain, COLLADA) and mesh walls.\n"
        "     In contact along the whole motion: the floor slab's top is %.2f mm below the wheels' lowest points." % (FLOOR_GAP * 1000),
        robot, obs, "rover.cntr", planner_block("omplRRTConnect", 10, [(controls(*start), controls(*goal))])))
    return controls(*start), controls(*goal)


MAZE = (0.2, 3.8)


def maze_problem():
    def controls(x, y):
        return ["%.9f" % ((v - MAZE[0]) / (MAZE[1] - MAZE[0])) for v in (x, y)]
    robot = ('  <Robot robot="models/puck.urdf" scale="1">\n'
             f'    <Limits name="X" min="{MAZE[0]}" max="{MAZE[1]}"/>\n    <Limits name="Y" min="{MAZE[0]}" max="{MAZE[1]}"/>\n'
             '    <Limits name="Z" min="0" max="0"/>\n    ' + home(0, 0, 0) + '\n  </Robot>\n')
    obs = [obstacle("maze_wall_long.urdf", "wall_1", home(0.9, 1.7, 0)), obstacle("maze_wall_long.urdf", "wall_2", home(1.8, 2.3, 0)),
           obstacle("maze_wall_long.urdf", "wall_3", home(2.7, 1.7, 0)),
           obstacle("maze_wall_short.urdf", "stub_1", home(1.175, 1.4, 0)),
           obstacle("maze_wall_short_iv.urdf", "stub_2", home(1.525, 2.6, 0)),
           obstacle("maze_wall_short.urdf", "stub_3", home(2.425, 2.0, 0))]
    write_text("maze_prm.xml", problem(
        "maze_prm",
        "Generated by make_fixtures.py. A 2-D maze of mesh walls 0.1 m thick in a 4 x 4 m square (three long\n"
        "     walls and three stubs, STL, one stub Open Inventor) for a round robot 0.24 m across moving in x\n"
        "     and y, solved with a PRM: from the south-west corner over, under and over the walls to the\n"
        "     south-east corner. Nothing is in contact; the stubs leave gaps of 0.35 m.",
        robot, obs, "puck.cntr", planner_block("omplPRM", 10, [(controls(0.45, 0.45), controls(3.3, 0.5))], [("MaxNearestNeighbors", 10)])))
    return controls(0.45, 0.45), controls(3.3, 0.5)


FLY_X, FLY_Y, FLY_Z = (-0.9, 0.9), (-0.2, 0.2), (0.8, 1.2)


def flyer_problem():
    def controls(x, y, z, r1, r2, r3):
        c = [(x - FLY_X[0]) / (FLY_X[1] - FLY_X[0]), (y - FLY_Y[0]) / (FLY_Y[1] - FLY_Y[0]), (z - FLY_Z[0]) / (FLY_Z[1] - FLY_Z[0]), r1, r2, r3]
        return ["%.9f" % v for v in c]
    corner = math.hypot(BAR[1] / 2, BAR[1] / 2 - BAR_CHAMFER)
    robot = ('  <Robot robot="models/bar.urdf" scale="1">\n'
             f'    <Limits name="X" min="{FLY_X[0]}" max="{FLY_X[1]}"/>\n    <Limits name="Y" min="{FLY_Y[0]}" max="{FLY_Y[1]}"/>\n'
             f'    <Limits name="Z" min="{FLY_Z[0]}" max="{FLY_Z[1]}"/>\n    ' + home(0, 0, 0) + '\n  </Robot>\n')
    obs = [obstacle("perforated_plate.urdf", "plate", home(0, 0, 1.0))]
    init, goal = controls(-0.5, 0, 1.0, 0, 0, 0.25), controls(0.5, 0, 1.0, 0.5, 0, 0)
    write_text("body_through_hole.xml", problem(
        "body_through_hole",
        "Generated by make_fixtures.py. A free-flying bar %.2f m long, %.2f x %.2f m across with %d mm\n"
        "     chamfers (COLLADA), passes through the %.1f m hole of a perforated plate 1.8 x 1.8 x 0.04 m (STL) that\n"
        "     stands at x = 0: from lying along y at x = -0.5 to standing along z at x = 0.5. It must turn its\n"
        "     length along x to fit: its section's corners are %.1f mm from its axis, the hole's radius is\n"
        "     %d mm, a clearance of %.1f mm (%.0f %% of the bar's length). Its centre stays within 0.2 m of the\n"
        "     hole's axis (Limits), so it cannot go round the plate. Nothing is in contact."
        % (BAR[0], BAR[1], BAR[2], BAR_CHAMFER * 1000, 2 * HOLE_R, corner * 1000, HOLE_R * 1000, (HOLE_R - corner) * 1000,
           (HOLE_R - corner) / BAR[0] * 100),
        robot, obs, "bar.cntr", planner_block("omplRRTConnect", 10, [(init, goal)], [("Range", 0.1)])))
    return init, goal


def main():
    can, table = arm_scene()
    room = room_scene()
    maze_scene()
    flyer_scene()
    arm_problems(can, table)
    room_problem(*room)
    maze_problem()
    flyer_problem()
    total = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(HERE) for f in fs)
    print(f"{len(WRITTEN)} meshes, {sum(len(m.f) for m in WRITTEN.values())} triangles; the folder holds {total / 2 ** 20:.1f} MiB")


if __name__ == "__main__":
    main()
