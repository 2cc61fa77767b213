"""Algorithm 1 of the paper: task plan, then the motions of each step through the motion server.

Every plan step is bound to its action element and handler, and every handler validated, before
any motion is planned, so configuration errors surface first. A step fails with every candidate
it tried and why; nothing is written then.
"""
import random
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional

from flextamp import actions
from flextamp.actions import Step, StepReport
from flextamp.binding import bind, unbound_tags
from flextamp.config import Config
from flextamp.errors import ConfigError, MotionError, TaskPlanningError
from flextamp.pddl import action_parameters
from flextamp.taskfile import Segment


@dataclass
class TampResult:
    plan: List[str]
    objects: List[tuple] = field(default_factory=list)      # (Kautham name, initial pose)
    segments: List[Segment] = field(default_factory=list)
    reports: List[StepReport] = field(default_factory=list)
    task_planning_time: float = 0.0


class TampRunner:
    """The state the action handlers share: the configuration, the motion server, what each robot
    holds, the random numbers of sampling, and the paths planned so far."""

    def __init__(self, config: Config, motion, task_planner: Callable[[str, str], Optional[List[str]]], seed=0,
                 log=print, handlers=None):
        self.config, self.motion, self.task_planner, self.log = config, motion, task_planner, log
        self.handlers = actions.HANDLERS if handlers is None else handlers
        self.random = random.Random(seed)
        self.holding = {}      # robot index -> actions.manipulation.Held
        self.segments: List[Segment] = []
        self._obstacles = None

    def obstacle(self, ref, where):
        """The Kautham obstacle a configuration names: by name, else by index in the problem's order."""
        if self._obstacles is None:
            self._obstacles = self.motion.obstacle_names()
        if ref in self._obstacles:
            return ref
        if ref.isdigit() and int(ref) < len(self._obstacles):
            return self._obstacles[int(ref)]
        raise ConfigError(f"{where}: no obstacle '{ref}' in {self.config.kautham} (its obstacles, by index: "
                          + ", ".join(f"{i} {n}" for i, n in enumerate(self._obstacles)) + ")")

    def apply_initial_state(self):
        """Opens the problem and sets the initial state; what the server refuses is a configuration
        error at the element's line."""
        c = self.config
        try:
            self.motion.open(c.kautham)
        except MotionError as e:
            raise ConfigError(f"{c.file}: <kautham> {c.kautham}: {e}")
        self._obstacles = None
        objects = []
        for o in c.objects:
            where = f"{c.file}:{o.line}: <Object name=\"{o.name}\">"
            name = self.obstacle(o.kautham, where)
            try:
                self.motion.set_object_pose(name, o.pose)
            except MotionError as e:
                raise ConfigError(f"{where}: {e}")
            objects.append((name, o.pose))
        for r in c.robots:
            where = f"{c.file}:{r.line}: <Robot name=\"{r.name}\">"
            try:
                self.motion.use_controls(r.control_file)
                self.motion.place_robots(r.controls)
            except MotionError as e:
                raise ConfigError(f"{where}: {e}")
        return objects

    def bind_plan(self, plan):
        """One handler per plan step, every one validated: before any motion is planned."""
        domain = action_parameters(self.config.domain)
        steps = []
        for i, text in enumerate(plan):
            action, handler = bind(self.config, text, self.handlers, domain)
            steps.append(handler(self, Step(i, text, text.upper().split()[1:]), action))
        for a in unbound_tags(self.config, self.handlers):
            self.log(f"warning: {a.where(self.config.file)}: no action type '{a.kind}' is registered; the plan does not use it")
        for s in steps:
            s.validate()
        return steps

    def run(self) -> TampResult:
        self.apply_initial_state()
        start = time.monotonic()
        plan = self.task_planner(self.config.problem, self.config.domain)
        task_time = time.monotonic() - start
        if plan is None:
            raise TaskPlanningError(f"the task planner found no plan for {self.config.problem} (see the ff_node log)")
        self.log(f"task plan ({len(plan)} steps, {task_time:.3f} s): " + ", ".join(plan))
        steps = self.bind_plan(plan)
        result = TampResult(plan, self.apply_initial_state(), self.segments, task_planning_time=task_time)
        self.holding.clear()
        for s in steps:
            report = s.plan()
            result.reports.append(report)
            self.log(f"[{s.step.index + 1}/{len(plan)}] {s.step.text}: {report.choice} "
                     f"({report.planning_time:.3f} s, {report.path_states} states)")
        return result
