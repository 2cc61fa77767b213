#!/usr/bin/python3
"""rostest of the TAMP client on every kitchen instance and on its copies in each published style,
with an independent check of each task file through the motion server; the instances that need
backtracking and replanning (5-7, their shifted variants, both modes and without <Feedback>); an
action type of this test's own (Inspect); the client's errors on bad configurations and its exit
status when a server dies mid-run.

Imported by `tamp_client.py --actions test_tamp_demo.py`, this module registers Inspect."""
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest
from roslib.packages import find_node

from flextamp import actions, srv
from flextamp.actions import ActionHandler, StepReport
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.taskfile import Segment, read_task

PKG = rospkg.RosPack().get_path("flextamp")
CONFIGS = sorted(glob.glob(os.path.join(PKG, "demo/tiago_kitchen/configs/*.xml")))
PAPER_KIND = sorted(glob.glob(os.path.join(PKG, "demo/tiago_kitchen/configs/[1-4]_*.xml")))  # with published copies
PUBLISHED = os.path.join(PKG, "test/data/published/demos/tamp_configs")
INSPECT_CONFIG = os.path.join(PKG, "test/data/configs/inspect_redcan.xml")
CLIENT = [find_node("flextamp", "tamp_client.py")[0]]  # the first found: install space before the sources
# Where the PDDL locations are in the kitchen: x, y ranges of the counter tops, and their height.
REGIONS = {"COUNTERA": ((0.7, 1.3), (-0.6, 0.6)), "COUNTERB": ((-0.6, 0.6), (1.3, 1.9))}
COUNTER_TOP = 0.9
STEP = 0.02  # largest change of any value between consecutive configurations


def run_client(config, out, *options):
    return subprocess.run(CLIENT + [config, "--out", out, *options], capture_output=True, text=True, timeout=120)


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

    def bad(self, edit, expected, status=2, out="task.xml", planned=True):
        """expected: a regular expression the error must match."""
        with open(CONFIGS[0]) as f:
            text = f.read().replace('name="..', f'name="{os.path.join(PKG, "demo/tiago_kitchen")}')
        with tempfile.TemporaryDirectory() as tmp:
            config = os.path.join(tmp, "bad.xml")
            with open(config, "w") as f:
                f.write(edit(text))
            out = os.path.join(tmp, out)
            result = run_client(config, out)
            self.assertEqual(result.returncode, status, result.stdout + result.stderr)
            self.assertRegex(result.stderr, expected)
            self.assertFalse(os.path.isfile(out))
            if not planned:  # found before any motion was planned
                self.assertNotIn("[1/", result.stdout)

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
                 r"lateral: does not reach the object: the link is [\d.]+ m from the object 'redcan'", status=1)

    def test_out_in_a_missing_folder_or_naming_a_directory_is_found_before_planning(self):
        self.bad(lambda t: t, r"--out .*nowhere/task.xml: the folder .*nowhere does not exist", out="nowhere/task.xml", planned=False)
        self.bad(lambda t: t, r"--out .*: is a directory", out=".", planned=False)

    def test_broken_domain_reports_the_parse_error(self):
        broken = os.path.join(PKG, "test/data/pddl/malformed_domain.pddl")
        self.bad(lambda t: t.replace('"pddl/domain.pddl"', f'"{broken}"'), r"malformed_domain.pddl:\d+:\d+: ", planned=False)


class TampDemoTest(ClientErrorTests, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_tamp_demo")
        names = {"OpenProblem": srv.OpenProblem, "SetObstaclePos": srv.ObsPos, "GetObstaclePos": srv.ObsPos,
                 "SetRobotsConfig": srv.SetRobotsConfig, "CheckCollision": srv.CheckCollision,
                 "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink, "DetachObstacle": srv.DetachObstacle,
                 "GetLastError": srv.GetLastError}
        cls.call = {}
        for name, kind in names.items():
            rospy.wait_for_service("/kautham_node/" + name, timeout=30)
            cls.call[name] = rospy.ServiceProxy("/kautham_node/" + name, kind, persistent=True)

    def check_task_file(self, config_file, task_file):
        """Replays the task file: continuity, step size, collisions (carried objects attached),
        and the objects' final places against the PDDL goal."""
        config = read_config(config_file)
        objects, segments = read_task(task_file)
        self.assertTrue(self.call["OpenProblem"](problem=config.kautham, dir=[]).response)
        for name, pose in objects:
            self.assertTrue(self.call["SetObstaclePos"](obsname=name, setPos=pose).response)
        previous = None
        for k, s in enumerate(segments):
            self.assertGreaterEqual(len(s.rows), 2, f"segment {k}")
            if previous is not None:
                jump = max(abs(a - b) for a, b in zip(previous, s.rows[0]))
                self.assertLess(jump, 1e-3, f"segment {k} does not start where segment {k - 1} ended")
            if s.kind == "Transfer":
                self.assertTrue(self.call["SetRobotsConfig"](controls=s.rows[0]).response)
                self.assertTrue(self.call["AttachObstacle2RobotLink"](robot=s.robot, link=s.link, obs=s.obj).response,
                                self.call["GetLastError"]().message)
            for i, row in enumerate(s.rows):
                res = self.call["CheckCollision"](config=row)
                self.assertTrue(res.response, self.call["GetLastError"]().message)
                self.assertTrue(res.collisionFree, f"segment {k} ({s.kind}) configuration {i}: {res.msg}")
                if i:
                    self.assertLessEqual(max(abs(a - b) for a, b in zip(s.rows[i - 1], row)), STEP,
                                         f"segment {k} configurations {i - 1} and {i} are too far apart")
            if s.kind == "Transfer":
                self.assertTrue(self.call["SetRobotsConfig"](controls=s.rows[-1]).response)
                self.assertTrue(self.call["DetachObstacle"](obsname=s.obj).response)
            previous = s.rows[-1]
        with open(config.problem) as f:
            goal = f.read().split(":goal")[1]
        kautham_names = {o.name.upper(): name for o, (name, _) in zip(config.objects, objects)}  # the file's, resolved
        for obj, place in re.findall(r"\(in\s+(\w+)\s+(\w+)\)", goal, re.I):
            kautham = kautham_names[obj.upper()]
            x, y, z = self.call["GetObstaclePos"](obsname=kautham, setPos=[]).getPos[:3]
            (x0, x1), (y0, y1) = REGIONS[place.upper()]
            self.assertTrue(x0 <= x <= x1 and y0 <= y <= y1, f"{obj} ends at ({x:.3f}, {y:.3f}), not on {place}")
            self.assertAlmostEqual(z, COUNTER_TOP, delta=0.03, msg=f"{obj} does not stand on {place}")

    def instance(self, number, backtracks=0, replans=0):
        """Planned from the nodes as they are, its task file replayed; the counts of backtracks and
        replans as stated, in the summary and in the JSON report beside the task file."""
        config = next(c for c in CONFIGS if os.path.basename(c).startswith(f"{number}_"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "task.xml")
            result = run_client(config, out)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn(f"; {backtracks} backtracks, {replans} replans, ", result.stdout)
            self.check_task_file(config, out)
            with open(os.path.join(tmp, "task.json")) as f:
                report = json.load(f)
            self.assertTrue(report["solved"])
            self.assertEqual((report["backtracks"], report["replans"], len(report["plans"])), (backtracks, replans, replans + 1))
            self.assertEqual([p["outcome"] for p in report["plans"]][-1], "solved")
            return result.stdout, report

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
        from flextamp.motion import MotionServer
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
