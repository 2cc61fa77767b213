"""scripts/controls_of.py (issue 25, item 15), a wrapper of `kautham_console --controls-of`: joint
angles to a control file's controls, checked against the motion core's planning: the joint values of a row the core planned (the demo's golden task) go
through the script, and the core, started at the controls it prints (kautham_console's query
Init), places the robot at those same joint values; likewise a base pose. And what cannot be
given exactly, or is not given, is said."""
import re
import subprocess
import sys
from pathlib import Path

from roslib.packages import find_node

ROOT = Path(__file__).resolve().parents[3]
KITCHEN = ROOT / "demo/tiago_kitchen"
CONSOLE = find_node("flextamp", "kautham_console")[0]
# The TIAGo's links after its root, in URDF order: what a row holds after x y z qx qy qz qw.
LINKS = ["wheel_right", "wheel_left", "torso_fixed", "torso_lift", "head_1", "head_2"] + [f"arm_{i}" for i in range(1, 8)] + \
        ["arm_tool", "gripper", "gripper_right_finger", "gripper_left_finger"]
ARM_JOINTS = ["torso_lift"] + [f"arm_{i}" for i in range(1, 8)] + ["gripper_right_finger", "gripper_left_finger"]


def controls_of(*args):
    return subprocess.run([sys.executable, str(ROOT / "scripts/controls_of.py"), *map(str, args)], capture_output=True, text=True,
                          timeout=60)


def first_row_from(problem, controls, tmp_path):
    """The core's configuration at the controls: the first row of the path kautham_console plans
    from them (the problem's query with Init and Goal both those controls)."""
    text = problem.read_text()
    text = re.sub(r"<Init>[^<]*</Init>", f"<Init>{controls}</Init>", text)
    text = re.sub(r"<Goal>[^<]*</Goal>", f"<Goal>{controls}</Goal>", text)
    copy = tmp_path / problem.name
    copy.write_text(text)
    out = tmp_path / "path.xml"
    run = subprocess.run([CONSOLE, copy, "--dir", KITCHEN, "--out", out, "--time", "5"], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    return [float(v) for v in re.search(r"<Conf>([^<]*)</Conf>", out.read_text()).group(1).split()]


def golden_row():
    """A row of the arm at counter A, as the core planned it (the first of the demo's golden task)."""
    text = (ROOT / "test/data/task/redcan_a_to_b.xml").read_text()
    return [float(v) for v in re.search(r"<Conf>([^<]*)</Conf>", text).group(1).split()]


def test_the_controls_of_a_planned_rows_joints_put_the_core_back_at_those_joints(tmp_path):
    row = golden_row()
    joints = {name: row[7 + LINKS.index(name)] for name in ARM_JOINTS}
    run = controls_of(KITCHEN / "tiago_kitchen_arm_A.xml", KITCHEN / "controls/arm_counterA.cntr",
                      "--joints", *(f"{n}_joint={v!r}" for n, v in joints.items()))
    assert run.returncode == 0, run.stderr
    assert "torso arm_1 arm_2 arm_3 arm_4 arm_5 arm_6 arm_7 gripper" in run.stderr, "the controls' names, in the file's order"
    controls = run.stdout.strip()
    assert len(controls.split()) == 9
    placed = first_row_from(KITCHEN / "tiago_kitchen_arm_A.xml", controls, tmp_path)
    for name, value in joints.items():
        assert abs(placed[7 + LINKS.index(name)] - value) < 1e-5, (name, placed[7 + LINKS.index(name)], value)


def test_a_base_pose_gives_the_base_controls(tmp_path):
    run = controls_of(KITCHEN / "tiago_kitchen_base.xml", "--base", 0.2, 0.7, 1.2)   # the problem's own control file
    assert run.returncode == 0, run.stderr
    placed = first_row_from(KITCHEN / "tiago_kitchen_base.xml", run.stdout.strip(), tmp_path)
    x, y, z, qx, qy, qz, qw = placed[:7]
    assert abs(x - 0.2) < 1e-5 and abs(y - 0.7) < 1e-5 and abs(z) < 1e-9
    assert abs(qx) < 1e-9 and abs(qy) < 1e-9 and abs(2 * __import__("math").atan2(qz, qw) - 1.2) < 1e-5


def test_what_the_controls_cannot_give_is_said():
    arm = (KITCHEN / "tiago_kitchen_arm_A.xml", KITCHEN / "controls/arm_counterA.cntr")
    given = {n: 0.1 for n in ARM_JOINTS} | {"arm_1": 3.0, "gripper_right_finger": 0.01, "gripper_left_finger": 0.03}
    run = controls_of(*arm, "--joints", *(f"{n}_joint={v}" for n, v in given.items()))
    assert run.returncode == 1, run.stderr
    assert re.search(r"arm_1_joint: asked 3, the controls give 2\.67\d* \(its limits are \[0\.07, 2\.67\d*\]\)", run.stderr), run.stderr
    # One control opens both fingers: asked 1 and 3 cm, they get the mean.
    assert "gripper_right_finger_joint: asked 0.01, the controls give 0.02" in run.stderr, run.stderr
    assert len(run.stdout.split()) == 9, "the nearest controls are printed still"

    missing = controls_of(*arm, "--joints", "arm_1_joint=0.5")
    assert missing.returncode == 2 and "its controls move joints not given: torso_lift_joint, arm_2_joint" in missing.stderr
    fixed = controls_of(*arm, "--joints", *(f"{n}_joint=0.1" for n in ARM_JOINTS), "head_1_joint=0.2")
    assert fixed.returncode == 2 and "no control moves joint 'head_1_joint' (DOF tiago/head_1_link)" in fixed.stderr
    unknown = controls_of(*arm, "--joints", "elbow=0.2")
    assert unknown.returncode == 2 and "no moving joint 'elbow' (the robots' moving joints: torso_lift_joint, " in unknown.stderr
    base = controls_of(KITCHEN / "tiago_kitchen_base.xml")
    assert base.returncode == 2 and "its controls move the base of tiago: give --base X Y YAW" in base.stderr


def test_a_mimic_follower_moves_with_its_leader(tmp_path):
    """The heavy arm's second finger mimics the first (docs/own_robot.md): it needs no value, and
    one that contradicts its leader is said."""
    made = subprocess.run([sys.executable, ROOT / "demo/arm_table/tools/make_models.py", tmp_path], capture_output=True, text=True, timeout=120)
    assert made.returncode == 0, made.stderr
    problem = tmp_path / "heavy_arm_blocks.xml"
    listed = controls_of(problem, "--list")
    assert listed.returncode == 0 and "heavy_arm/rightfinger  link 10  finger_joint2  [0, 0.04]  mimics finger_joint1" in listed.stdout
    arm = [f"joint{i}={v}" for i, v in enumerate([0, -0.785, 0, -2.356, 0, 1.571, 0.785], 1)]
    leader_only = controls_of(problem, "--joints", *arm, "finger_joint1=0.035")
    assert leader_only.returncode == 0, leader_only.stderr
    assert leader_only.stdout.split()[-1] == "0.875", "the gripper control opens the first finger to 0.035 of 0.04"
    apart = controls_of(problem, "--joints", *arm, "finger_joint1=0.035", "finger_joint2=0.02")
    assert apart.returncode == 1 and apart.stdout == leader_only.stdout
    assert "finger_joint2: asked 0.02, the controls give 0.035 (it mimics finger_joint1)" in apart.stderr, apart.stderr
