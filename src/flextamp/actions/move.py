"""Move: switch to the move's control file and plan between its two configurations; a Move
defined only the other way round serves reversed. Without <Conf>, the Move starts where the robot
stands and ends at a base pose sampled for the Pick or Place right after it (flextamp.bases): each
kept base pose is a choice the search may come back to, and the regions may be left open."""
import dataclasses

from flextamp import bases
from flextamp.actions import ActionHandler, StepReport, register
from flextamp.actions.manipulation import Manipulation
from flextamp.errors import Attempt, ConfigError, MotionError, StepFailure
from flextamp.taskfile import Segment

REFUSALS_SHOWN = 3   # candidate bases named, with why, when none is kept


class Move(ActionHandler):
    not_read = {**{tag: f"a Move grasps nothing; <{tag}> belongs to the Pick" for tag in ("Gripper", "Link", "Graspconf", "Graspcontrols",
                                                                                       "Grasptransf")},
                **{tag: f"a Move puts nothing down; <{tag}> belongs to the Place" for tag in ("Support", "Pose", "Poseregion")},
                "Obj": "a Move carries what the Pick before it took; <Obj> belongs to the Pick and the Place",
                "Regioncontrols": "a Move's configurations are its two <Conf>"}
    roles = ("robot", "region_from", "region_to")
    fixed_roles = {r: "its two configurations are the robot's at two regions" for r in ("region_from", "region_to")}

    @classmethod
    def fixed_for(cls, action):
        return cls.fixed_roles if action.confs else {}

    @classmethod
    def variants(cls, action, arguments):
        """The move as written and, with its two configurations, the move back."""
        forth = [(arguments, action)]
        if len(arguments) != 3 or len(action.confs) != 2:
            return forth
        robot, there, back = arguments
        return forth + [([robot, back, there], dataclasses.replace(action, confs=action.confs[::-1]))]

    def validate(self):
        a = self.action
        if len(a.confs) not in (0, 2):
            raise ConfigError(f"{self.where}: needs two configurations (two <Conf>, or <InitControls> and <GoalControls>), "
                              "or none: the goal sampled for the Pick or Place after it")
        super().validate()
        if not a.confs:
            self.needs_controls_of("<Conf>")
        if not a.confs and not bases.moves_base(a.control_file):
            raise ConfigError(f"{self.where} <Cont>: {a.control_file} moves no base, and a Move without <Conf> samples "
                              "the base's goal: give the robot's base control file")
        base_file = self.run.base_file(a.robot)
        if not a.confs and base_file and a.control_file != base_file:
            raise ConfigError(f"{self.where} <Cont>: {a.control_file}: a Move without <Conf> moves the base with the control "
                              f"file the Pick or Place after it stands by, the robot's <Initial> controlfile ({base_file})")

    def check_in_plan(self):
        if not self.action.confs:
            self.next_manipulation()

    def _segment(self, rows):
        held = self.run.holding.get(self.action.robot)
        self.run.segments.append(Segment("Transfer", rows, held.obj, self.action.robot, held.link) if held else Segment("Transit", rows))
        return f"carrying {held.obj}" if held else "empty-handed"

    def plan(self):
        a, motion = self.action, self.run.motion
        try:
            rows, t = motion.path(a.confs[0], a.confs[1], a.control_file)
        except MotionError as e:
            raise StepFailure(self.step.index, self.step.text, [("path", str(e))])
        return StepReport(self._segment(rows), t, len(rows))

    def next_manipulation(self) -> Manipulation:
        """The Pick or Place of this robot right after this step, at the region it moves to, that
        stands where the robot is (no <Regioncontrols>): what the goal is sampled for. Else a
        ConfigError: the element needs its <Conf>."""
        region = self.step_roles().get("region_to")
        after = next((s for s in self.run.steps[self.step.index + 1:] if s.action.robot == self.action.robot), None)
        why = None
        if not (isinstance(after, Manipulation) and after.step_roles().get("region") == region):
            why = f"the step after it is {after.step.text if after else 'none'}"
        elif after.action.region_controls is not None:
            why = f"{after.where}, after it, gives <Regioncontrols>: a base of its own"
        if why:
            raise ConfigError(f"{self.where} has no <Conf>, so its goal is sampled for a Pick or Place at {region} right "
                              f"after it that stands where the robot is, and {why} (step {self.step.index + 1}, "
                              f"{self.step.text}): give the Move two <Conf>")
        return after

    def choices(self):
        if self.action.confs:
            yield self.plan()
            return
        a, run, motion = self.action, self.run, self.run.motion
        target = self.next_manipulation()
        try:
            start = bases.controls_here(motion, a.robot, a.control_file)
        except MotionError as e:
            raise StepFailure(self.step.index, self.step.text, [("start", str(e))]) from None
        here = motion.robot_pose(a.robot)[:2]
        xy, link, targets = self._for_target(target, target.base_targets)
        arm_file = target.action.control_file

        def pool():
            band = bases.arm_band(motion, a.robot, arm_file, link)
            return bases.candidates(xy, band, here)

        at_base = lambda base: bases.at_base(motion, a.robot, a.control_file, arm_file, run.scratch, base)  # noqa: E731
        # The kept poses hold for the scene as it is: another scene (an object elsewhere, after a
        # backtrack or a replan) samples its own.
        key = (self._for_target(target, target.sample_key), here_key(here), scene_key(motion))
        check = bases.reach_check(motion, a.robot, link, at_base, targets, Manipulation.BASE_IK_TIME)
        tried, poses = [], run.bases.poses(key, pool, check)
        while True:
            base = self._for_target(target, lambda: next(poses, None))
            if base is None:
                break
            name = f"base ({base[0]:.3f}, {base[1]:.3f}, yaw {base[2]:.2f})"
            try:
                goal = bases.base_controls(motion, a.control_file, base, a.robot)
                rows, t = motion.path(start, goal, a.control_file)
            except MotionError as e:
                tried.append(Attempt(name, str(e)))
                continue
            yield StepReport(f"{name}, {self._segment(rows)}", t, len(rows))
            tried.append(Attempt(name, "feasible, but the steps after it failed"))
        refused = run.bases.refused.get(key, [])
        if not tried:
            tried = [Attempt("bases", f"no base pose for {target.step.text} among {len(refused)} candidates: "
                             + "; ".join(refused[:REFUSALS_SHOWN]) + ("; ..." if len(refused) > REFUSALS_SHOWN else ""))]
        raise StepFailure(self.step.index, self.step.text, tried)

    def _for_target(self, target, ask):
        """ask(): what the step after this one computes for the sampling (its targets, its poses); a
        failure there (no grasp fits, no room on the support) is this Move's: no base can serve it."""
        try:
            return ask()
        except StepFailure as e:
            raise StepFailure(self.step.index, self.step.text, [Attempt(f"bases for {target.step.text}", str(t)) for t in e.tried]) from None


def here_key(xy):
    """Where the robot stands, to the millimetre: the candidates come nearest it first."""
    return tuple(round(float(v), 3) for v in xy)


def scene_key(motion):
    """Every obstacle where it stands, to the millimetre."""
    return tuple((name, tuple(round(float(v), 3) for v in motion.object_pose(name))) for name in motion.obstacle_names())


register("move", Move)
