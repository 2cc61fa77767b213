"""Algorithm 1 of the paper: task plan, then the motions of each step through the motion server.

Every plan step is bound to its action element before any motion is planned, so configuration
errors surface first. A step fails with every candidate it tried and why; nothing is written then.
"""
import random
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional

from flextamp.config import Action, Config, ConfigError, bind
from flextamp.motion import MotionError
from flextamp.poses import compose, from_axis_angle_pose
from flextamp.taskfile import Segment

POSE_REGION_SAMPLES = 20


class TaskPlanningError(Exception):
    """The task planner found no plan."""


class StepFailure(Exception):
    def __init__(self, index, step, tried):
        self.index, self.step, self.tried = index, step, tried
        lines = [f"step {index + 1} ({step}) failed; tried:"] + [f"  - {name}: {why}" for name, why in tried]
        super().__init__("\n".join(lines) if tried else f"step {index + 1} ({step}) failed: no candidate to try")


@dataclass
class StepReport:
    step: str
    choice: str
    planning_time: float
    path_states: int


@dataclass
class TampResult:
    plan: List[str]
    segments: List[Segment] = field(default_factory=list)
    reports: List[StepReport] = field(default_factory=list)
    task_planning_time: float = 0.0


class TampRunner:
    def __init__(self, config: Config, motion, task_planner: Callable[[str, str], Optional[List[str]]], seed=0,
                 log=print):
        self.config, self.motion, self.task_planner, self.log = config, motion, task_planner, log
        self.random = random.Random(seed)
        self.holding = {}   # robot index -> (kautham object, link, grasp transform or None, grasp name)

    def apply_initial_state(self):
        self.motion.open(self.config.kautham)
        for o in self.config.objects:
            self.motion.set_object_pose(o.kautham_name, o.pose)
        for r in self.config.robots:
            self.motion.use_controls(r.control_file)
            self.motion.place_robots(r.controls)

    def check_actions(self, actions: List[Action]):
        """Control vectors of every action against its control file, before any planning."""
        for a in actions:
            where = f"{self.config.file}:{a.line}: <{a.kind.capitalize()} {' '.join(a.arguments)}>"
            try:
                self.motion.use_controls(a.control_file)
            except MotionError as e:
                raise ConfigError(f"{where} <Cont>: {e}")
            vectors = [("Regioncontrols", a.region_controls)] + list(zip(a.grasp_names, a.grasps)) + [("Conf", c) for c in a.confs]
            for name, controls in vectors:
                if controls is None:
                    continue
                try:
                    self.motion.collision(controls)
                except MotionError as e:
                    raise ConfigError(f"{where} {name}: {e}")

    def run(self) -> TampResult:
        self.apply_initial_state()
        start = time.monotonic()
        plan = self.task_planner(self.config.problem, self.config.domain)
        task_time = time.monotonic() - start
        if plan is None:
            raise TaskPlanningError(f"the task planner found no plan for {self.config.problem} (see the ff_node log)")
        self.log(f"task plan ({len(plan)} steps, {task_time:.3f} s): " + ", ".join(plan))
        actions = [bind(self.config, step) for step in plan]
        self.check_actions(actions)
        self.apply_initial_state()
        result = TampResult(plan, task_planning_time=task_time)
        for i, (step, a) in enumerate(zip(plan, actions)):
            handler = {"pick": self.pick, "place": self.place, "move": self.move}.get(a.kind)
            if handler is None:
                raise ConfigError(f"{self.config.file}:{a.line}: action <{a.kind}> is none of Pick, Place, Move")
            report = handler(i, step, a, result.segments)
            result.reports.append(report)
            self.log(f"[{i + 1}/{len(plan)}] {step}: {report.choice} ({report.planning_time:.3f} s, {report.path_states} states)")
        return result

    # Actions ---------------------------------------------------------------------------------

    def _two_paths(self, a, target, first_kind, carried, change, undo):
        """region -> target, then attach or detach (change), then target -> region; a failure
        undoes the change, so that the next candidate starts from the same state."""
        rows_to, t1 = self.motion.path(a.region_controls, target)
        self.motion.place_robots(target)
        change()
        try:
            rows_back, t2 = self.motion.path(target, a.region_controls)
        except MotionError:
            undo()
            self.motion.place_robots(a.region_controls)
            raise
        self.motion.place_robots(a.region_controls)
        obj, link = carried
        first = Segment(first_kind, rows_to, obj if first_kind == "Transfer" else None, a.robot, link)
        second_kind = "Transit" if first_kind == "Transfer" else "Transfer"
        second = Segment(second_kind, rows_back, obj if second_kind == "Transfer" else None, a.robot, link)
        return [first, second], t1 + t2

    def _first_feasible(self, index, step, a, candidates, what, first_kind, carried, change, undo):
        """(index, name, segments, planning time) of the first candidate configuration that is
        collision-free and reached and left by paths; else StepFailure listing each and why."""
        tried = []
        for k, (name, target, why) in enumerate(candidates):
            if target is None:
                tried.append((name, why))
                continue
            collision = self.motion.collision(target)
            if collision:
                tried.append((name, f"{what} configuration in collision: {collision}"))
                continue
            try:
                new, t = self._two_paths(a, target, first_kind, carried, change, undo)
            except MotionError as e:
                tried.append((name, str(e)))
                continue
            return k, name, new, t
        raise StepFailure(index, step, tried)

    def _ik_candidates(self, a, targets):
        """(name, controls or None, why not) for each (name, gripper pose) target."""
        for name, target in targets:
            try:
                yield name, self.motion.ik(a.robot, target, a.region_controls), None
            except MotionError as e:
                yield name, None, f"IK found no solution ({e})"

    def pick(self, index, step, a, segments):
        if a.obj is None or a.link is None or a.region_controls is None:
            raise ConfigError(f"{self.config.file}:{a.line}: <Pick> needs <Obj>, <Link> and <Regioncontrols>")
        self.motion.use_controls(a.control_file)
        self.motion.place_robots(a.region_controls)
        if a.grasps:
            candidates = [(n, g, None) for n, g in zip(a.grasp_names, a.grasps)]
        elif a.grasp_transforms:  # gripper pose = object pose (given, or where the object is) ∘ transform
            object_pose = a.pose or from_axis_angle_pose(self.motion.object_pose(a.obj))
            candidates = list(self._ik_candidates(a, [(f"grasp transform {k + 1}", compose(object_pose, t))
                                                      for k, t in enumerate(a.grasp_transforms)]))
        elif a.pose:  # the gripper pose itself
            candidates = list(self._ik_candidates(a, [("pose", a.pose)]))
        else:
            raise ConfigError(f"{self.config.file}:{a.line}: <Pick> needs <Graspconf>, <Grasptransf> or <Pose>")
        k, name, new, t = self._first_feasible(index, step, a, candidates, "grasp", "Transit", (a.obj, a.link),
                                               lambda: self.motion.attach(a.robot, a.link, a.obj),
                                               lambda: self.motion.detach(a.obj))
        segments.extend(new)
        transform = a.grasp_transforms[k] if not a.grasps and a.grasp_transforms else None
        self.holding[a.robot] = (a.obj, a.link, transform, name)
        return StepReport(step, f"grasp '{name}'", t, sum(len(s.rows) for s in new))

    def place(self, index, step, a, segments):
        if a.robot not in self.holding:
            raise StepFailure(index, step, [("precondition", "the robot holds nothing")])
        obj, link, grasp_transform, grasp_name = self.holding[a.robot]
        self.motion.use_controls(a.control_file)
        self.motion.place_robots(a.region_controls)
        if a.grasps:
            # Placements made for the grasp in use (same name) when there are any: another grasp
            # holds the object elsewhere in the hand, and would release it in the air.
            candidates = [(n, g, None) for n, g in zip(a.grasp_names, a.grasps)]
            matching = [c for c in candidates if c[0] == grasp_name]
            candidates = matching or candidates
        else:
            transforms = [grasp_transform] if grasp_transform else a.grasp_transforms
            if not transforms:
                raise ConfigError(f"{self.config.file}:{a.line}: <Place> by <Pose> or <Poseregion> needs the grasp "
                                  "transform: give <Grasptransf> in the Pick or the Place")
            poses = [("pose", a.pose)] if a.pose else []
            if not poses and a.pose_region:
                xmin, xmax, ymin, ymax, z = a.pose_region[:5]
                poses = [(f"sample {k + 1}", [self.random.uniform(xmin, xmax), self.random.uniform(ymin, ymax), z] + a.pose_region[5:])
                         for k in range(POSE_REGION_SAMPLES)]
            candidates = list(self._ik_candidates(a, [(f"{pose_name}, transform {k + 1}", compose(pose, t))
                                                      for pose_name, pose in poses for k, t in enumerate(transforms)]))
        _, name, new, t = self._first_feasible(index, step, a, candidates, "placement", "Transfer", (obj, link),
                                               lambda: self.motion.detach(obj),
                                               lambda: self.motion.attach(a.robot, link, obj))
        segments.extend(new)
        del self.holding[a.robot]
        return StepReport(step, f"placement '{name}'", t, sum(len(s.rows) for s in new))

    def move(self, index, step, a, segments):
        if len(a.confs) != 2:
            raise ConfigError(f"{self.config.file}:{a.line}: <Move> needs two configurations (Conf, Conf or InitControls, GoalControls)")
        self.motion.use_controls(a.control_file)
        self.motion.place_robots(a.confs[0])
        try:
            rows, t = self.motion.path(a.confs[0], a.confs[1])
        except MotionError as e:
            raise StepFailure(index, step, [("path", str(e))])
        self.motion.place_robots(a.confs[1])
        held = self.holding.get(a.robot)
        segments.append(Segment("Transfer", rows, held[0], a.robot, held[1]) if held else Segment("Transit", rows))
        return StepReport(step, "carrying " + held[0] if held else "empty-handed", t, len(rows))
