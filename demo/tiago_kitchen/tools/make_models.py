#!/usr/bin/python3
"""Writes the URDF models of the TIAGo kitchen demo into ../models/ (run it again after editing).

The robot is our own TIAGo-like model, written from the kinematic facts of the public TIAGo
description (joint origins, axes and limits; soft limits narrowed as PAL does for planning) with
simple collision geometry (boxes and cylinders) and two visual meshes generated here, an STL base
and a COLLADA head. Links follow Kautham's TIAGo layout, so that link
14 is arm_tool_link: base_link (root), 2 wheels, torso, head, 7 arm links, tool, gripper, 2 fingers.
"""
import math
from pathlib import Path

import numpy as np

MODELS = Path(__file__).resolve().parent.parent / "models"
BASE_HEIGHT = 0.0985  # base_footprint -> base_link: the root sits on the floor here

# name, type, parent, child, xyz, rpy, axis, (lower, upper), soft margin
JOINTS = [
    ("wheel_right_joint", "fixed", "base_link", "wheel_right_link", (0, -0.2022, BASE_HEIGHT), (-1.5708, 0, 0), None, None, 0),
    ("wheel_left_joint", "fixed", "base_link", "wheel_left_link", (0, 0.2022, BASE_HEIGHT), (-1.5708, 0, 0), None, None, 0),
    ("torso_fixed_joint", "fixed", "base_link", "torso_fixed_link", (-0.062, 0, 0.193 + BASE_HEIGHT), (0, 0, 0), None, None, 0),
    ("torso_lift_joint", "prismatic", "torso_fixed_link", "torso_lift_link", (0, 0, 0.597), (0, 0, 0), (0, 0, 1), (0, 0.35), 0),
    ("head_1_joint", "revolute", "torso_lift_link", "head_1_link", (0.182, 0, 0), (0, 0, 0), (0, 0, 1), (-1.3090, 1.3090), 0.07),
    ("head_2_joint", "revolute", "head_1_link", "head_2_link", (0.005, 0, 0.098), (1.5708, 0, 0), (0, 0, 1), (-1.0472, 0.7854), 0.07),
    ("arm_1_joint", "revolute", "torso_lift_link", "arm_1_link", (0.15505, 0.014, -0.151), (0, 0, -1.5708), (0, 0, 1), (0, 2.7489), 0.07),
    ("arm_2_joint", "revolute", "arm_1_link", "arm_2_link", (0.125, 0.0195, -0.031), (1.5708, 0, 0), (0, 0, 1), (-1.5708, 1.0908), 0.07),
    ("arm_3_joint", "revolute", "arm_2_link", "arm_3_link", (0.0895, 0, -0.0015), (-1.5708, 0, 1.5708), (0, 0, 1), (-3.5343, 1.5708), 0.07),
    ("arm_4_joint", "revolute", "arm_3_link", "arm_4_link", (-0.02, -0.027, -0.222), (-1.5708, -1.5708, 0), (0, 0, 1), (-0.3927, 2.3562), 0.07),
    ("arm_5_joint", "revolute", "arm_4_link", "arm_5_link", (-0.162, 0.02, 0.027), (1.5708, -1.5708, -1.5708), (0, 0, 1), (-2.0944, 2.0944), 0.02),
    ("arm_6_joint", "revolute", "arm_5_link", "arm_6_link", (0, 0, 0.15), (0, -1.5708, -1.5708), (0, 0, 1), (-1.4137, 1.4137), 0.02),
    ("arm_7_joint", "revolute", "arm_6_link", "arm_7_link", (0, 0, 0), (1.5708, 0, 1.5708), (0, 0, 1), (-2.0944, 2.0944), 0.02),
    ("arm_tool_joint", "fixed", "arm_7_link", "arm_tool_link", (0, 0, 0.046), (1.5708, -1.5708, 3.1416), None, None, 0),
    ("gripper_joint", "fixed", "arm_tool_link", "gripper_link", (0.01, 0, 0), (1.5708, 1.5708, -1.5708), None, None, 0),
    ("gripper_right_finger_joint", "prismatic", "gripper_link", "gripper_right_finger_link", (0, 0, 0), (0, 0, 0), (1, 0, 0), (0, 0.045), 0),
    ("gripper_left_finger_joint", "prismatic", "gripper_link", "gripper_left_finger_link", (0, 0, 0), (0, 0, 0), (-1, 0, 0), (0, 0.045), 0),
]
LINK_ORDER = ["base_link", "wheel_right_link", "wheel_left_link", "torso_fixed_link", "torso_lift_link", "head_1_link",
              "head_2_link"] + [f"arm_{i}_link" for i in range(1, 8)] + ["arm_tool_link", "gripper_link",
                                                                       "gripper_right_finger_link", "gripper_left_finger_link"]


def box(size, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("box", size, xyz, rpy)


def cylinder(radius, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return ("cylinder", (radius, length), xyz, rpy)


def segment(v, radius, short_of_end=0.0):
    """A cylinder along the link from its origin towards point v (the next joint), stopping
    short_of_end before it so that links two joints apart do not overlap at the joint."""
    v = np.array(v, dtype=float)
    length = float(np.linalg.norm(v)) - short_of_end
    z = v / np.linalg.norm(v)
    pitch = math.atan2(math.hypot(z[0], z[1]), z[2])  # rotate z onto v: yaw about z, then pitch about y
    yaw = math.atan2(z[1], z[0])
    return cylinder(radius, length, tuple(z * length / 2), (0, pitch, yaw))


GEOMETRY = {
    "base_link": [cylinder(0.27, 0.26, (0, 0, 0.155))],
    "wheel_right_link": [cylinder(0.0985, 0.04)],
    "wheel_left_link": [cylinder(0.0985, 0.04)],
    "torso_fixed_link": [box((0.4, 0.25, 0.04), (0.085, 0, 0.02)), box((0.25, 0.25, 0.1), (0, 0, 0.05)),
                         box((0.15, 0.2, 0.5), (-0.05, 0, 0.25))],
    "torso_lift_link": [box((0.22, 0.26, 0.2), (-0.03, 0, -0.06))],
    "head_1_link": [box((0.08, 0.12, 0.08), (0, 0, 0.05))],
    "head_2_link": [box((0.2, 0.15, 0.25), (0.03, 0.06, 0))],
    "arm_1_link": [segment((0.125, 0.0195, -0.031), 0.055)],
    "arm_2_link": [segment((0.0895, 0, -0.0015), 0.05)],
    "arm_3_link": [segment((-0.02, -0.027, -0.222), 0.05)],
    "arm_4_link": [segment((-0.162, 0.02, 0.027), 0.045)],
    "arm_5_link": [segment((0, 0, 0.15), 0.045, 0.08)],
    "arm_6_link": [cylinder(0.04, 0.06)],
    "arm_7_link": [cylinder(0.035, 0.04, (0, 0, 0.03))],
    "arm_tool_link": [box((0.006, 0.006, 0.006))],  # Kautham needs a visual on every link; this one is inside the wrist
    "gripper_link": [box((0.05, 0.12, 0.09), (0, 0, -0.06))],
    "gripper_right_finger_link": [box((0.01, 0.05, 0.11), (0.011, 0, -0.165))],
    "gripper_left_finger_link": [box((0.01, 0.05, 0.11), (-0.011, 0, -0.165))],
}


def cylinder_triangles(radius, length, sides=24):
    """A closed cylinder about z, centred at the origin, as triangles."""
    ring = [(radius * math.cos(2 * math.pi * k / sides), radius * math.sin(2 * math.pi * k / sides)) for k in range(sides)]
    top, bottom = length / 2, -length / 2
    triangles = []
    for k in range(sides):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % sides]
        triangles += [((0, 0, top), (x0, y0, top), (x1, y1, top)), ((0, 0, bottom), (x1, y1, bottom), (x0, y0, bottom)),
                      ((x0, y0, bottom), (x1, y1, bottom), (x1, y1, top)), ((x0, y0, bottom), (x1, y1, top), (x0, y0, top))]
    return triangles


def box_triangles(sx, sy, sz):
    c = [(x * sx / 2, y * sy / 2, z * sz / 2) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return [t for a, b, q, d in quads for t in ((c[a], c[b], c[q]), (c[a], c[q], c[d]))]


def stl(name, triangles):
    lines = [f"solid {name}"]
    for t in triangles:
        lines += ["facet normal 0 0 0", "outer loop"] + [f"vertex {fmt(v)}" for v in t] + ["endloop", "endfacet"]
    return "\n".join(lines + [f"endsolid {name}"]) + "\n"


def collada(name, triangles):
    points = [v for t in triangles for v in t]
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="{name}" name="{name}"><mesh>
      <source id="{name}-positions">
        <float_array id="{name}-array" count="{3 * len(points)}">{" ".join(fmt(p) for p in points)}</float_array>
        <technique_common><accessor source="#{name}-array" count="{len(points)}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
      <triangles count="{len(triangles)}"><input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
        <p>{" ".join(str(i) for i in range(len(points)))}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="{name}-node">
    <instance_geometry url="#{name}"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"""


def fmt(values):
    return " ".join(f"{v:.6g}" for v in values)


def geometry_xml(kind, size):
    if kind == "box":
        return f'<box size="{fmt(size)}"/>'
    return f'<cylinder radius="{size[0]:.6g}" length="{size[1]:.6g}"/>'


# Links drawn with a generated mesh instead of their collision primitive (one STL, one COLLADA:
# both read by assimp).
VISUAL_MESHES = {"base_link": "meshes/base.stl", "head_2_link": "meshes/head.dae"}


def link_xml(name, shapes, rgba="0.7 0.7 0.7 1"):
    parts = [f'  <link name="{name}">']
    for kind, size, xyz, rpy in shapes:
        origin = f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/>'
        visual = f'<mesh filename="{VISUAL_MESHES[name]}"/>' if name in VISUAL_MESHES else geometry_xml(kind, size)
        parts.append(f'    <visual>{origin}<geometry>{visual}</geometry>'
                     f'<material name="m_{name}"><color rgba="{rgba}"/></material></visual>')
        parts.append(f'    <collision>{origin}<geometry>{geometry_xml(kind, size)}</geometry></collision>')
    parts.append("  </link>")
    return "\n".join(parts)


def robot_urdf():
    out = ['<?xml version="1.0"?>', "<!-- Generated by tools/make_models.py: a TIAGo-like robot of our own. -->",
           '<robot name="tiago">']
    for link in LINK_ORDER:
        out.append(link_xml(link, GEOMETRY[link]))
    for name, kind, parent, child, xyz, rpy, axis, limits, margin in JOINTS:
        out.append(f'  <joint name="{name}" type="{kind}">')
        out.append(f'    <parent link="{parent}"/><child link="{child}"/>')
        out.append(f'    <origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/>')
        if axis:
            out.append(f'    <axis xyz="{fmt(axis)}"/>')
            out.append(f'    <limit lower="{limits[0]}" upper="{limits[1]}" effort="10" velocity="1"/>')
            if margin:
                out.append(f'    <safety_controller soft_lower_limit="{limits[0] + margin:.4f}" '
                           f'soft_upper_limit="{limits[1] - margin:.4f}" k_position="20" k_velocity="20"/>')
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def single_body_urdf(name, shapes, rgba):
    return "\n".join(['<?xml version="1.0"?>', "<!-- Generated by tools/make_models.py. -->", f'<robot name="{name}">',
                      link_xml("body", shapes, rgba), "</robot>"]) + "\n"


# The arm folded for navigation (radians; torso in metres): every arm link within 0.21 m of the base
# axis, found by sampling configurations of this model that stay free when each joint moves a little.
FOLDED = {"torso_lift_link": 0.0, "arm_1_link": 0.1243, "arm_2_link": -1.2855, "arm_3_link": -0.0846, "arm_4_link": 2.2792,
          "arm_5_link": -0.4630, "arm_6_link": -0.6392, "arm_7_link": 0.0, "head_1_link": 0.0, "head_2_link": 0.0,
          "gripper_right_finger_link": 0.0405, "gripper_left_finger_link": 0.0405}  # gripper open (control 0.9)
# Reaching over counter A beside the objects, gripper at about (0.75, -0.4, 1.1) (the arm problem's goal).
REACH = {"torso_lift_link": 0.3277, "arm_1_link": 0.1287, "arm_2_link": -0.2319, "arm_3_link": -2.0532, "arm_4_link": 1.5317,
         "arm_5_link": -2.0321, "arm_6_link": 0.8973, "arm_7_link": 0.0}
ARM = ["torso_lift_link"] + [f"arm_{i}_link" for i in range(1, 8)]
BASE_LIMITS = (-3.0, 3.0)  # the problems' <Limits> for X and Y
REGIONS = {"A": (0.25, 0.0, 0.0), "B": (0.0, 0.85, math.pi / 2)}  # base x, y, yaw at each counter


def parameter(link, value):
    """Normalised DOF parameter of a joint value, within the soft limits."""
    joint = next(j for j in JOINTS if j[3] == link)
    lower, upper = joint[7]
    lower, upper = lower + joint[8], upper - joint[8]
    return (value - lower) / (upper - lower)


def base_parameters(x, y, yaw):
    lo, hi = BASE_LIMITS
    return {"X": (x - lo) / (hi - lo), "Y": (y - lo) / (hi - lo), "X3": (yaw / (2 * math.pi)) % 1.0}


def controls_xml(offsets, controls):
    out = ['<?xml version="1.0"?>', "<!-- Generated by tools/make_models.py. -->", "<ControlSet>", "  <Offset>"]
    # The base upright: Kautham's default offset 0.5 for X1 and X2 would lay it on its side.
    offsets = {"X1": 0.0, "X2": 0.0, **offsets}
    out += [f'    <DOF name="tiago/{n}" value="{v:.6f}"/>' for n, v in offsets.items()]
    out.append("  </Offset>")
    for name, dofs in controls:
        out.append(f'  <Control name="{name}" eigValue="1">')
        out += [f'    <DOF name="tiago/{d}" value="1"/>' for d in dofs]
        out.append("  </Control>")
    out.append("</ControlSet>")
    return "\n".join(out) + "\n"


def write_controls(folder):
    folder.mkdir(exist_ok=True)
    folded = {link: parameter(link, v) for link, v in FOLDED.items()}
    (folder / "base.cntr").write_text(controls_xml(folded, [("X", ["X"]), ("Y", ["Y"]), ("yaw", ["X3"])]))
    arm = [("torso", ["torso_lift_link"])] + [(f"arm_{i}", [f"arm_{i}_link"]) for i in range(1, 8)] + \
          [("gripper", ["gripper_right_finger_link", "gripper_left_finger_link"])]
    # Offsets only for what a control set does not move: a controlled DOF keeps offset 0.5, so that
    # its control equals its normalised value.
    head = {link: v for link, v in folded.items() if link.startswith("head")}
    for region, pose in REGIONS.items():
        (folder / f"arm_counter{region}.cntr").write_text(controls_xml({**base_parameters(*pose), **head}, arm))
    # The arm wherever the base stands: a configuration without <Regioncontrols> writes the base's
    # pose into a copy of it (flextamp.bases).
    (folder / "arm.cntr").write_text(controls_xml(head, arm))


def obstacle_xml(urdf, name, x, y, z, th=0.0):
    return f"""  <Obstacle obstacle="models/{urdf}" scale="1">
    <Home X="{x}" Y="{y}" Z="{z}" WX="0" WY="0" WZ="1" TH="{th}"/>
    <KauthamName name="{name}"/>
  </Obstacle>"""


SCENE = [("counter.urdf", "counterA", 1.0, 0.0, 0.0), ("counter.urdf", "counterB", 0.0, 1.6, 0.0, 1.5707963),
         ("can.urdf", "redcan", 0.8, -0.05, 0.905), ("can.urdf", "greencan", 0.75, -0.3, 0.905),
         ("glass.urdf", "glassA", 0.9, 0.35, 0.905), ("glass.urdf", "glassB", 0.3, 1.45, 0.905)]


# RRT-Connect's step in the [0,1]^n control space. Kautham's demos use 0.05; on this scene 0.5 plans
# the arm about ten times faster (docs/benchmarks.md), the motion still checked every centimetre.
RANGE = 0.5


def problem_xml(name, controls, init, goal, comment):
    robot = f"""  <Robot robot="models/tiago.urdf" scale="1">
    <Limits name="X" min="{BASE_LIMITS[0]}" max="{BASE_LIMITS[1]}"/>
    <Limits name="Y" min="{BASE_LIMITS[0]}" max="{BASE_LIMITS[1]}"/>
    <Limits name="Z" min="0" max="0"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>"""
    params = "\n".join(f'      <Parameter name="{k}">{v}</Parameter>' for k, v in [
        ("_Max Planning Time", 10), ("_Speed Factor", 1), ("_Simplify Solution", 1), ("_Incremental (0/1)", 0), ("Range", RANGE)])
    return f"""<?xml version="1.0"?>
<!-- Generated by tools/make_models.py. {comment} -->
<Problem name="{name}">
{robot}
{chr(10).join(obstacle_xml(*o) for o in SCENE)}
  <Controls robot="controls/{controls}"/>
  <Planner>
    <Parameters>
      <Name>omplRRTConnect</Name>
{params}
    </Parameters>
    <Queries>
      <Query>
        <Init>{fmt(init)}</Init>
        <Goal>{fmt(goal)}</Goal>
      </Query>
    </Queries>
  </Planner>
</Problem>
"""


def write_problems(folder):
    arm = lambda pose: [parameter(link, pose[link]) for link in ARM] + [parameter("gripper_right_finger_link", FOLDED["gripper_right_finger_link"])]
    base = lambda region: [base_parameters(*REGIONS[region])[k] for k in ("X", "Y", "X3")]
    (folder / "tiago_kitchen_arm_A.xml").write_text(problem_xml(
        "tiago_kitchen_arm_A", "arm_counterA.cntr", arm(FOLDED), arm(REACH),
        "Arm and torso at counter A, base fixed: from folded to reaching over the counter."))
    (folder / "tiago_kitchen_base.xml").write_text(problem_xml(
        "tiago_kitchen_base", "base.cntr", base("A"), base("B"),
        "Navigation with the arm folded (X, Y, yaw): from counter A to counter B."))


def main():
    MODELS.mkdir(exist_ok=True)
    (MODELS / "meshes").mkdir(exist_ok=True)
    (MODELS / "meshes/base.stl").write_text(stl("base", cylinder_triangles(0.27, 0.26)))
    (MODELS / "meshes/head.dae").write_text(collada("head", box_triangles(0.2, 0.15, 0.25)))
    (MODELS / "tiago.urdf").write_text(robot_urdf())
    # Frames at the bottom centre, so a Home Z equal to the counter height puts an object on it.
    (MODELS / "counter.urdf").write_text(single_body_urdf("counter", [box((0.6, 1.2, 0.9), (0, 0, 0.45))], "0.6 0.45 0.3 1"))
    (MODELS / "can.urdf").write_text(single_body_urdf("can", [cylinder(0.03, 0.11, (0, 0, 0.055))], "0.8 0.1 0.1 1"))
    (MODELS / "glass.urdf").write_text(single_body_urdf("glass", [cylinder(0.035, 0.12, (0, 0, 0.06))], "0.6 0.8 0.9 0.6"))
    write_controls(MODELS.parent / "controls")
    write_problems(MODELS.parent)
    (MODELS / "wall.urdf").write_text(single_body_urdf("wall", [box((0.1, 4.0, 1.5), (0, 0, 0.75))], "0.9 0.9 0.85 1"))


if __name__ == "__main__":
    main()
