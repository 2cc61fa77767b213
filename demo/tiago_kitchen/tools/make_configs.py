#!/usr/bin/python3
"""Writes the TAMP configurations of the kitchen demo into ../configs/.

Grasp and placement configurations are computed once with the motion server's IK of the tool
link (start `rosrun flextamp kautham_node` first), then stored in the files: instances 1-3 use
them as given configurations; instance 4 gives only grasp transforms and a pose region (in the
world frame, x y z and axis-angle, as the published configurations write it), and the client runs the IK;
instance 8 does the same for both cans with one Pick, one Place and one Move, for any can;
instance 9 is instance 4 with no grasp transform and no pose region: grasps from the can's and the
gripper's geometry, placements on counter B's top; instance 10 writes no configuration at all: one
element per action type, the bases sampled where the arm reaches.
Instances 5-7 (and their variants, the objects shifted along the counters) need what the first
symbolic plan does not know: each grasp or placement is computed with the obstacles that would
be in its way moved off the counters, then the scene is set so that they are in the way.
"""
import math
import sys
from pathlib import Path

import rospy

from flextamp.motion import MotionServer
from flextamp.poses import compose

HERE = Path(__file__).resolve().parent.parent
PROBLEM = HERE / "tiago_kitchen_base.xml"
TOOL_LINK = 14  # arm_tool_link: the link that holds the object, and the IK target
OPEN = 0.9  # gripper control while grasping: fingers 4 cm apart from the centre, around a 3 cm can
ARM_FOLDED = [0, 0.0208, 0.0854, 0.6807, 0.9973, 0.3884, 0.2707, 0.5, OPEN]  # the robot travels with the gripper open
REGION_BASE = {"COUNTERA": [0.541667, 0.5, 0.0], "COUNTERB": [0.5, 0.641667, 0.25]}
ARM_CONTROLS = {"COUNTERA": "controls/arm_counterA.cntr", "COUNTERB": "controls/arm_counterB.cntr"}
# Gripper (arm_tool_link) poses in the frame of a can (its bottom centre): the fingertips' middle
# lies 0.175 m along the tool's x axis, the fingers open along its z axis.
GRASPS = {
    "lateral": [-0.175, 0.0, 0.08, -0.7071068, 0.0, 0.0, 0.7071068],    # from the can's -x side, high enough for the gripper body to clear the counter
    "top": [0.0, 0.0, 0.255, -0.5, 0.5, 0.5, 0.5],                      # from above
}
# A top grasp turned 45 degrees about the can's axis: its fingers close across a can standing
# diagonally behind (instance 5's green can, whose other grasps hit the red can).
TURNED_TOP = compose([0, 0, 0, 0, 0, math.sin(math.pi / 8), math.cos(math.pi / 8)], GRASPS["top"])
AWAY = (2.5, 2.5, 0.0)  # off the counters: an obstacle out of the way while a grasp is computed
HOMES = {"redcan": (0.8, -0.05, 0.905), "greencan": (0.75, -0.3, 0.905), "glassA": (0.9, 0.35, 0.905),
         "glassB": (0.3, 1.45, 0.905)}  # as in tiago_kitchen_base.xml
FEEDBACK = """  <Feedback>
    <!-- every grasp collided with a PDDL object: it obstructs the object to pick -->
    <Collision action="pick" fact="(obstructs ?obstacle ?object)"/>
    <!-- every placement collided with a PDDL object: the region is occupied -->
    <Collision action="place" fact="(occupied ?region)"/>
  </Feedback>
"""
POSE_REGION_B = [-0.25, 0.1, 1.4, 1.5, 0.905, 0, 0, 1, math.pi / 2]   # world frame, YAW["COUNTERB"]
YAW = {"COUNTERA": [0, 0, 0, 1], "COUNTERB": [0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)]}  # can frames face the robot


def fmt(values):
    return " ".join(f"{v:.5g}" for v in values)


def ik(motion, region, target):
    """A collision-free configuration placing the gripper at target, or None."""
    motion.use_controls(ARM_CONTROLS[region])
    try:
        conf = motion.ik(0, TOOL_LINK, target, ARM_FOLDED)
    except Exception as e:  # noqa: BLE001 - reported; the grasp is left out
        print(f"  no grasp at {region} for {fmt(target)}: {e}")
        return None
    return conf


def manipulation_xml(tag, obj, kautham, region, configurations, extra, link=True):
    """A Pick or Place element: its geometry, the given configurations, then extra lines. kautham
    None: an element for any object (obj a PDDL variable), whose <Obj> <Initial> gives."""
    lines = [f'    <{tag} robot="TIAGO" object="{obj}" region="{region}">',
             (f"      <Obj>{kautham}</Obj> " if kautham else "      ") + "<Rob>0</Rob>" + (f" <Link>{TOOL_LINK}</Link>" if link else ""),
             f"      <Cont>{ARM_CONTROLS[region]}</Cont>",
             f"      <Regioncontrols>{fmt(ARM_FOLDED)}</Regioncontrols>"]
    lines += [f'      <Graspconf grasp="{name}">{fmt(conf)}</Graspconf>' for name, conf in (configurations or {}).items()]
    return "\n".join(lines + extra + [f"    </{tag}>"])


def pick_xml(obj, kautham, region, grasps=None, transforms=False, pose=None):
    extra = [f'      <Grasptransf grasp="{n}">{fmt(t)}</Grasptransf>' for n, t in GRASPS.items()] if transforms else []
    extra += [f"      <Pose>{fmt(pose)}</Pose>"] if pose else []
    return manipulation_xml("Pick", obj, kautham, region, grasps, extra)


def place_xml(obj, kautham, region, placements=None, pose_region=None):
    extra = [f"      <Poseregion>{fmt(pose_region)}</Poseregion>"] if pose_region else []
    return manipulation_xml("Place", obj, kautham, region, placements, extra, link=False)


MOVE = f"""    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <Conf>{fmt(REGION_BASE["COUNTERA"])}</Conf> <Conf>{fmt(REGION_BASE["COUNTERB"])}</Conf>
    </Move>"""


# The counter tops' extents, x and y (world frame), for the facts computed from the scene.
SCENE_FACTS = """  <Facts in="in" handempty="handempty">
    <Region name="COUNTERA">0.7 1.3 -0.6 0.6</Region>
    <Region name="COUNTERB">-0.6 0.6 1.3 1.9</Region>
  </Facts>
"""


def config_xml(comment, problem, objects, actions, feedback=""):
    states = "\n".join(f'      <Object name="{n}" kthname="{k}">{fmt(p)}</Object>' for n, k, p in objects)
    return f"""<?xml version="1.0"?>
<!-- Generated by tools/make_configs.py. {comment} -->
<Config>
  <Problemfiles>
    <pddldomain name="pddl/domain.pddl"/>
    <pddlproblem name="pddl/{problem}"/>
    <kautham name="tiago_kitchen_base.xml"/>
    <directory name=".."/>
  </Problemfiles>
  <States>
    <Initial>
{states}
      <Robot name="TIAGO" controlfile="controls/base.cntr">{fmt(REGION_BASE["COUNTERA"])}</Robot>
    </Initial>
  </States>
  <Actions>
{chr(10).join(actions)}
  </Actions>
{feedback}</Config>
"""


def axis_angle(position):
    return list(position) + [0, 0, 1, 0]


def grasps_for(motion, position, region, names=GRASPS):
    """The grasp configurations (by name) of a can at position, where IK finds them."""
    can = list(position) + YAW[region]
    found = {name: ik(motion, region, compose(can, t)) for name, t in names.items()}
    found = {name: conf for name, conf in found.items() if conf is not None}
    if not found:
        sys.exit(f"no grasp at all for a can at {position} at {region}")
    return found


def main():
    rospy.init_node("make_configs", anonymous=True)
    motion = MotionServer()
    motion.open(str(PROBLEM))
    motion.use_controls("controls/arm_counterA.cntr")
    motion.place_robots(ARM_FOLDED)

    # Objects rest 5 mm above the counters (0.9 m): an object touching the counter when grasped
    # would collide with it as soon as it is attached.
    red_a, green_a, red_other = (0.8, -0.05, 0.905), (0.75, -0.3, 0.905), (0.75, -0.15, 0.905)
    red_b, green_b = (-0.15, 1.45, 0.905), (0.1, 1.45, 0.905)
    out = HERE / "configs"
    out.mkdir(exist_ok=True)
    objects = [("REDCAN", "redcan", axis_angle(red_a)), ("GREENCAN", "greencan", axis_angle(green_a))]
    place_red = grasps_for(motion, red_b, "COUNTERB")
    (out / "1_redcan_a_to_b.xml").write_text(config_xml(
        "Instance 1: the red can from counter A to counter B, with given grasp and placement configurations.",
        "redcan_a_to_b.pddl", objects,
        [pick_xml("REDCAN", "redcan", "COUNTERA", grasps_for(motion, red_a, "COUNTERA")), MOVE,
         place_xml("REDCAN", "redcan", "COUNTERB", place_red)]))
    moved = [("REDCAN", "redcan", axis_angle(red_other)), ("GREENCAN", "greencan", axis_angle(green_a))]
    (out / "2_redcan_other_pose.xml").write_text(config_xml(
        "Instance 2: as instance 1 with the red can elsewhere on counter A: only this file changes.",
        "redcan_a_to_b.pddl", moved,
        [pick_xml("REDCAN", "redcan", "COUNTERA", grasps_for(motion, red_other, "COUNTERA")), MOVE,
         place_xml("REDCAN", "redcan", "COUNTERB", place_red)]))
    (out / "3_both_cans.xml").write_text(config_xml(
        "Instance 3: both cans to counter B; the move back is the move there reversed.",
        "both_cans_a_to_b.pddl", objects,
        [pick_xml("REDCAN", "redcan", "COUNTERA", grasps_for(motion, red_a, "COUNTERA")),
         pick_xml("GREENCAN", "greencan", "COUNTERA", grasps_for(motion, green_a, "COUNTERA")), MOVE,
         place_xml("REDCAN", "redcan", "COUNTERB", place_red),
         place_xml("GREENCAN", "greencan", "COUNTERB", grasps_for(motion, green_b, "COUNTERB"))]))
    (out / "4_redcan_by_ik.xml").write_text(config_xml(
        "Instance 4: no grasp or placement configurations: grasps from grasp transforms and the can's pose, "
        "placements sampled in a pose region, both by inverse kinematics.",
        "redcan_a_to_b.pddl", objects,
        [pick_xml("REDCAN", "redcan", "COUNTERA", transforms=True), MOVE,
         place_xml("REDCAN", "redcan", "COUNTERB", pose_region=POSE_REGION_B)]))
    write_any_can_instance(out, objects)
    write_geometry_instance(out, objects)
    write_sampled_bases_instance(out, objects)
    for shift, suffix in ((0.0, ""), (-0.1, "b")):
        write_feedback_instances(motion, out, shift, suffix)
    print(f"written: {sorted(p.name for p in out.glob('*.xml'))}")


def write_any_can_instance(out, objects):
    """Instance 8: instance 3's task with one element per action type, for any can, and the facts of
    where the cans stand from the scene (issue 21, items 4 and 5)."""
    (out / "8_any_can.xml").write_text(config_xml(
        "Instance 8: both cans to counter B with one element per action type: the Pick and the Place stand for "
        "any can (object=\"?can\"), each can's Kautham name comes from Initial, grasps from grasp transforms "
        "where the can stands, placements sampled in a pose region; the problem states only where the robot is, "
        "the cans' regions and the empty hand come from the scene (Facts).",
        "both_cans_from_scene.pddl", objects,
        [pick_xml("?can", None, "COUNTERA", transforms=True), MOVE,
         place_xml("?can", None, "COUNTERB", pose_region=POSE_REGION_B)], SCENE_FACTS))


def write_geometry_instance(out, objects):
    """Instance 9: instance 4 with nothing of the grasps or placements written (issue 21, items 1 and
    2): the grasps are computed from the can's geometry for the gripper the URDF's finger joints
    make, the placements on counter B's top within its <Facts> region."""
    (out / "9_redcan_from_geometry.xml").write_text(config_xml(
        "Instance 9: instance 4 with no grasp transform and no pose region: the Pick's grasps are computed from "
        "the can's collision geometry for the gripper of link 14 (its finger joints in the URDF), the Place puts "
        "the can on counter B's top, within the region's box of Facts.",
        "redcan_a_to_b.pddl", objects,
        [pick_xml("REDCAN", "redcan", "COUNTERA"), MOVE, place_xml("REDCAN", "redcan", "COUNTERB")], SCENE_FACTS))


def write_sampled_bases_instance(out, objects):
    """Instance 10: both cans to counter B with nothing but the problem files, the initial poses and
    one element per action type (issue 21): no <Regioncontrols> (the Pick and the Place stand where
    the robot is, under the arm's control file wherever the base stands), no <Conf> (each Move's goal
    is a base pose sampled for the Pick or Place after it), grasps and placements from geometry, the
    facts from the scene."""
    general = [
        '    <Pick robot="TIAGO">\n      <Rob>0</Rob> <Link>14</Link> <Cont>controls/arm.cntr</Cont>\n    </Pick>',
        '    <Move robot="TIAGO">\n      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>\n    </Move>',
        '    <Place robot="TIAGO">\n      <Rob>0</Rob> <Cont>controls/arm.cntr</Cont>\n    </Place>']
    (out / "10_both_cans_nothing_written.xml").write_text(config_xml(
        "Instance 10: both cans to counter B, with one element per action type and no configuration written: "
        "the Pick and the Place stand where the robot is, each Move's goal is a base pose sampled for the step "
        "after it (the arm reaching the grasps or placements from there), grasps and placements from geometry, "
        "the facts from the scene.",
        "both_cans_from_scene.pddl", objects, general, SCENE_FACTS))


def arrange(motion, positions):
    """The named obstacles at their positions (x y z), the others at home."""
    for name, home in HOMES.items():
        motion.set_object_pose(name, axis_angle(positions.get(name, home)))


def write_feedback_instances(motion, out, shift, suffix):
    """Instances 5-7, the objects on counter A moved by shift along y, on counter B by -shift along x
    (the other way, the lateral grasp at B is out of the arm's reach)."""
    def on_a(x, y):
        return (x, y + shift, 0.905)

    def on_b(x, y):
        return (x - shift, y, 0.905)

    def grasps(obj, position, region, scene, names=GRASPS):
        """Grasp configurations for obj at position, the obstacles of scene where it says."""
        arrange(motion, dict(scene, **{obj: position}))
        return grasps_for(motion, position, region, names)

    def name(number, text):
        return f"{number}{suffix}_{text}{'_shifted' if suffix else ''}.xml"

    shifted = f" Variant: the objects {abs(shift):g} m further along the counters." if shift else ""
    away = {"redcan": AWAY, "greencan": AWAY, "glassB": AWAY}
    red_b = on_b(-0.15, 1.45)
    place_red = place_xml("REDCAN", "redcan", "COUNTERB", grasps("redcan", red_b, "COUNTERB", away))

    # 5: the green can diagonally in front of the red one: every grasp of the red can hits it.
    red, green, green_away = on_a(0.86, -0.05), on_a(0.81, -0.09), on_a(0.76, -0.35)
    turned = {"top_turned": TURNED_TOP}
    (out / name(5, "redcan_blocked")).write_text(config_xml(
        "Instance 5: the red can behind the green can on counter A; every grasp of the red can collides with the "
        "green can: replanning with (obstructs GREENCAN REDCAN) moves the green can first." + shifted,
        "redcan_a_to_b.pddl", [("REDCAN", "redcan", axis_angle(red)), ("GREENCAN", "greencan", axis_angle(green))],
        [pick_xml("REDCAN", "redcan", "COUNTERA", grasps("redcan", red, "COUNTERA", away)),
         pick_xml("GREENCAN", "greencan", "COUNTERA", grasps("greencan", green, "COUNTERA", {"redcan": red}, turned)),
         place_xml("GREENCAN", "greencan", "COUNTERA", grasps("greencan", green_away, "COUNTERA", {"redcan": red}, turned)),
         MOVE, place_red], FEEDBACK))

    # 6: the glass on the red can's spot on counter B: every placement collides with it.
    red_a, glass_away = on_a(0.8, -0.05), on_b(0.3, 1.45)
    top = {"top": GRASPS["top"]}  # the lateral grasp does not reach the glass's new place
    red_grasps = grasps("redcan", red_a, "COUNTERA", {})
    (out / name(6, "goal_occupied")).write_text(config_xml(
        "Instance 6: the glass stands on the red can's place on counter B; every placement collides with it: "
        "replanning with (occupied COUNTERB) moves the glass (the red can waits on counter A)." + shifted,
        "redcan_goal_occupied.pddl", [("REDCAN", "redcan", axis_angle(red_a)), ("GLASSB", "glassB", axis_angle(red_b))],
        [pick_xml("REDCAN", "redcan", "COUNTERA", red_grasps), MOVE, place_red,
         place_xml("REDCAN", "redcan", "COUNTERA", red_grasps),
         pick_xml("GLASSB", "glassB", "COUNTERB", grasps("glassB", red_b, "COUNTERB", {"redcan": AWAY}, top)),
         place_xml("GLASSB", "glassB", "COUNTERB", grasps("glassB", glass_away, "COUNTERB", {"redcan": AWAY}, top))],
        FEEDBACK))

    # 7: the glass just in front of the red can's spot: the lateral grasp's placement hits it, the top one's not.
    (out / name(7, "backtrack_grasp")).write_text(config_xml(
        "Instance 7: a glass in front of the red can's place on counter B: the placement with the lateral grasp "
        "collides with it, so the search backtracks to the pick and takes the top grasp. No <Feedback>." + shifted,
        "redcan_a_to_b.pddl", [("REDCAN", "redcan", axis_angle(red_a)), ("GLASSB", "glassB", axis_angle(on_b(-0.15, 1.34)))],
        [pick_xml("REDCAN", "redcan", "COUNTERA", red_grasps), MOVE, place_red]))
    arrange(motion, {})


if __name__ == "__main__":
    main()
