"""What Pick and Place share: region -> target -> region with an attach or a detach between, tried
over candidate configurations in order, each feasible one a choice the search may come back to;
inverse kinematics of gripper poses. The region configuration is <Cont> at <Regioncontrols>; left
out, it is the robot as it stands when the step begins (its base where the Move before took it:
flextamp.bases), and the region may be left open."""
from dataclasses import dataclass
from typing import Iterable, List, Optional, Tuple

from flextamp import bases
from flextamp.actions import ActionHandler
from flextamp.errors import Attempt, ConfigError, MotionError, StepFailure
from flextamp.poses import compose
from flextamp.taskfile import Segment


@dataclass
class Held:
    """What a robot carries after a Pick."""
    obj: str                     # Kautham obstacle
    link: int
    transform: Optional[list]    # the link's pose in the object frame: measured at the grasp, else its Grasptransf (or None)
    grasp: str                   # the grasp's name
    reach: Optional[float] = None   # m from the robot's base to the object, horizontally, when it was grasped


class Manipulation(ActionHandler):
    roles = ("robot", "object", "region")
    fixed_roles = {"region": "<Cont> and <Regioncontrols> are the robot's at one region"}
    _region = None   # (control file, controls) of the robot at the region, once the step began
    # Base sampling for the Move before (flextamp.bases): target poses tried per candidate base, and
    # the time each IK is given there.
    BASE_TARGETS = 3
    BASE_IK_TIME = 0.3

    @classmethod
    def fixed_for(cls, action):
        return cls.fixed_roles if action.region_controls is not None else {}

    def validate(self):
        super().validate()
        if self.action.region_controls is None:
            self.needs_controls_of("<Regioncontrols>")
        if self.action.region_controls is None and self.action.grasps:
            line = self.action.lines.get("Graspconf", self.action.lines.get("Graspcontrols"))
            raise ConfigError(f"{self.run.config.file}:{line}: <Graspconf> of {self.where}: grasp "
                              "configurations are the arm's at one base: give <Regioncontrols> with them, or leave the grasps "
                              "to <Grasptransf> or to the geometry")

    def region(self) -> Tuple[str, List[float]]:
        """(control file, controls) of the robot at the step's region: <Cont> and <Regioncontrols>;
        without <Regioncontrols>, the robot where it stands now, under <Cont> (bases.at_base)."""
        if self._region is None:
            a = self.action
            if a.region_controls is not None:
                self._region = (a.control_file, a.region_controls)
            else:
                try:
                    self._region = bases.at_base(self.run.motion, a.robot, self.run.base_file(a.robot), a.control_file, self.run.scratch)
                except MotionError as e:
                    raise StepFailure(self.step.index, self.step.text, [("region", f"the robot where it stands: {e}")]) from None
        return self._region

    def base_targets(self):
        """(the x y points the base should face, the link that reaches, a function from a candidate
        base to the link's target poses there, best first): what the Move before this step samples
        its base for."""
        raise NotImplementedError(f"{type(self).__name__}.base_targets")

    def sample_key(self):
        """What the base poses sampled for this step are cached under: (action, robot, region, object)."""
        raise NotImplementedError(f"{type(self).__name__}.sample_key")

    def ik_candidates(self, link, targets, time_limit=0) -> Iterable[Tuple[str, Optional[list], Optional[str]]]:
        """(name, controls or None, why not) for each (name, world pose of the link) target; time_limit:
        of each IK (0: the server's)."""
        seed = self.region()[1]
        for name, target in targets:
            try:
                yield name, self.run.motion.ik(self.action.robot, link, target, seed, time_limit), None
            except MotionError as e:
                yield name, None, f"IK found no solution ({e})"

    def feasible(self, candidates, what, first_kind, carried, change, undo):
        """Yields (name, planning time, states) for each candidate configuration, in order, that is
        free and is reached and left by paths, whose segments are appended; then raises StepFailure
        with every candidate and why. The robot is put at the region under the action's control
        file first, and again when the search comes back for another candidate (it undid the step
        in between); a failed candidate leaves it there, its change (attach or detach) undone."""
        motion, a = self.run.motion, self.action
        tried, candidates = [], iter(candidates)
        at_region = False
        while True:
            if not at_region:
                control_file, region = self.region()
                motion.use_controls(control_file)
                motion.place_robots(region)
                at_region = True
            try:
                name, target, why = next(candidates)
            except StopIteration:
                raise StepFailure(self.step.index, self.step.text, tried) from None
            if target is None:
                tried.append(Attempt(name, why))
                continue
            collision = motion.collision(target)
            if collision:
                tried.append(Attempt(name, f"{what} configuration in collision: {collision}", collision.obstacle or None))
                continue
            try:
                segments, t = self._two_paths(target, first_kind, carried, change, undo)
            except MotionError as e:
                tried.append(Attempt(name, str(e)))
                continue
            self.run.segments.extend(segments)
            yield name, t, sum(len(s.rows) for s in segments)
            at_region = False
            tried.append(Attempt(name, "feasible, but the steps after it failed"))

    def _two_paths(self, target, first_kind, carried, change, undo):
        motion, robot = self.run.motion, self.action.robot
        controls, region = self.region()
        rows_to, t1 = motion.path(region, target, controls)
        change()
        try:
            rows_back, t2 = motion.path(target, region, controls)
        except MotionError:
            undo()
            motion.place_robots(region)
            raise
        obj, link = carried
        second_kind = "Transit" if first_kind == "Transfer" else "Transfer"
        return [Segment(kind, rows, obj if kind == "Transfer" else None, robot, link)
                for kind, rows in ((first_kind, rows_to), (second_kind, rows_back))], t1 + t2


def base_xy(run, robot):
    """Where the robot's base stands now (x y): what generated grasps and placements face."""
    return run.motion.robot_pose(robot)[:2]


def gripper_targets(object_pose, transforms):
    """(name, object pose ∘ transform) for each named grasp transform."""
    return [(name, compose(object_pose, t)) for name, t in transforms]
