#!/usr/bin/python3
"""Writes a robot as ROS stacks ship them, and a 4-step task of it, for the renderer's tests and
benchmark (issue 25, item 13): a Panda-like 7-joint arm with a two-finger hand (the second finger
a mimic joint), described in a package `heavy_arm_description` whose URDF names its meshes by
package:// URIs: finely tessellated visual meshes (about 120,000 triangles in all, as a
manufacturer's visuals are) and coarse collision meshes (a few hundred triangles a link), binary
STL, with URDF materials. Beside it, a Kautham problem (the arm on a table, three blocks resting
on it), its control file, and a task file: a Transit to the first block, a Transfer of it onto the second, a
Transit back above the table and a Transfer of the second block, the rows interpolated between
configurations found by this script's own inverse kinematics.

The demo in this folder (demo/arm_table: the arm stacking the blocks, configs/) is this script's
output with coarse visual meshes (--visual coarse: a few thousand triangles in all), so that the
repository holds no megabytes of them; the renderer's tests write the fine ones at test time.

usage: make_models.py OUT_DIR [--visual fine|coarse]    (prints the problem's and the task's paths)
"""
import math
import sys
from pathlib import Path

import numpy as np

# The Panda's published kinematics: joint origins (xyz, rpy) in the parent link, and limits.
ARM = [((0, 0, 0.333), (0, 0, 0), (-2.8973, 2.8973)),
       ((0, 0, 0), (-math.pi / 2, 0, 0), (-1.7628, 1.7628)),
       ((0, -0.316, 0), (math.pi / 2, 0, 0), (-2.8973, 2.8973)),
       ((0.0825, 0, 0), (math.pi / 2, 0, 0), (-3.0718, -0.0698)),
       ((-0.0825, 0.384, 0), (-math.pi / 2, 0, 0), (-2.8973, 2.8973)),
       ((0, 0, 0), (math.pi / 2, 0, 0), (-0.0175, 3.7525)),
       ((0.088, 0, 0), (math.pi / 2, 0, 0), (-2.8973, 2.8973))]
FLANGE = (0, 0, 0.107)
HAND_ROTATION = -math.pi / 4
FINGER_ORIGIN = (0, 0, 0.0584)
TCP = 0.1034 + 0.107        # link 7 to the point between the fingertips, along its z
LINKS = [f"link{i}" for i in range(8)] + ["hand", "leftfinger", "rightfinger"]
COLOURS = {"link": "0.9 0.9 0.92 1", "hand": "0.25 0.25 0.28 1", "finger": "0.25 0.25 0.28 1"}
TABLE_TOP = 0.0
READY = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]      # the Panda's "ready" pose
ABOVE = [0.3, -0.3, 0, -2.2, 0, 1.9, 0.785]          # the hand over the table, to the left
# Resting on the table (its top at z 0): 5 cm cubes, their frames at their centres.
BLOCKS = {"block_red": (0.45, -0.25, 0.025), "block_blue": (0.45, 0.25, 0.025), "block_green": (0.6, 0.0, 0.025)}
BLOCK_COLOURS = {"block_red": "0.85 0.15 0.1 1", "block_blue": "0.15 0.3 0.85 1", "block_green": "0.1 0.6 0.2 1"}
VISUAL_DETAIL = {"fine": (112, 18), "coarse": (32, 4)}   # capsules' (points around, rings): ~110,000 / ~3,000 triangles


def rotation(rpy):
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def transform(xyz, rpy, angle=0.0):
    t = np.eye(4)
    t[:3, :3] = rotation(rpy) @ rotation((0, 0, angle))
    t[:3, 3] = xyz
    return t


def tool(q):
    """World pose (4x4) of the point between the fingertips, the arm's base at the origin."""
    t = np.eye(4)
    for (xyz, rpy, _), angle in zip(ARM, q):
        t = t @ transform(xyz, rpy, angle)
    return t @ transform((0, 0, TCP), (0, 0, HAND_ROTATION))


def ik(target, seed):
    """Joint angles putting the fingertips' middle at target, the hand pointing down (damped least
    squares on position and the tool's z axis, numerical Jacobian, within the limits)."""
    q = np.array(seed, dtype=float)
    low, high = np.array([l for _, _, (l, _) in ARM]), np.array([h for _, _, (_, h) in ARM])

    def error(q):
        t = tool(q)
        return np.concatenate([target - t[:3, 3], np.array([0, 0, -1.0]) - t[:3, 2]])
    for _ in range(300):
        e = error(q)
        if np.linalg.norm(e) < 1e-6:
            return q
        jacobian = np.stack([(error(q + d) - e) / -1e-6 for d in np.eye(7) * 1e-6], axis=1)
        q = np.clip(q + jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + 1e-4 * np.eye(6), e), low, high)
    raise RuntimeError(f"no IK solution for {target}")


def capsule(start, end, radius, around, rings):
    """A closed capsule from start to end (triangles, outward), `around` segments about its axis,
    `rings` rings per cap and along the cylinder."""
    start, end = np.asarray(start, float), np.asarray(end, float)
    axis = end - start
    length = np.linalg.norm(axis)
    z = axis / length if length > 1e-9 else np.array([0, 0, 1.0])
    x = np.cross(z, [1, 0, 0] if abs(z[0]) < 0.9 else [0, 1, 0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    # Profile from the bottom pole to the top one: (distance along z, radius).
    cap = [(-radius * math.cos(a), radius * math.sin(a)) for a in np.linspace(0, math.pi / 2, rings + 1)]
    profile = cap + [(length * k / rings, radius) for k in range(1, rings)] + [(length + radius * math.sin(a), radius * math.cos(a))
                                                                               for a in np.linspace(0, math.pi / 2, rings + 1)]
    angles = np.linspace(0, 2 * math.pi, around, endpoint=False)
    h, r = np.array(profile).T
    ring = np.cos(angles)[:, None] * x + np.sin(angles)[:, None] * y                 # (around, 3)
    grid = start + h[:, None, None] * z + r[:, None, None] * ring                      # (rings, around, 3)
    nxt = np.roll(grid, -1, axis=1)
    a, b, c, d = grid[:-1], nxt[:-1], grid[1:], nxt[1:]
    triangles = np.concatenate([np.stack([a, b, d], axis=2), np.stack([a, d, c], axis=2)]).reshape(-1, 3, 3)
    area = np.linalg.norm(np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0]), axis=1)
    return triangles[area > 1e-14]   # the poles' rings are points


def box_triangles(size, centre=(0, 0, 0)):
    h = np.asarray(size) / 2
    c = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h + centre
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return np.array([t for a, b, cc, d in quads for t in ((c[a], c[b], c[cc]), (c[a], c[cc], c[d]))])


def write_stl(path, triangles):
    """Binary STL, written whole."""
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)
    record = np.zeros(len(triangles), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    record["n"], record["v"] = normals, triangles
    tmp = path.with_suffix(".tmp")
    with open(tmp, "wb") as f:
        f.write(b"heavy_arm fixture".ljust(80, b" ") + np.uint32(len(triangles)).tobytes() + record.tobytes())
    tmp.replace(path)


def link_segment(i):
    """The capsule of link i: from its origin to the joint after it (joint i + 1, or the flange), in its frame."""
    return (0, 0, 0), ARM[i][0] if i < len(ARM) else FLANGE


def meshes(package, visual="fine"):
    """Visual (fine, or coarse) and collision (coarse) meshes of every link; the total visual triangles."""
    total = 0
    for kind, (around, rings) in (("visual", VISUAL_DETAIL[visual]), ("collision", (16, 3))):
        folder = package / "meshes" / kind
        folder.mkdir(parents=True, exist_ok=True)
        for i in range(8):
            start, end = link_segment(i)
            radius = 0.04 if i < 4 else 0.035   # links two joints apart (2 and 4 at the elbow) stay clear
            # Short of both joints (links two apart do not meet there); link 0 just above the table.
            start, end = np.asarray(start, float), np.asarray(end, float)
            trim = min(0.05, np.linalg.norm(end - start) / 3) * (end - start) / max(np.linalg.norm(end - start), 1e-12)
            t = capsule((0, 0, radius + 0.005) if i == 0 else start + trim, end - trim, radius, around, rings)
            write_stl(folder / f"link{i}.stl", t)
            total += len(t) if kind == "visual" else 0
        hand = np.concatenate([capsule((0, -0.09, 0.03), (0, 0.09, 0.03), 0.03, around, rings),
                               box_triangles((0.04, 0.2, 0.03), (0, 0, 0.02))])
        finger = capsule((0, 0.01, 0.0), (0, 0.01, 0.045), 0.009, around // 2, rings)
        write_stl(folder / "hand.stl", hand)
        write_stl(folder / "finger.stl", finger)
        total += (len(hand) + 2 * len(finger)) if kind == "visual" else 0
    return total


def urdf():
    def link(name, mesh, colour, rpy="0 0 0"):
        geometry = lambda kind: f'<geometry><mesh filename="package://heavy_arm_description/meshes/{kind}/{mesh}.stl"/></geometry>'
        return (f'  <link name="{name}">\n    <visual><origin rpy="{rpy}"/>{geometry("visual")}<material name="{colour}"/></visual>\n'
                f'    <collision><origin rpy="{rpy}"/>{geometry("collision")}</collision>\n  </link>\n')
    fmt = lambda v: " ".join(f"{x:g}" for x in v)
    text = '<?xml version="1.0"?>\n<!-- Generated by make_models.py: a Panda-like arm. -->\n<robot name="heavy_arm">\n'
    text += "".join(f'  <material name="{n}"><color rgba="{rgba}"/></material>\n' for n, rgba in COLOURS.items())
    for i in range(8):
        text += link(f"link{i}", f"link{i}", "link")
    text += link("hand", "hand", "hand") + link("leftfinger", "finger", "finger") + link("rightfinger", "finger", "finger", rpy="0 0 3.14159265")
    for i, (xyz, rpy, (low, high)) in enumerate(ARM):
        text += (f'  <joint name="joint{i + 1}" type="revolute"><parent link="link{i}"/><child link="link{i + 1}"/>'
                 f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><axis xyz="0 0 1"/>'
                 f'<limit lower="{low}" upper="{high}" effort="87" velocity="2.175"/></joint>\n')
    text += (f'  <joint name="hand_joint" type="fixed"><parent link="link7"/><child link="hand"/>'
             f'<origin xyz="{fmt(FLANGE)}" rpy="0 0 {HAND_ROTATION:g}"/></joint>\n')
    for side, axis, mimic in (("left", "0 1 0", ""), ("right", "0 -1 0", '<mimic joint="finger_joint1"/>')):
        number = 1 if side == "left" else 2
        text += (f'  <joint name="finger_joint{number}" type="prismatic"><parent link="hand"/><child link="{side}finger"/>'
                 f'<origin xyz="{fmt(FINGER_ORIGIN)}"/><axis xyz="{axis}"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/>'
                 f'{mimic}</joint>\n')
    return text + "</robot>\n"


def single_body(name, size, rgba):
    return (f'<?xml version="1.0"?>\n<robot name="{name}">\n  <link name="{name}">\n'
            f'    <visual><geometry><box size="{size}"/></geometry><material name="{name}"><color rgba="{rgba}"/></material></visual>\n'
            f'    <collision><geometry><box size="{size}"/></geometry></collision>\n  </link>\n</robot>\n')


def controls_text(q, opening):
    """The controls of arm.cntr for joint angles: each control moves one joint (offset 0.5), so it
    is the joint's value normalised within its limits (scripts/controls_of.py computes the same)."""
    values = [(v - low) / (high - low) for v, (_, _, (low, high)) in zip(q, ARM)] + [opening / 0.04]
    return " ".join(f"{v:.6g}" for v in values)


def problem():
    blocks = "".join(f'  <Obstacle obstacle="models/{name}.urdf" scale="1">\n    <Home X="{x}" Y="{y}" Z="{z}" WX="0" WY="0" WZ="1" TH="0"/>\n'
                     f'    <KauthamName name="{name}"/>\n  </Obstacle>\n' for name, (x, y, z) in BLOCKS.items())
    return f"""<?xml version="1.0"?>
<!-- Generated by make_models.py: the arm on a table, three blocks. -->
<Problem name="heavy_arm_blocks">
  <Robot robot="heavy_arm_description/urdf/heavy_arm.urdf" scale="1">
    <Home X="0" Y="0" Z="{TABLE_TOP}" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Obstacle obstacle="models/table.urdf" scale="1">
    <Home X="0.35" Y="0" Z="{TABLE_TOP - 0.025}" WX="0" WY="0" WZ="1" TH="0"/>
    <KauthamName name="table"/>
  </Obstacle>
{blocks}  <Controls robot="arm.cntr"/>
  <Planner>
    <Parameters><Name>omplRRTConnect</Name><Parameter name="_Max Planning Time">5</Parameter></Parameters>
    <Queries><Query><Init>{controls_text(READY, 0.035)}</Init><Goal>{controls_text(ABOVE, 0.035)}</Goal></Query></Queries>
  </Planner>
</Problem>
"""


def controls():
    joints = "".join(f'  <Control name="joint{i}" eigValue="1"><DOF name="heavy_arm/link{i}" value="1"/></Control>\n' for i in range(1, 8))
    return ('<?xml version="1.0"?>\n<ControlSet>\n  <Offset><DOF name="heavy_arm/X1" value="0"/><DOF name="heavy_arm/X2" value="0"/>'
            '<DOF name="heavy_arm/X3" value="0"/></Offset>\n' + joints +
            '  <Control name="gripper" eigValue="1"><DOF name="heavy_arm/leftfinger" value="1"/>'
            '<DOF name="heavy_arm/rightfinger" value="1"/></Control>\n</ControlSet>\n')


def row(q, opening):
    """A GetPath row: the base pose, then one value per link after the root (hand: fixed, 0)."""
    return [0, 0, TABLE_TOP, 0, 0, 0, 1] + list(q) + [0, opening, opening]


def task():
    ready = np.array(READY)
    red, blue = (np.array(BLOCKS[b]) for b in ("block_red", "block_blue"))
    at_red = ik(red, ready)
    on_blue = ik(blue + [0, 0, 0.05], at_red)
    above = ik(np.array([0.4, 0, 0.35]), on_blue)
    at_blue = ik(blue, above)
    on_table = ik(np.array([0.3, -0.3, 0.025]), at_blue)

    def path(a, b, opening, rows=120):
        return [row(a + (b - a) * k / (rows - 1), opening) for k in range(rows)]
    segments = [("Transit", path(ready, at_red, 0.035), ""), ("Transfer", path(at_red, on_blue, 0.025), "block_red"),
                ("Transit", path(on_blue, above, 0.035) + path(above, at_blue, 0.035)[1:], ""),
                ("Transfer", path(at_blue, on_table, 0.025), "block_blue")]
    fmt = lambda v: " ".join(f"{x:.6g}" for x in v)
    text = "<?xml version='1.0' encoding='UTF-8'?>\n<Task name=\"heavy_arm_blocks.xml\">\n  <Initialstate>\n"
    text += "".join(f'    <Object object="{n}">{fmt(p)} 0 0 1 0</Object>\n' for n, p in BLOCKS.items()) + "  </Initialstate>\n"
    for kind, rows, obj in segments:
        attrs = f' object="{obj}" robot="0" link="8"' if obj else ""   # link 8: the hand (links in URDF order, root first)
        text += f"  <{kind}{attrs}>\n" + "".join(f"    <Conf>{fmt(r)}</Conf>\n" for r in rows) + f"  </{kind}>\n"
    return text + "</Task>\n"


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def main(out, visual="fine"):
    out = Path(out)
    package = out / "heavy_arm_description"
    write(package / "package.xml", '<?xml version="1.0"?>\n<package format="2"><name>heavy_arm_description</name><version>0.1.0</version>'
          '<description>make_models.py</description><maintainer email="none@example.com">none</maintainer>'
          '<license>BSD</license><buildtool_depend>catkin</buildtool_depend></package>\n')
    triangles = meshes(package, visual)
    write(package / "urdf" / "heavy_arm.urdf", urdf())
    write(out / "models" / "table.urdf", single_body("table", "0.9 1.0 0.05", "0.55 0.4 0.25 1"))
    for name, rgba in BLOCK_COLOURS.items():
        write(out / "models" / f"{name}.urdf", single_body(name, "0.05 0.05 0.05", rgba))
    write(out / "arm.cntr", controls())
    write(out / "heavy_arm_blocks.xml", problem())
    write(out / "heavy_arm_task.xml", task())
    print(f"problem: {out / 'heavy_arm_blocks.xml'}\ntask: {out / 'heavy_arm_task.xml'}\nvisual triangles: {triangles}")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[2] == "--visual" and sys.argv[3] in VISUAL_DETAIL:
        main(sys.argv[1], sys.argv[3])
    elif len(sys.argv) == 2:
        main(sys.argv[1])
    else:
        sys.exit(__doc__)
