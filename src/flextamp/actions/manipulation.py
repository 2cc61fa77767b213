"""What Pick and Place share: region -> target -> region with an attach or a detach between, tried
over candidate configurations in order, each feasible one a choice the search may come back to;
inverse kinematics of gripper poses."""
from dataclasses import dataclass
from typing import Iterable, Optional, Tuple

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

    def validate(self):
        super().validate()
        if self.action.region_controls is None:
            raise ConfigError(f"{self.where}: needs <Regioncontrols> (the robot's configuration at the region)")

    def ik_candidates(self, link, targets, time_limit=0) -> Iterable[Tuple[str, Optional[list], Optional[str]]]:
        """(name, controls or None, why not) for each (name, world pose of the link) target; time_limit:
        of each IK (0: the server's)."""
        for name, target in targets:
            try:
                yield name, self.run.motion.ik(self.action.robot, link, target, self.action.region_controls, time_limit), None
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
                motion.use_controls(a.control_file)
                motion.place_robots(a.region_controls)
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
        motion, region, robot, controls = self.run.motion, self.action.region_controls, self.action.robot, self.action.control_file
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
