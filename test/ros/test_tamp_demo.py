#!/usr/bin/python3
"""rostest of the TAMP client on every kitchen instance and on its copies in each published style,
with an independent check of each task file through the motion server; the instances that need
backtracking and replanning (5-7, their shifted variants, both modes and without <Feedback>); an
action type of this test's own (Inspect); the client's errors on bad configurations and its exit
status when a server dies mid-run.

Imported by `tamp_client.py --actions test_tamp_demo.py`, this module registers Inspect."""
import glob
import json
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from lxml import etree
import numpy as np
import rosnode
import rospkg
import rospy
import rostest
from roslib.packages import find_node

from flextamp import actions
from flextamp.actions import ActionHandler, StepReport
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.geometry import inside_polygon, matrix, pose7, transform
from flextamp.motion import MotionServer
from flextamp.placements import footprint, top_face
from flextamp.poses import axis_angle_from_quaternion, from_axis_angle_pose, quaternion_from_axis_angle
from flextamp.replay import replay
from flextamp.taskfile import Segment, read_task

PKG = rospkg.RosPack().get_path("flextamp")
# By instance number: 1_ first, 10_ after 9_.
CONFIGS = sorted(glob.glob(os.path.join(PKG, "demo/tiago_kitchen/configs/*.xml")),
                 key=lambda c: (int(re.match(r"\d+", os.path.basename(c)).group()), os.path.basename(c)))
PAPER_KIND = sorted(glob.glob(os.path.join(PKG, "demo/tiago_kitchen/configs/[1-4]_*.xml")))  # with published copies
PUBLISHED = os.path.join(PKG, "test/data/published/demos/tamp_configs")
INSPECT_CONFIG = os.path.join(PKG, "test/data/configs/inspect_redcan.xml")
STACK_CONFIG = os.path.join(PKG, "test/data/configs/stack_cans.xml")
# The second robot: an arm on a table stacking three blocks (demo/arm_table).
TOWER_CONFIG = os.path.join(PKG, "demo/arm_table/configs/stack_tower.xml")
TOWER_ACTIONS = ("--actions", os.path.join(PKG, "demo/arm_table/actions.py"))
CLIENT = [find_node("flextamp", "tamp_client.py")[0]]  # the first found: install space before the sources
# Where the PDDL locations are in the kitchen: x, y ranges of the counter tops, and their height.
REGIONS = {"COUNTERA": ((0.7, 1.3), (-0.6, 0.6)), "COUNTERB": ((-0.6, 0.6), (1.3, 1.9))}
COUNTER_TOP = 0.9
RESTING = 0.003                       # m: the most a placed object may stand above what it rests on
STEP = 0.02  # largest change of any value between consecutive configurations
# The objects moved at random (issue 21): each seed moves every object by up to SHIFT along x and y
# and turns it about z, on the counter under it and within its <Facts> box, CLEARANCE from whatever
# else stands there. SHIFT is twice the 4 cm that broke the joint-space grasps, within what the arm
# reaches from the fixed base configuration of the region (the base is not chosen for the object).
SHIFT_SEEDS = (1, 2, 3)
SHIFT, CLEARANCE, DRAWS = 0.08, 0.02, 200
# Instance 10 chooses its bases for the objects: they are moved up to 25 cm along the counter (its
# y) as well, as far as the glass standing on it leaves room for the fingers.
ALONG_THE_COUNTER = (SHIFT, 0.25)


def run_client(config, out, *options, file_size_limit=None):
    """file_size_limit: bytes a file may grow to (beyond: EFBIG, as a full disk gives ENOSPC)."""
    def limited():
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_size_limit, file_size_limit))
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write that does not fit fails instead of killing
    return subprocess.run(CLIENT + [config, "--out", out, *options], capture_output=True, text=True, timeout=120,
                          preexec_fn=limited if file_size_limit else None)


def steps_and_choices(stdout):
    """The task plan and each step's choice, without the timings."""
    lines = [re.sub(r"[\d.]+ s\b|\d+ states", "", line) for line in stdout.splitlines()]
    return [line for line in lines if line.startswith(("task plan", "["))]


class Inspect(ActionHandler):
    """This test's own action type: from the region configuration to a looking configuration (its
    one <Conf>) and back, both Transit; the looking configuration must be free."""
    roles = ("robot", "object", "region")
    events = []   # (what, step): validations and plans, in order

    def validate(self):
        super().validate()
        if len(self.action.confs) != 1 or self.action.region_controls is None:
            raise ConfigError(f"{self.where}: needs <Regioncontrols> and one <Conf> (where to look from)")
        collision = self.run.motion.collision(self.action.confs[0])
        if collision:
            raise ConfigError(f"{self.where} <Conf>: in collision: {collision}")
        Inspect.events.append(("validate", self.step.text))

    def plan(self):
        Inspect.events.append(("plan", self.step.text))
        motion, region, look = self.run.motion, self.action.region_controls, self.action.confs[0]
        motion.use_controls(self.action.control_file)
        there, t1 = motion.path(region, look)
        back, t2 = motion.path(look, region)
        motion.place_robots(region)
        self.run.segments += [Segment("Transit", there), Segment("Transit", back)]
        return StepReport("looked", t1 + t2, len(there) + len(back))


actions.register("inspect", Inspect)


class ClientErrorTests:
    """Each class of bad configuration: the stated message and exit status, nothing written."""

    def bad(self, edit, expected, status=2, out="task.xml", planned=True, **options):
        """expected: a regular expression the error must match."""
        with open(CONFIGS[0]) as f:
            text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
        with tempfile.TemporaryDirectory() as tmp:
            config = os.path.join(tmp, "bad.xml")
            with open(config, "w") as f:
                f.write(edit(text))
            out = os.path.join(tmp, out)
            result = run_client(config, out, **options)
            self.assertEqual(result.returncode, status, result.stdout + result.stderr)
            self.assertRegex(result.stderr, expected)
            self.assertFalse(os.path.isfile(out))
            if not planned:  # found before any motion was planned
                self.assertNotIn("[1/", result.stdout)
            return result

    def test_missing_file(self):
        self.bad(lambda t: t.replace("redcan_a_to_b.pddl", "nothing.pddl"), "<pddlproblem> names 'pddl/nothing.pddl', not found")

    def test_mistyped_tag_has_its_line(self):
        self.bad(lambda t: t.replace("<Regioncontrols>", "<Regioncontrol>", 1).replace("</Regioncontrols>", "</Regioncontrol>", 1),
                 r"bad.xml:21: Element Pick has extra content: Regioncontrol \(expected in <Pick>: Obj, ")

    def test_plan_step_without_action_element(self):
        self.bad(lambda t: t.replace('region_to="COUNTERB"', 'region_to="COUNTERC"'),
                 "no action element <Move> with arguments TIAGO COUNTERA COUNTERB")

    def test_wrong_number_of_controls(self):
        self.bad(lambda t: re.sub(r"<Conf>([^<]*)</Conf>", lambda m: "<Conf>" + m.group(1) + " 0.5</Conf>", t, count=1),
                 r"bad.xml:\d+: <Move .*> Conf: CheckCollision: config has 4 values")

    def test_unreachable_grasp_reports_every_candidate(self):
        far = lambda t: re.sub(r'(<Graspconf grasp="(\w+)">)[^<]*', lambda m: m.group(1) + "0 0 0 0.5 0.5 0.5 0.5 0.5 0.9", t)
        self.bad(far, re.escape("step 1 (PICK TIAGO REDCAN COUNTERA) failed; tried:"), status=1)

    # What the server finds wrong in a configuration: exit 2 with the file and the line.
    def test_missing_control_file(self):
        self.bad(lambda t: t.replace("<Cont>controls/arm_counterA.cntr", "<Cont>controls/nothing.cntr"),
                 r"bad.xml:18: <Pick .*> <Cont>: .*nothing.cntr", planned=False)

    def test_missing_control_file_of_the_initial_state(self):
        self.bad(lambda t: t.replace('controlfile="controls/base.cntr"', 'controlfile="controls/none.cntr"'),
                 r"bad.xml:14: <Robot name=\"TIAGO\">: .*none.cntr", planned=False)

    def test_initial_robot_with_the_wrong_number_of_controls(self):
        self.bad(lambda t: t.replace("controls/base.cntr\">0.54167 0.5 0<", "controls/base.cntr\">0.54167 0.5<"),
                 r"bad.xml:14: <Robot name=\"TIAGO\">: SetRobotsConfig: controls has 2 values", planned=False)

    def test_unknown_kthname(self):
        self.bad(lambda t: t.replace('kthname="redcan"', 'kthname="bluecan"'),
                 r"bad.xml:12: <Object name=\"REDCAN\">: no obstacle 'bluecan' in .*tiago_kitchen_base.xml", planned=False)

    def test_link_out_of_range(self):
        self.bad(lambda t: t.replace("<Link>14</Link>", "<Link>99</Link>"), r"bad.xml:18: <Pick .*> <Link>99</Link>: ", planned=False)

    def test_robot_out_of_range(self):
        self.bad(lambda t: t.replace("<Rob>0</Rob> <Link>", "<Rob>5</Rob> <Link>"), r"bad.xml:18: <Pick .*> <Rob>5</Rob>: ", planned=False)

    def test_grasp_configuration_that_does_not_reach_the_object(self):
        """The can stands elsewhere on counter A: the given grasps would close on air."""
        self.bad(lambda t: t.replace("0.8 -0.05 0.905 0 0 1 0", "0.8 0.5 0.905 0 0 1 0"),
                 r"lateral: does not hold the object: the gripper \(link 14 and the links below it\) is [\d.]+ m from the object 'redcan'",
                 status=1)

    def test_the_cans_swapped_the_grasps_hold_nothing(self):
        """Issue 25, item 1: the given grasps are at the other can, which used to jump into the hand."""
        swapped = lambda t: t.replace("0.8 -0.05 0.905", "X").replace("0.75 -0.3 0.905", "0.8 -0.05 0.905").replace("X", "0.75 -0.3 0.905")
        self.bad(swapped, r"lateral: does not hold the object: the gripper \(link 14 and the links below it\) is [\d.]+ m from the "
                          r"object 'redcan' \(its extent; at most 0.01 m to hold it\)", status=1)

    def test_an_object_where_the_problem_does_not_put_it_is_named(self):
        """Issue 25, item 3: the red can on counter B, the problem keeping it on counter A."""
        self.bad(lambda t: t.replace("0.8 -0.05 0.905 0 0 1 0", "-0.15 1.45 0.905 0 0 1 0"),
                 r"bad.xml:\d+: <Object name=\"REDCAN\"> stands at \(-0.15, 1.45, 0.905\), [\d.]+ m from the robot's base at COUNTERB "
                 r".* where the PDDL problem's \(in redcan countera\) puts it", planned=False)

    def test_region_controls_in_collision_name_the_pair(self):
        """Issue 25, item 11: the arm stretched into counter A at the region."""
        self.bad(lambda t: t.replace("<Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>",
                                     "<Regioncontrols>0 0.5 0.5 0.5 0.5 0.5 0.5 0.5 0.9</Regioncontrols>", 1),
                 r"bad.xml:\d+: <Regioncontrols> of .*bad.xml:\d+: <Pick .*>: the robot's configuration at the region is in collision: "
                 r"tiago/arm_3_link collides with counterA", planned=False)

    def test_a_move_without_conf_before_a_step_with_its_own_base_is_refused(self):
        """Issue 21, item 3: a Move's goal is sampled only for a Pick or Place that stands where the
        robot is; the Place after it gives <Regioncontrols>."""
        self.bad(lambda t: re.sub(r"\s*<Conf>[^<]*</Conf>", "", t),
                 r"bad.xml:\d+: <Move .*> has no <Conf>, so its goal is sampled for a Pick or Place at COUNTERB right after "
                 r"it that stands where the robot is, and .*bad.xml:\d+: <Place .*>, after it, gives <Regioncontrols>: a base of "
                 r"its own \(step 2, MOVE TIAGO COUNTERA COUNTERB\): give the Move two <Conf>")

    def test_a_move_without_conf_must_move_the_base(self):
        self.bad(lambda t: re.sub(r"\s*<Conf>[^<]*</Conf>", "", t).replace("<Cont>controls/base.cntr</Cont>", "<Cont>controls/arm.cntr</Cont>"),
                 r"bad.xml:\d+: <Move .*> <Cont>: .*arm.cntr moves no base, and a Move without <Conf> samples the base's goal",
                 planned=False)

    def test_an_element_an_action_type_would_ignore_is_refused(self):
        self.bad(lambda t: t.replace("<Cont>controls/arm_counterA.cntr</Cont>", '<Cont>controls/arm_counterA.cntr</Cont><Support obstacle="counterB"/>', 1),
                 r"bad.xml:\d+: <Support> of .*<Pick .*>: a Pick takes the object where it stands; <Support> says what a Place puts it on",
                 planned=False)
        self.bad(lambda t: t.replace("<Cont>controls/arm_counterB.cntr</Cont>",
                                     '<Cont>controls/arm_counterB.cntr</Cont><Gripper opening="0.1" depth="0.1" width="0.05">0 0 0 0 0 0 1</Gripper>', 1),
                 r"bad.xml:\d+: <Gripper> of .*<Place .*>: a Place holds the object as the Pick took it", planned=False)

    def test_grasp_configurations_without_region_controls_are_refused(self):
        self.bad(lambda t: re.sub(r"\s*<Regioncontrols>[^<]*</Regioncontrols>", "", t, count=1),
                 r"bad.xml:\d+: <Graspconf> of .*<Pick .*>: grasp configurations are the arm's at one base: give "
                 r"<Regioncontrols> with them", planned=False)

    def test_out_in_a_missing_folder_or_naming_a_directory_is_found_before_planning(self):
        self.bad(lambda t: t, r"--out .*nowhere/task.xml: the folder .*nowhere does not exist", out="nowhere/task.xml", planned=False)
        self.bad(lambda t: t, r"--out .*: is a directory", out=".", planned=False)

    # Issue 24, items 6 and 7: outputs.
    def test_an_output_that_is_an_input_or_the_report_is_refused_and_left_alone(self):
        with tempfile.TemporaryDirectory() as tmp:
            config = os.path.join(tmp, "c.xml")
            with open(CONFIGS[0]) as f:
                text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
            with open(config, "w") as f:
                f.write(text)
            domain = read_config(config).domain
            with open(domain, "rb") as f:
                domain_text = f.read()
            for out, expected in ((config, rf"--out: {re.escape(config)} is {re.escape(config)}, an input of the run"),
                                  (domain, r"is .*domain.pddl, an input of the run"),
                                  (os.path.join(tmp, "t.json"), r"t.json is .*t.json, the task file \(the report is written beside it")):
                result = run_client(config, out)
                self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
                self.assertRegex(result.stderr, expected)
                self.assertNotIn("task plan", result.stdout)
            with open(config) as f:
                self.assertEqual(f.read(), text)
            with open(domain, "rb") as f:
                self.assertEqual(f.read(), domain_text)
            self.assertEqual(sorted(os.listdir(tmp)), ["c.xml"])

    def test_a_folder_that_takes_no_file_is_refused_before_planning(self):
        self.bad(lambda t: t, r"--out /proc/task.xml: cannot write in /proc: ", out="/proc/task.xml", planned=False)

    def test_a_task_file_that_cannot_be_written_is_exit_5_and_the_report_says_so(self):
        config = CONFIGS[0]
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out, file_size_limit=64 * 1024)  # the report fits, the task file does not
            self.assertEqual(result.returncode, 5, result.stdout + result.stderr)
            self.assertRegex(result.stderr, rf"tamp_client: cannot write: the task file {re.escape(out)}: File too large")
            self.assertEqual(sorted(os.listdir(tmp)), ["task.json"])
            with open(os.path.join(tmp, "task.json")) as f:
                report = json.load(f)
            self.assertFalse(report["solved"])
            self.assertIn("File too large", report["error"])

    def test_a_failed_run_keeps_its_status_when_the_report_cannot_be_written(self):
        result = self.bad(lambda t: t.replace("<Link>14</Link>", "<Link>99</Link>"), r"bad.xml:18: <Pick .*> <Link>99</Link>: ",
                          planned=False, file_size_limit=200)
        self.assertRegex(result.stderr, r"tamp_client: also, the report .*task.json: File too large")

    def test_broken_domain_reports_the_parse_error(self):
        broken = os.path.join(PKG, "test/data/pddl/malformed_domain.pddl")
        self.bad(lambda t: t.replace('"pddl/domain.pddl"', f'"{broken}"'), r"malformed_domain.pddl:\d+:\d+: ", planned=False)


class TaskFileChecks:
    """The replay every planned task file passes, for test classes with a MotionServer as self.motion."""

    def check_task_file(self, config_file, task_file, dirs=(), stacked=None):
        """Replays the task file (flextamp.replay, as play_task.py): continuity, step size,
        collisions (carried objects attached), and the objects' final places against the PDDL goal;
        stacked: object -> the can it ends resting on instead of the counter top; an (on TOP BELOW)
        goal: TOP rests on BELOW."""
        config = read_config(config_file, dirs)
        objects, segments = read_task(task_file)
        for k, s in enumerate(segments):
            self.assertGreaterEqual(len(s.rows), 2, f"segment {k}")
        self.motion.open(config.kautham, config.dirs)
        previous = None
        for k, i, row in replay(self.motion, objects, segments, place_every=False):  # CheckCollision takes the row
            if previous is not None and i == 0:
                self.assertLess(max(abs(a - b) for a, b in zip(previous, row)), 1e-3, f"segment {k} does not start where segment {k - 1} ended")
            elif previous is not None:
                self.assertLessEqual(max(abs(a - b) for a, b in zip(previous, row)), STEP,
                                     f"segment {k} configurations {i - 1} and {i} are too far apart")
            collision = self.motion.collision(row)
            self.assertIsNone(collision, f"segment {k} ({segments[k].kind}) configuration {i}: {collision}")
            if segments[k].kind == "Transfer" and i == 0:
                self.assert_held(segments[k], row)
            previous = row
        with open(config.problem) as f:
            goal = f.read().split(":goal")[1]
        kautham_names = {o.name.upper(): name for o, (name, _) in zip(config.objects, objects)}  # the file's, resolved
        for obj, place in re.findall(r"\(in\s+(\w+)\s+(\w+)\)", goal, re.I):
            kautham = kautham_names[obj.upper()]
            x, y, z = self.motion.object_pose(kautham)[:3]
            (x0, x1), (y0, y1) = REGIONS[place.upper()]
            self.assertTrue(x0 <= x <= x1 and y0 <= y <= y1, f"{obj} ends at ({x:.3f}, {y:.3f}), not on {place}")
            below = (stacked or {}).get(obj.upper())
            if below is None:
                self.assertAlmostEqual(z, COUNTER_TOP, delta=0.03, msg=f"{obj} does not stand on {place}")
                continue
            self.assert_rests_on(kautham, kautham_names[below])
        for top, below in re.findall(r"\(on\s+(\w+)\s+(\w+)\)", goal, re.I):
            self.assert_rests_on(kautham_names[top.upper()], kautham_names[below.upper()])

    def assert_held(self, segment, row):
        """The object a Transfer carries is between the gripper's fingers where it takes it: the
        point halfway between the fingers (the centres of the boxes of the geometry of the links of
        the prismatic joints below the segment's link) is within the object's extent, its collision
        geometry's box in its own frame."""
        shapes, joints = self.motion.shapes(segment.robot, segment.link, row)
        fingers = {j["link"] for j in joints if j["type"] == "prismatic"}
        link = matrix(self.motion.link_pose(segment.robot, segment.link, row))   # x y z qx qy qz qw
        pads = [s.hull_points() for s in shapes if s.link in fingers]   # in the link's frame
        middle = np.mean([transform(link, (p.min(axis=0) + p.max(axis=0)) / 2) for p in pads], axis=0)
        obj = matrix(from_axis_angle_pose(self.motion.object_pose(segment.obj)))
        local = transform(np.linalg.inv(obj), middle)
        extent = np.vstack([s.hull_points() for s in self.motion.shapes(-1, segment.obj)[0]])
        self.assertTrue(np.all(local >= extent.min(axis=0)) and np.all(local <= extent.max(axis=0)),
                        f"the gripper takes {segment.obj} with its fingers' middle at {np.round(local, 3)} in the object's frame, "
                        f"outside its extent {np.round(extent.min(axis=0), 3)} .. {np.round(extent.max(axis=0), 3)}")

    def assert_rests_on(self, kautham, below):
        """The object `kautham` stands upright on the top of the object `below`: its lowest point
        on the highest of `below` (touching it, not in it, their collision geometry where the
        motion server has them) and its centre over that top's extent."""
        extent = {}
        for name in (kautham, below):
            pose = self.motion.object_pose(name)
            qx, qy, _, _ = quaternion_from_axis_angle(*pose[3:7])
            self.assertLess(2 * (qx * qx + qy * qy), 1 - math.cos(math.radians(1)), f"{name} is not upright: {pose}")
            points = np.vstack([s.hull_points() for s in self.motion.shapes(-1, name)[0]])
            extent[name] = transform(matrix(from_axis_angle_pose(pose)), points)
        top, under = extent[kautham], extent[below]
        gap = top[:, 2].min() - under[:, 2].max()
        self.assertGreaterEqual(gap, -1e-6, f"{kautham} is {-gap * 1000:.2f} mm into {below}")
        self.assertLessEqual(gap, RESTING, f"{kautham} is {gap * 1000:.2f} mm above {below}: not resting on it")
        centre = top[:, :2].mean(axis=0)
        self.assertTrue(np.all(centre >= under[:, :2].min(axis=0)) and np.all(centre <= under[:, :2].max(axis=0)),
                        f"{kautham}'s centre {np.round(centre, 3)} is off {below}'s top")


class TampDemoTest(ClientErrorTests, TaskFileChecks, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_tamp_demo")
        cls.motion = MotionServer()

    def shifted(self, config_file, seed, folder, shift=SHIFT):
        """A copy in folder of the configuration, every <Initial> object moved by a seeded random
        offset (up to shift along x and y: one value, or one for each) and turn, CLEARANCE from the others: (its path, object -> the new pose as written). The
        counter is the highest top face (the scene's collision geometry) under the object, the box its
        <Facts> region holding the object, what stands there every obstacle whose bottom is on the
        face, at its new pose once moved."""
        config = read_config(config_file)
        self.motion.open(config.kautham, config.dirs)
        rng = np.random.default_rng(seed)
        names = self.motion.obstacle_names()
        shapes = {n: self.motion.shapes(-1, n)[0] for n in names}
        world = {n: matrix(from_axis_angle_pose(self.motion.object_pose(n))) for n in names}
        moved = {o.kautham: o for o in config.objects}
        world.update({o.kautham: matrix(from_axis_angle_pose(o.pose)) for o in config.objects})
        points = {n: np.vstack([s.hull_points() for s in shapes[n]]) for n in names}
        faces = [f for f in (top_face(shapes[n], world[n], n) for n in names if n not in moved) if f is not None]
        written = {}
        for o in config.objects:
            x, y = o.pose[:2]
            face = max((f for f in faces if inside_polygon(f.polygon, [[x, y]])[0]), key=lambda f: f.z)
            box = next(b for b in config.facts.regions.values() if b[0] <= x <= b[1] and b[2] <= y <= b[3])
            standing = [footprint(shapes[n], world[n]) for n in names if n != o.kautham and n != face.what
                        and abs(transform(world[n], points[n])[:, 2].min() - face.z) < CLEARANCE]
            for _ in range(DRAWS):
                dx, dy = rng.uniform(-np.asarray(shift), np.asarray(shift), 2)
                turn = np.eye(4)
                turn[:3, :3] = matrix([0, 0, 0, *quaternion_from_axis_angle(0, 0, 1, rng.uniform(-math.pi, math.pi))])[:3, :3]
                m = turn @ world[o.kautham]
                m[:3, 3] = world[o.kautham][:3, 3] + [dx, dy, 0]
                placed = transform(m, points[o.kautham])
                centre, radius = footprint(shapes[o.kautham], m)
                if (inside_polygon(face.polygon, placed[:, :2]).all()
                        and (placed[:, 0].min() >= box[0] and placed[:, 0].max() <= box[1]
                             and placed[:, 1].min() >= box[2] and placed[:, 1].max() <= box[3])
                        and all(np.linalg.norm(centre - c) >= radius + r + CLEARANCE for c, r in standing)):
                    break
            else:
                self.fail(f"seed {seed}: no room for {o.name} within {shift} m of {o.pose[:2]} on {face.what}")
            world[o.kautham] = m
            pose = pose7(m)
            written[o.name] = pose[:3] + axis_angle_from_quaternion(*pose[3:])
        doc = etree.parse(config_file)
        for e in doc.getroot().iterfind("States/Initial/Object"):
            e.text = " ".join(f"{v:.6f}" for v in written[e.get("name")])
        doc.getroot().find("Problemfiles/directory").set("name", config.directory)   # the copy is elsewhere
        copy = os.path.join(folder, f"seed{seed}_{os.path.basename(config_file)}")
        doc.write(copy, xml_declaration=True, encoding="utf-8")
        return copy, written

    def shifted_runs(self, config_file, stacked=None, shift=SHIFT, options=()):
        """Issue 21: the configuration planned and its task file re-checked with the objects moved,
        for each seed; the task file starts from the moved poses."""
        with tempfile.TemporaryDirectory() as tmp:
            for seed in SHIFT_SEEDS:
                copy, written = self.shifted(config_file, seed, tmp, shift)
                out = os.path.join(tmp, f"task{seed}.xml")
                result = run_client(copy, out, *options)
                self.assertEqual(result.returncode, 0, f"seed {seed}, objects at {written}:\n{result.stdout}{result.stderr}")
                objects, _ = read_task(out)
                config = read_config(copy)
                for o, (name, pose) in zip(config.objects, objects):
                    self.assertEqual(name, o.kautham)
                    np.testing.assert_allclose(pose[:3], written[o.name][:3], atol=1e-5)
                self.check_task_file(copy, out, stacked=stacked)

    def instance(self, number, backtracks=0, replans=0, options=()):
        """Planned from the nodes as they are, its task file replayed; the counts of backtracks and
        replans as stated, in the summary and in the JSON report beside the task file."""
        config = next(c for c in CONFIGS if os.path.basename(c).startswith(f"{number}_"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out, *options)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn(f"; {backtracks} backtracks, {replans} replans, ", result.stdout)
            self.check_task_file(config, out)
            with open(os.path.join(tmp, "task.json")) as f:
                report = json.load(f)
            self.check_time_split(result.stdout, report)
            self.assertTrue(report["solved"])
            self.assertEqual((report["backtracks"], report["replans"], len(report["plans"])), (backtracks, replans, replans + 1))
            self.assertEqual([p["outcome"] for p in report["plans"]][-1], "solved")
            return result.stdout, report

    def check_time_split(self, stdout, report):
        """Issue 25, item 12: the summary splits the wall time into the motion server's services, IK,
        the task planner, the client and the rest, which add up to it as printed; the report's times
        are the same measurements."""
        m = re.search(r"; wall ([\d.]+) s = motion server ([\d.]+) s \(([^)]*)\) \+ IK ([\d.]+) s \+ task planner ([\d.]+) s "
                      r"\+ client ([\d.]+) s \+ the rest ([\d.]+) s; ", stdout)
        self.assertIsNotNone(m, stdout)
        wall, motion, services, ik, planner, client, rest = m.groups()
        wall, motion, ik, planner, client, rest = map(float, (wall, motion, ik, planner, client, rest))
        self.assertAlmostEqual(motion + ik + planner + client + rest, wall, delta=0.0025)  # five parts rounded to 1 ms
        per_service = {name: float(v) for name, v in (item.rsplit(" ", 1) for item in services.split(", "))}
        self.assertIn("PlanMotion", per_service)
        self.assertAlmostEqual(sum(per_service.values()), motion, delta=0.0005 * len(per_service) + 1e-9)
        self.assertGreater(planner, 0)
        self.assertGreater(client, 0)
        times = report["times"]
        self.assertAlmostEqual(times["motion_server"]["PlanMotion"], per_service["PlanMotion"], delta=6e-4)
        self.assertAlmostEqual(times["client"], client, delta=6e-4)
        self.assertAlmostEqual(sum(times[k] for k in ("task_planning", "motion_planning", "ik", "other")), report["wall_time"], delta=0.01)
        self.assertAlmostEqual(sum(times["motion_server"].values()) + times["ik"] + times["task_planning"] + times["client"] + times["rest"],
                               report["wall_time"], delta=0.01)

    def test_models_found_only_through_dir(self):
        """Issue 25, item 5: --dir DIR, as kautham_console takes it. The problem and the PDDL files
        stand alone in a folder; its models/ and controls/ only in the folder --dir names (relative:
        the client makes it absolute for the server). The server loads the URDFs and control sets
        from there and the client finds the configuration's control files there."""
        kitchen = os.path.join(PKG, "demo/tiago_kitchen")
        with tempfile.TemporaryDirectory() as tmp:
            shutil.copytree(os.path.join(kitchen, "pddl"), os.path.join(tmp, "pddl"))
            shutil.copy(os.path.join(kitchen, "tiago_kitchen_base.xml"), tmp)
            config = os.path.join(tmp, "alone.xml")
            with open(CONFIGS[0]) as f:
                text = f.read().replace('<directory name=".."/>', "")
            with open(config, "w") as f:
                f.write(text)
            out = os.path.join(tmp, "task.xml")
            without = run_client(config, out)
            self.assertEqual(without.returncode, 2, without.stdout + without.stderr)
            self.assertRegex(without.stderr, r"<kautham> .*tiago_kitchen_base.xml: .*models/tiago.urdf")
            relative = os.path.relpath(kitchen, tmp)
            result = subprocess.run(CLIENT + [config, "--out", out, "--dir", relative], capture_output=True, text=True,
                                    timeout=120, cwd=tmp)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertEqual(read_config(config, [kitchen]).robots[0].control_file, os.path.join(kitchen, "controls/base.cntr"))
            self.check_task_file(config, out, [kitchen])

    def published_copies(self, style):
        """Each copy plans the same steps with the same choices as its original, and its task file
        passes the same checks."""
        for original in PAPER_KIND:
            copy = os.path.join(PUBLISHED, style, os.path.basename(original))
            with tempfile.TemporaryDirectory() as tmp:
                runs = [run_client(c, os.path.join(tmp, f"{k}.xml")) for k, c in enumerate((original, copy))]
                for r in runs:
                    self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                self.assertEqual(steps_and_choices(runs[1].stdout), steps_and_choices(runs[0].stdout), copy)
                self.check_task_file(copy, os.path.join(tmp, "1.xml"))

    def test_published_copies_ros1_style(self):
        self.published_copies("ros1")

    def test_published_copies_ros2_style(self):
        self.published_copies("ros2")

    def test_an_action_type_of_the_tests_own(self):
        """Inspect, registered above, is validated with every step before any motion, then planned."""
        from flextamp.runner import TampRunner
        from flextamp.taskfile import write_task
        from flextamp.taskplanner import TaskPlanner
        Inspect.events = []
        config = read_config(INSPECT_CONFIG)
        result = TampRunner(config, MotionServer(), TaskPlanner(), seed=1).run()
        self.assertIn("INSPECT TIAGO REDCAN COUNTERA", result.plan)
        self.assertEqual(Inspect.events, [("validate", "INSPECT TIAGO REDCAN COUNTERA"), ("plan", "INSPECT TIAGO REDCAN COUNTERA")])
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            write_task(out, config.kautham, result.objects, result.segments)
            self.check_task_file(INSPECT_CONFIG, out)

    def test_an_action_type_loaded_by_the_command_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(INSPECT_CONFIG, out, "--actions", os.path.abspath(__file__))
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertRegex(result.stdout, r"INSPECT TIAGO REDCAN COUNTERA: looked")
            self.check_task_file(INSPECT_CONFIG, out)
            os.unlink(out)
            result = run_client(INSPECT_CONFIG, out)  # without the module
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            self.assertIn("no action type 'inspect' is registered", result.stderr)
            self.assertNotIn("[1/", result.stdout)

    # A server killed mid-run: exit 4, naming the server. Each victim is a server of its own.
    def folder(self):
        tmp = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, tmp)
        return tmp

    def victim(self, node, name, *remaps):
        process = subprocess.Popen([find_node("flextamp", node)[0], f"__name:={name}", *remaps],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.addCleanup(lambda: process.poll() is None and process.kill())
        return process

    def client(self, config, *options):
        tmp = self.folder()
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        return subprocess.Popen(CLIENT + [config, "--out", os.path.join(tmp, "task.xml"), *options], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def test_motion_server_killed_during_a_step_exits_4(self):
        victim = self.victim("kautham_node", "victim_kautham")
        rospy.wait_for_service("/victim_kautham/GetLastError", timeout=30)
        client = self.client(CONFIGS[0], "--motion", "/victim_kautham")
        for line in client.stdout:
            if line.startswith("task plan"):
                victim.send_signal(signal.SIGKILL)
                break
        out, err = client.communicate(timeout=60)
        self.assertEqual(client.returncode, 4, out + err)
        self.assertIn("the motion server stopped answering (/victim_kautham/", err)

    # Issue 24, item 2: a stalled server; the client's deadline and its interruption.
    def stalled_run(self, timeout):
        """A client whose motion server stops (SIGSTOP) once the task plan is found."""
        victim = self.victim("kautham_node", "stalled_kautham")
        self.addCleanup(lambda: victim.poll() is None and victim.send_signal(signal.SIGCONT))
        rospy.wait_for_service("/stalled_kautham/GetLastError", timeout=30)
        client = self.client(CONFIGS[0], "--motion", "/stalled_kautham", "--timeout", str(timeout))
        self.addCleanup(lambda: client.poll() is None and client.kill())
        for line in client.stdout:
            if line.startswith("task plan"):
                victim.send_signal(signal.SIGSTOP)
                break
        return client

    def test_a_stalled_motion_server_is_exit_4_once_the_timeout_passes(self):
        client = self.stalled_run(timeout=5)
        start = time.monotonic()
        out, err = client.communicate(timeout=60)
        self.assertEqual(client.returncode, 4, out + err)
        self.assertLess(time.monotonic() - start, 12)
        self.assertRegex(err, r"server lost: the motion server did not answer /stalled_kautham/\w+ within 5 s \(--timeout\)")

    def test_sigterm_and_sigint_end_a_waiting_client_at_once(self):
        for signum, status in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
            client = self.stalled_run(timeout=60)
            time.sleep(1)
            client.send_signal(signum)
            start = time.monotonic()
            out, err = client.communicate(timeout=30)
            self.assertLess(time.monotonic() - start, 3)
            self.assertEqual(client.returncode, status, out + err)
            self.assertIn(f"tamp_client: interrupted by {signal.Signals(signum).name}: no task file written", err)
            self.assertNotIn("server lost", err)

    # Issue 24, item 1: two clients on one motion server.
    def paused_after_its_task_plan(self, config, *options):
        """A client holding the motion server's scene, stopped (SIGSTOP) once its task plan is found."""
        client = self.client(config, *options)
        self.addCleanup(lambda: client.poll() is None and (client.send_signal(signal.SIGCONT), client.kill()))
        for line in client.stdout:
            if line.startswith("task plan"):
                client.send_signal(signal.SIGSTOP)
                return client
        self.fail(client.communicate()[1])

    def test_a_second_client_waits_for_the_scene_or_is_refused_and_the_first_is_not_disturbed(self):
        first = self.paused_after_its_task_plan(CONFIGS[0])
        with tempfile.TemporaryDirectory() as tmp:
            refused = run_client(CONFIGS[0], os.path.join(tmp, "task.xml"), "--timeout", "3")
            self.assertEqual(refused.returncode, 4, refused.stdout + refused.stderr)
            self.assertRegex(refused.stdout, r"waiting up to 3 s for the motion server: the scene is leased to /tamp_client_")
            self.assertRegex(refused.stderr, r"tamp_client: server busy: /kautham_node: the scene is leased to /tamp_client_\w+ "
                                             r"\(LeaseScene\): changes from other callers are refused")
            self.assertNotIn("task plan", refused.stdout)
            self.assertFalse(os.path.isfile(os.path.join(tmp, "task.xml")))
            queued = self.client(CONFIGS[2], "--timeout", "60")  # waits its turn
            time.sleep(3)
            first.send_signal(signal.SIGCONT)
            first_out, err = first.communicate(timeout=120)
            self.assertEqual(first.returncode, 0, first_out + err)
            out, err = queued.communicate(timeout=180)
            self.assertEqual(queued.returncode, 0, out + err)
            self.assertIn("waiting up to 60 s for the motion server: the scene is leased to /tamp_client_", out)
            self.check_task_file(CONFIGS[0], re.search(r"task file: (\S+)", first_out).group(1))
            self.check_task_file(CONFIGS[2], re.search(r"task file: (\S+)", out).group(1))

    def test_a_scene_another_caller_changed_after_the_lease_lapsed_is_lost_not_a_failed_step(self):
        """The client's side: SceneLost (exit 4, no task file) rather than a MotionError a step
        would take for an infeasible candidate; its lease cannot be given back as held."""
        from flextamp.errors import SceneLost
        motion = MotionServer(timeout=10)
        motion.open(read_config(CONFIGS[0]).kautham)
        motion.take_scene(idle_time=1, wait=10)
        time.sleep(1.5)
        subprocess.run(["rosservice", "call", "/kautham_node/SetObstaclePos", "{obsname: redcan, setPos: [0.8, 0.5, 0.905, 0, 0, 1, 0]}"],
                       check=True, capture_output=True, timeout=30)
        with self.assertRaisesRegex(SceneLost, r"^/kautham_node/CheckCollision: the scene is no longer yours: your lease lapsed after "
                                               r"1.0 s without a request and /rosservice_\w+ called SetObstaclePos"):
            motion.collision([0.541667, 0.5, 0.0])
        with self.assertRaisesRegex(SceneLost, r"the scene was not yours throughout: your lease lapsed"):
            motion.give_back_scene()
        self.assertIsNone(motion.collision([0.541667, 0.5, 0.0]))  # no lease now: served as any caller

    def test_the_demo_script_uses_the_running_master_and_leaves_its_nodes_alone(self):
        """Issue 25, item 14: demo.sh started a master of its own at a fixed port, whatever ROS_MASTER_URI said."""
        tmp = self.folder()
        # demo.sh is a source checkout's (not installed): next to this file when it runs from the
        # checkout (make test), or the package's when the package resolves to the checkout.
        here = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..")
        demo_sh = next((os.path.join(d, "scripts", "demo.sh") for d in (here, PKG) if os.path.isfile(os.path.join(d, "scripts", "demo.sh"))), None)
        if demo_sh is None:
            self.skipTest("no source checkout's scripts/demo.sh beside this test or the package (run from a checkout: make test)")
        result = subprocess.run(["bash", demo_sh], capture_output=True, text=True, timeout=600,
                                env=dict(os.environ, ROS_HOME=tmp))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn(f"=== using the ROS master at {os.environ['ROS_MASTER_URI']}", result.stdout)
        nodes = rosnode.get_node_names()
        self.assertEqual([n for n in nodes if n.startswith("/demo_")], [], "the demo's nodes are gone, unregistered")
        self.assertIn("/kautham_node", nodes)

    def test_task_planner_killed_while_planning_exits_4(self):
        tmp = self.folder()
        domain, problem = slow_pddl(tmp)
        with open(CONFIGS[0]) as f:
            text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
        config = os.path.join(tmp, "slow.xml")
        with open(config, "w") as f:
            f.write(text.replace('"pddl/domain.pddl"', f'"{domain}"').replace('"pddl/redcan_a_to_b.pddl"', f'"{problem}"'))
        victim = self.victim("ff_node", "victim_ff", "/FFPlan:=/victim_ff/FFPlan")
        rospy.wait_for_service("/victim_ff/PlanPDDL", timeout=30)
        client = self.client(config, "--planner", "/victim_ff")
        deadline = time.monotonic() + 60
        while cpu_seconds(victim.pid) < 0.5 and time.monotonic() < deadline:  # until it is planning
            time.sleep(0.05)
        victim.send_signal(signal.SIGKILL)
        out, err = client.communicate(timeout=60)
        self.assertEqual(client.returncode, 4, out + err)
        self.assertIn("the task planner stopped answering", err)

    # rosunit counts unittest sub-tests as failures: one test per instance instead.
    def test_instance_1_redcan_a_to_b(self):
        self.instance(1)

    def test_instance_2_redcan_other_pose(self):
        self.instance(2)

    def test_instance_3_both_cans(self):
        self.instance(3)

    def test_instance_4_redcan_by_ik(self):
        self.instance(4)

    def test_instance_8_any_can(self):
        """One element per action type for both cans, the cans' regions and the empty hand from the
        scene; the merged problem is one ff plans."""
        with tempfile.TemporaryDirectory() as tmp:
            merged = os.path.join(tmp, "merged.pddl")
            out, report = self.instance(8, options=("--write-problem", merged))
            self.assertIn("from the scene: (IN REDCAN COUNTERA) (IN GREENCAN COUNTERA) (HANDEMPTY)", out)
            self.assertEqual(sorted(s for s in report["plans"][0]["plan"] if s.startswith("PICK")),
                             ["PICK TIAGO GREENCAN COUNTERA", "PICK TIAGO REDCAN COUNTERA"])
            config = read_config(next(c for c in CONFIGS if os.path.basename(c).startswith("8_")))
            ff = subprocess.run([find_node("flextamp", "ff")[0], "-o", config.domain, "-f", merged],
                                capture_output=True, text=True, timeout=60)
            self.assertEqual(ff.returncode, 0, ff.stdout + ff.stderr)
            self.assertIn("PLACE TIAGO GREENCAN COUNTERB", ff.stdout.upper())

    def test_instance_9_grasps_and_placements_from_geometry(self):
        """No grasp or placement written: the grasp computed from the can's geometry for the URDF's
        gripper, the can put on counter B's top; the task file passes the re-check (and the can ends
        standing on counter B)."""
        out, _ = self.instance(9)
        self.assertRegex(out, r"PICK TIAGO REDCAN COUNTERA: grasp 'cylinder (side|top) \d+'")
        self.assertRegex(out, r"PLACE TIAGO REDCAN COUNTERB: placement 'on counterB \d+.* with grasp cylinder")

    def test_stacking_one_can_on_the_other_where_the_run_placed_it(self):
        """<Support object="REDCAN"/>: the green can is put on the red can's top where the red
        can's own Place (sampled on counter B at run time) left it; the task file passes the
        re-check, and the green can rests on the red one."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(STACK_CONFIG, out)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("task plan (7 steps, ", result.stdout)
            self.assertRegex(result.stdout, r"\[3/7\] PLACE TIAGO REDCAN COUNTERB: placement 'on counterB \d+")
            self.assertRegex(result.stdout, r"\[7/7\] PLACE TIAGO GREENCAN COUNTERB: placement 'on redcan \d+")
            self.check_task_file(STACK_CONFIG, out, stacked={"GREENCAN": "REDCAN"})

    def test_instance_9_with_the_can_moved_at_random(self):
        """Issue 21: the red and green cans moved at random on counter A (three seeds): the grasps
        computed from the can where it now stands, the task file re-checked."""
        self.shifted_runs(next(c for c in CONFIGS if os.path.basename(c).startswith("9_")))

    def test_instance_10_nothing_written_but_one_element_per_action(self):
        """Issue 21, item 3: no <Regioncontrols> and no <Conf>: each Move's goal is a base pose
        sampled where the arm reaches the grasps or placements of the step after it, the Pick and
        the Place stand there; the task file passes the re-check."""
        out, _ = self.instance(10)
        for k, move in ((2, "COUNTERA COUNTERB"), (4, "COUNTERB COUNTERA"), (6, "COUNTERA COUNTERB")):
            self.assertRegex(out, rf"\[{k}/7\] MOVE TIAGO {move}: base \(-?[\d.]+, -?[\d.]+, yaw -?[\d.]+\), ")

    def test_instance_10_with_the_cans_moved_along_counter_a(self):
        """Issue 21: both cans moved at random on counter A, up to 25 cm along it (three seeds): the
        bases are sampled for where they now stand."""
        self.shifted_runs(next(c for c in CONFIGS if os.path.basename(c).startswith("10_")), shift=ALONG_THE_COUNTER)

    def test_the_arm_on_a_table_stacks_its_blocks_into_a_tower(self):
        """Issue 21: the second robot, with no grasp, placement or base written: the task file passes
        the re-check and each block rests on the one the goal puts it on."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(TOWER_CONFIG, out, *TOWER_ACTIONS)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("from the scene: (IN RED TABLE) (IN BLUE TABLE) (IN GREEN TABLE) (CLEAR RED) (CLEAR BLUE) "
                          "(CLEAR GREEN) (HANDEMPTY)", result.stdout)
            self.assertRegex(result.stdout, r"STACK ARM GREEN RED: placement 'on block_red \d+.* with grasp box")
            self.check_task_file(TOWER_CONFIG, out)

    def test_the_tower_with_the_blocks_moved_at_random(self):
        self.shifted_runs(TOWER_CONFIG, options=TOWER_ACTIONS)

    def test_stacking_with_the_cans_moved_at_random(self):
        self.shifted_runs(STACK_CONFIG, stacked={"GREENCAN": "REDCAN"})

    # Geometric feedback: each instance and its variant with the objects shifted along the counters.
    def test_instance_5_redcan_blocked(self):
        out, report = self.instance(5, replans=1)
        self.assertRegex(out, r"replan 1: step 1 \(PICK TIAGO REDCAN COUNTERA\) failed \(2 candidates: lateral: grasp configuration "
                              r"in collision: tiago/\w+ collides with greencan; top: .*learned \(OBSTRUCTS GREENCAN REDCAN\)")
        self.assertEqual(report["plans"][1]["plan"][:2], ["PICK TIAGO GREENCAN COUNTERA", "PLACE TIAGO GREENCAN COUNTERA"])

    def test_instance_5b_redcan_blocked_shifted(self):
        self.instance("5b", replans=1)

    def test_instance_6_goal_occupied(self):
        out, report = self.instance(6, backtracks=1, replans=1)
        self.assertIn("learned (OCCUPIED COUNTERB); planning again from the state after step 2", out)
        self.assertEqual(report["plans"][1]["kept"], 2)
        self.assertIn("PICK TIAGO GLASSB COUNTERB", report["plans"][1]["plan"])

    def test_instance_6b_goal_occupied_shifted(self):
        self.instance("6b", backtracks=1, replans=1)

    def test_instance_7_backtrack_grasp(self):
        out, _ = self.instance(7, backtracks=1)
        self.assertRegex(out, r"backtrack 1: step 3 \(PLACE TIAGO REDCAN COUNTERB\) failed .*collides with glassB\); "
                              r"step 1 \(PICK TIAGO REDCAN COUNTERA\) takes another choice")
        self.assertIn("PLACE TIAGO REDCAN COUNTERB: placement 'top'", out)

    def test_instance_7b_backtrack_grasp_shifted(self):
        self.instance("7b", backtracks=1)

    def test_no_feedback_stops_at_the_first_failure_as_the_paper(self):
        config = next(c for c in CONFIGS if os.path.basename(c).startswith("5_"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out, "--no-feedback")
            self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
            self.assertIn("step 1 (PICK TIAGO REDCAN COUNTERA) failed; tried:\n  - lateral: grasp configuration in collision", result.stderr)
            self.assertFalse(os.path.isfile(out))
            self.assertNotIn("replan", result.stdout + result.stderr)
            with open(os.path.join(tmp, "task.json")) as f:
                self.assertEqual([p["outcome"] for p in json.load(f)["plans"]], ["failed at step 1 (PICK TIAGO REDCAN COUNTERA)"])

    def test_without_feedback_rules_a_failed_ground_action_is_excluded(self):
        """Instance 5 without <Feedback>: the blocked pick is excluded, and no plan is left (the
        domain cannot know that moving the green can helps without the obstruction fact): exit 1
        with every failure; instance 7, without <Feedback>, still backtracks (test_instance_7)."""
        config = next(c for c in CONFIGS if os.path.basename(c).startswith("5_"))
        with tempfile.TemporaryDirectory() as tmp:
            bare = os.path.join(tmp, "no_feedback.xml")
            with open(config) as f:
                text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
            with open(bare, "w") as f:
                f.write(re.sub(r"<Feedback>.*</Feedback>", "", text, flags=re.S))
            result = run_client(bare, os.path.join(tmp, "task.xml"))
            self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
            self.assertIn("learned exclude PICK TIAGO REDCAN COUNTERA", result.stdout)
            self.assertIn("gave up: no task plan once it learned exclude PICK TIAGO REDCAN COUNTERA", result.stderr)
            self.assertIn("every failure:\n  plan 1, step 1 (PICK TIAGO REDCAN COUNTERA): lateral: grasp configuration in collision", result.stderr)


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        utime, stime = f.read().rsplit(")", 1)[1].split()[11:13]
    return (int(utime) + int(stime)) / os.sysconf("SC_CLK_TCK")


def slow_pddl(folder, switches=20):
    """A problem that the planner takes seconds to prove unsolvable (2 x 2^switches states, little
    memory): the goal (p and q) is reachable only in the relaxation."""
    on = " ".join(f"(on{i})" for i in range(switches))
    switch = "\n".join(f"  (:action on{i} :precondition (off{i}) :effect (and (on{i}) (not (off{i}))))\n"
                       f"  (:action off{i} :precondition (on{i}) :effect (and (off{i}) (not (on{i}))))" for i in range(switches))
    domain, problem = os.path.join(folder, "slow_domain.pddl"), os.path.join(folder, "slow_problem.pddl")
    with open(domain, "w") as f:
        f.write(f"""(define (domain switches) (:requirements :strips)
  (:predicates (p) (q) {on} {on.replace("(on", "(off")})
  (:action to-p :precondition (q) :effect (and (p) (not (q))))
  (:action to-q :precondition (and (p) {on}) :effect (and (q) (not (p))))
{switch})
""")
    with open(problem, "w") as f:
        f.write(f"(define (problem slow) (:domain switches) (:init (p) {on.replace('(on', '(off')}) (:goal (and (p) (q))))\n")
    return domain, problem


if __name__ == "__main__":
    rostest.rosrun("flextamp", "test_tamp_demo", TampDemoTest)
