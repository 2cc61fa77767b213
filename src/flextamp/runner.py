"""Algorithm 1 of the paper, with geometric failures fed back to the task level.

Every plan step is bound to its action element and handler, and every handler validated, before
any motion is planned, so configuration errors surface first. The steps are then planned by a
depth-first search over their choices (each handler's `choices()`: grasps, placements, pose-region
samples, IK solutions): when a step has no feasible choice left, the search undoes the steps back
to the latest one with another choice (paths, attachments, object poses, what is held) and goes on
from there. When no choice saves the plan, or the budget of steps tried for one plan is spent, the
failure met deepest becomes knowledge: the facts the configuration's <Feedback> rules draw from it,
else (no rule, or nothing new) the exclusion of its ground action, and the task planner is asked
again from the state that failure's prefix reached (the prefix, the facts and the exclusions are
fields of its request: ff applies them; flextamp.taskplanner). The steps of that prefix are kept:
the task file is one continuous sequence. What the domain declares (action parameters, predicate
arities) comes from the task planner too, asked once per run. With feedback off, the first step
that fails ends the run, as in the paper. The budget bounds the run as a whole: a plan with more
steps to plan than --max-steps is refused before any of them, and the time is checked before
every step is tried, not only after a failure.
"""
import functools
import random
import tempfile
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional

from flextamp import actions
from flextamp.actions import Step, StepReport
from flextamp.bases import BaseCache
from flextamp.binding import bind, bound_steps, role_order, unbound_tags
from flextamp.config import Config
from flextamp.errors import BudgetSpent, ConfigError, MotionError, StepFailure, TaskPlanningError
from flextamp.feedback import check_rules, learned_facts
from flextamp.pddl import Domain
from flextamp.regions import check_initial_state
from flextamp.scene_facts import atom_text, check_predicates, merge, merged_problem
from flextamp.taskfile import Segment, write_whole


@dataclass
class Budget:
    steps_per_plan: int = 60     # step attempts (a choice planned) for one task plan, then replan
    replans: int = 8
    seconds: float = 60.0        # the whole search, from the first motion


@dataclass
class PlanRecord:
    """One task plan tried, for the report."""
    plan: List[str]
    kept: int                    # steps kept from the plan before
    learned: List[str]           # what the replan that made it was told ("(OCCUPIED COUNTERB)", "exclude PICK ...")
    planning_time: float
    outcome: str = "not planned"
    attempts: List[dict] = field(default_factory=list)   # of the failure that ended it


@dataclass
class TampResult:
    plan: List[str]
    objects: List[tuple] = field(default_factory=list)      # (Kautham name, initial pose)
    segments: List[Segment] = field(default_factory=list)
    reports: List[StepReport] = field(default_factory=list)
    task_planning_time: float = 0.0


@dataclass
class _State:
    """What undoing back to a point restores."""
    checkpoint: Optional[int]    # the motion server's scene (Checkpoint); None: it cannot be undone
    holding: dict
    segments: int


@dataclass
class _Frame:
    choices: object              # the step's choices() generator
    before: _State


@dataclass
class _Failure:
    error: StepFailure
    before: _State               # the state the failed step started from
    segments: List[Segment]      # the prefix's paths
    reports: List[StepReport]


class TampRunner:
    """The state the action handlers share: the configuration, the motion server (which owns the
    scene; steps are undone by rolling it back to a checkpoint), what each robot holds, the random
    numbers of sampling, and the paths planned so far. The counts and the plans tried are kept for
    the summary and the report."""

    def __init__(self, config: Config, motion, task_planner: Callable, seed=0, log=print, handlers=None,
                 feedback=True, budget=None, motion_planner=None, write_problem=None):
        self.config, self.motion, self.task_planner, self.log = config, motion, task_planner, log
        self.write_problem = write_problem     # where the problem merged with the scene's facts goes (None: nowhere)
        self.motion_planner = motion_planner   # a planner of the motion server instead of the problem's (None: its own)
        self.can_undo = motion.has("Checkpoint") and motion.has("Rollback")
        self.handlers = actions.HANDLERS if handlers is None else handlers
        self.feedback, self.budget = feedback, budget or Budget()
        self.random = random.Random(seed)
        self.holding = {}      # robot index -> actions.manipulation.Held
        self.segments: List[Segment] = []
        self.reports: List[StepReport] = []
        self.plans: List[PlanRecord] = []
        self.backtracks = self.replans = self.steps_tried = 0
        self.task_planning_time = 0.0
        self.history: List[str] = []    # every failure met, one line each
        self._obstacles = None
        self.scene_facts = None          # scene_facts.Merged of <Facts>, once computed
        self._validated = {}             # (handler type, action element) -> the element validated in this run
        self.steps = []                  # the handlers of the plan being planned, one per step
        self.bases = BaseCache()         # base poses sampled for a Move without <Conf>
        self._scratch = None

    @property
    def scratch(self) -> str:
        """A folder of this run's own files (control files with a sampled base), removed at exit."""
        if self._scratch is None:
            self._scratch = tempfile.TemporaryDirectory(prefix="flextamp-run-")
        return self._scratch.name

    def base_file(self, robot) -> str:
        """The control file that moves the robot's base: its <Robot controlfile> of <Initial> ("" without one)."""
        robots = self.config.robots
        return robots[robot].control_file if robot < len(robots) else ""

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
            self.motion.open(c.kautham, c.dirs)
        except MotionError as e:
            raise ConfigError(f"{c.file}: <kautham> {c.kautham}: {e}")
        if self.motion_planner:
            try:
                self.motion.set_planner(self.motion_planner)
            except MotionError as e:
                raise ConfigError(f"--motion-planner {self.motion_planner}: {e}")
        self._obstacles = None
        objects = []
        for o in c.objects:
            where = f"{c.file}:{o.line}: <Object name=\"{o.name}\">"
            if o.pose is None:   # frame="..." alone: the caller takes it from tf first
                raise ConfigError(f"{where}: frame=\"{o.frame}\": its pose comes from tf (flextamp.perception.take_initial_poses)")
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

    @functools.cached_property
    def domain(self) -> Domain:
        """What the configuration's domain declares and its problem's initial state, as the task
        planner reads them (asked once)."""
        return self.task_planner.describe(self.config.domain, self.config.problem)

    def bind_plan(self, plan, validated=0):
        """One handler per plan step, every one from `validated` on validated: before any motion is
        planned for them."""
        domain = self.domain.actions
        steps = []
        for i, text in enumerate(plan):
            action, handler = bind(self.config, text, self.handlers, domain)
            steps.append(handler(self, Step(i, text, text.upper().split()[1:]), action))
        if not validated:
            for a in unbound_tags(self.config, self.handlers):
                self.log(f"warning: {a.where(self.config.file)}: no action type '{a.kind}' is registered; the plan does not use it")
        for s in steps[validated:]:
            key = (type(s), repr(s.action))   # what validation checks depends on the element alone, not on the scene
            if key not in self._validated:
                s.validate()
                self._validated[key] = s.action
            s.action = self._validated[key]   # as validated (a link name resolved): binding gives a copy per step
        self.steps = steps
        for s in steps[validated:]:
            s.check_in_plan()
        return steps

    @functools.cached_property
    def bound_steps(self) -> List[str]:
        """The ground actions the configuration binds: the only ones the task planner may use."""
        names = self.domain.objects + [w for atom in self.domain.initial for w in atom[1:]] + [o.name for o in self.config.objects] \
            + [r.name for r in self.config.robots]
        return bound_steps(self.config, self.handlers, self.domain.actions, names)

    def _first_plan(self):
        """The first plan, of steps the configuration binds. When there is none, the task planner is
        asked for any plan: a step of it that no element binds is the configuration error to report
        (binding names it and what the elements bind); with none either, the first answer stands."""
        try:
            return self._task_plan(self.config.problem, self.config.domain)
        except TaskPlanningError as bound_only:
            try:
                plan = self._task_plan(self.config.problem, self.config.domain, only_bound=False)
            except TaskPlanningError:
                raise bound_only from None
            self.bind_plan(plan)   # raises the ConfigError of the first unbound step
            raise bound_only       # every step bound after all: the restriction was not why

    def merge_scene_facts(self):
        """The initial facts <Facts> computes, merged with the problem's (warned where they disagree);
        the merged problem written to write_problem when given (the problem as it is without <Facts>)."""
        c = self.config
        if c.facts is not None:
            check_predicates(c.facts, c.file, self.domain.predicates)
            self.scene_facts = merge(c.facts, c.objects, self.domain.initial, c.problem, c.file)
            for w in self.scene_facts.warnings:
                self.log(f"warning: {w}")
            if self.scene_facts.added:
                self.log(f"from the scene: {' '.join(map(atom_text, self.scene_facts.added))}")
        if self.write_problem:
            added = self.scene_facts.added if self.scene_facts else []
            write_whole(self.write_problem, merged_problem(c.problem, added).encode(), "the merged problem")
            self.log(f"merged problem: {self.write_problem}")

    def _task_plan(self, problem, domain, exclude=(), prefix=(), learned=(), facts=(), only_bound=True):
        """A plan of steps the configuration binds (ff is told which: a plan of others could not be
        executed; only_bound=False: any plan); when replanning, ff is given the ground actions to
        leave out, the executed prefix (kept: the plan goes on from where it led) and the facts
        learned along it."""
        start = time.monotonic()
        allowed = self.bound_steps if only_bound else ()
        if self.scene_facts:   # in the initial state: before any prefix step
            facts = [(0, atom_text(a)) for a in self.scene_facts.added] + list(facts)
        replanning = {k: list(v) for k, v in (("allowed", allowed), ("exclude", exclude), ("prefix", prefix),
                                              ("facts", facts)) if v}
        plan = self.task_planner(problem, domain, **replanning)
        elapsed = time.monotonic() - start
        self.task_planning_time += elapsed
        if plan is None:
            raise TaskPlanningError(f"the task planner found no plan for {self.config.problem} (see the ff_node log)")
        kept = len(prefix)
        plan = list(prefix) + list(plan)
        self.plans.append(PlanRecord(plan, kept, list(learned), elapsed))
        label = f"task plan {len(self.plans)}" if len(self.plans) > 1 else "task plan"
        kept_text = f", keeping the first {kept}" if kept else ""
        self.log(f"{label} ({len(plan)} steps, {elapsed:.3f} s{kept_text}): " + ", ".join(plan))
        return plan

    def run(self) -> TampResult:
        self.task_planning_time = 0.0
        if not self.can_undo and self.feedback:
            self.log("warning: the motion server has no Checkpoint and Rollback: steps cannot be undone, so the first "
                     "step that fails ends the run (no backtracking or replanning)")
            self.feedback = False
        objects = self.apply_initial_state()
        initial = self._checkpoint()
        if self.config.feedback:
            check_rules(self.config.feedback, self.config.file, self.handlers, self.domain.actions, self.domain.predicates)
        self.merge_scene_facts()
        plan = self._first_plan()
        steps = self.bind_plan(plan)
        check_initial_state(self.config, self.motion, self.domain.initial)
        if initial is None:
            objects = self.apply_initial_state()   # validating the steps moved the robots
        else:
            self.motion.rollback(initial)
        self.holding.clear()
        self.deadline = time.monotonic() + self.budget.seconds
        facts, excluded, kept = [], [], 0     # facts: (prefix length, atom text)
        while True:
            failure = self._search(steps, kept)
            if failure is None:
                self.plans[-1].outcome = "solved"
                return TampResult(plan, objects, self.segments, self.reports, task_planning_time=self.task_planning_time)
            e = failure.error
            self.plans[-1].outcome = f"failed at step {e.index + 1} ({e.step})"
            self.plans[-1].attempts = [vars(a) for a in e.tried]
            if not self.feedback:
                raise e
            if self.replans >= self.budget.replans or time.monotonic() > self.deadline:
                raise self._final(e, f"budget spent ({self.replans} replans, {self.steps_tried} steps tried, "
                                     f"limits {self.budget.replans} replans, {self.budget.seconds:g} s)")
            kept = e.index
            self._restore(failure.before)
            self.segments[:] = failure.segments
            self.reports[:] = failure.reports
            learned = self._learn(steps[kept], e, facts, excluded)
            if learned is None:
                raise self._final(e, "nothing new to learn from it: its ground action is excluded already"
                                  if e.step.upper() in excluded else "no <Feedback> fact for it, and the task planner "
                                  "cannot exclude ground actions")
            self.replans += 1
            origin = f"the state after step {kept}" if kept else "the initial state"
            self.log(f"replan {self.replans}: step {kept + 1} ({e.step}) failed ({_summary(e)}); learned "
                     f"{', '.join(learned)}; planning again from {origin}")
            plan = self._replan(plan[:kept], facts, excluded, learned, e)
            before_validation = self.motion.checkpoint()
            steps = steps[:kept] + self.bind_plan(plan, validated=kept)[kept:]
            self.motion.rollback(before_validation)

    def _learn(self, step, failure, facts, excluded):
        """What the failure teaches (appended to facts or excluded), or None when nothing new."""
        kept = failure.index
        pddl_objects = {self.obstacle(o.kautham, o.name): o.name.upper() for o in self.config.objects}
        parameters = self.domain.actions.get(step.action.kind, [])
        roles = dict(zip(role_order(step.roles, parameters, step.where), step.step.arguments)) if step.roles else {}
        new = [f for f in learned_facts(self.config.feedback, failure, roles, pddl_objects) if (kept, f) not in facts]
        if new:
            facts += [(kept, f) for f in new]
            return new
        if failure.step.upper() in excluded or not getattr(self.task_planner, "excludes", False):
            return None
        excluded.append(failure.step.upper())
        return [f"exclude {failure.step.upper()}"]

    def _replan(self, prefix, facts, excluded, learned, failure):
        try:
            return self._task_plan(self.config.problem, self.config.domain, excluded, prefix, learned, facts)
        except TaskPlanningError as e:
            self.plans.append(PlanRecord([], len(prefix), list(learned), 0.0, f"no plan: {e}"))
            raise self._final(failure, f"no task plan once it learned {', '.join(learned)} ({e})") from None

    def _final(self, failure, why):
        return StepFailure(failure.index, failure.step, failure.tried,
                           [f"gave up: {why}; every failure:"] + [f"  {line}" for line in self.history])

    def _checkpoint(self):
        return self.motion.checkpoint() if self.can_undo else None

    def _state(self):
        return _State(self._checkpoint(), dict(self.holding), len(self.segments))

    def _restore(self, state):
        self.motion.rollback(state.checkpoint)
        self.holding.clear()
        self.holding.update(state.holding)
        del self.segments[state.segments:]

    def _search(self, steps, first) -> Optional[_Failure]:
        """Plans steps[first:] by depth-first search over their choices: None when every step is
        planned, else the failure met deepest, with the state, paths and reports of its prefix.
        BudgetSpent when the plan cannot be planned within the budget, or the time ran out."""
        if len(steps) - first > self.budget.steps_per_plan:
            raise BudgetSpent(f"the task plan has {len(steps) - first} steps to plan, more than the {self.budget.steps_per_plan} "
                              f"step attempts a plan may take (--max-steps): none was planned")
        frames: List[_Frame] = []
        deepest: Optional[_Failure] = None
        tried_here = 0
        i, backing_from = first, None
        while i < len(steps):
            step = steps[i]
            if time.monotonic() > self.deadline:
                for f in frames:
                    f.choices.close()
                raise BudgetSpent(f"the time budget of {self.budget.seconds:g} s (--time-budget) is spent at step {i + 1} of "
                                  f"{len(steps)} ({step.step.text}), {self.steps_tried} steps tried")
            if len(frames) == i - first:
                frames.append(_Frame(step.choices(), self._state()))
            tried_here += 1
            self.steps_tried += 1
            try:
                report = next(frames[-1].choices)
            except StopIteration:
                failure = StepFailure(step.step.index, step.step.text, [])
            except StepFailure as e:
                failure = e
            else:
                del self.reports[i:]
                self.reports.append(report)
                if backing_from is not None:
                    self.backtracks += 1
                    self.log(f"backtrack {self.backtracks}: step {backing_from.index + 1} ({backing_from.step}) failed "
                             f"({_summary(backing_from)}); step {i + 1} ({step.step.text}) takes another choice")
                    backing_from = None
                self.log(f"[{i + 1}/{len(steps)}] {step.step.text}: {report.choice} "
                         f"({report.planning_time:.3f} s, {report.path_states} states)")
                i += 1
                continue
            if deepest is None or failure.index > deepest.error.index:
                deepest = _Failure(failure, frames[-1].before, list(self.segments[:frames[-1].before.segments]),
                                   list(self.reports[:i]))
            if failure.tried:
                self.history.append(f"plan {len(self.plans)}, step {failure.index + 1} ({failure.step}): "
                                    + "; ".join(str(a) for a in failure.tried))
            frames.pop()
            spent = tried_here >= self.budget.steps_per_plan or time.monotonic() > self.deadline
            if not self.feedback or not frames or spent:
                if spent and frames:
                    self.log(f"search budget spent on plan {len(self.plans)} ({tried_here} steps tried)")
                for f in frames:
                    f.choices.close()
                return deepest
            i -= 1
            self._restore(frames[-1].before)
            backing_from = backing_from or failure
        return None


def _summary(failure):
    """A failure in one line: how many candidates, the first two and why."""
    tried = failure.tried
    if not tried:
        return "no choice"
    text = "; ".join(str(a) for a in tried[:2]) + ("; ..." if len(tried) > 2 else "")
    return f"{len(tried)} candidate{'s' if len(tried) > 1 else ''}: {text}"
