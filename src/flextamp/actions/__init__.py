"""Action types: a registry from action tag (the PDDL action's name) to the handler that plans it.

A handler is one class: `roles` (the attribute names bound by name to the PDDL parameters; empty:
the attributes in document order), `fixed_roles` (those an element may not leave open, and why;
`fixed_for(element)` when that depends on what the element gives),
`validate()` (run for every step of the plan before any motion
is planned; raise ConfigError with `self.where`) and `plan()` (append the step's paths to
`self.run.segments`, return a StepReport; raise StepFailure with what was tried), or instead
`choices()`, a generator of every feasible choice for the search to backtrack over. One call
registers it:

    from flextamp.actions import ActionHandler, StepReport, register

    class Wave(ActionHandler):
        def plan(self):
            ...
            return StepReport("waved", planning_time, states)

    register("wave", Wave)

Pick, Place and Move are handlers like any other (pick.py, place.py, move.py).
"""
import importlib
import importlib.util
import os
from dataclasses import dataclass
from typing import Dict, Iterator, List, Tuple

from flextamp.config import Action
from flextamp.errors import ConfigError, MotionError

HANDLERS: Dict[str, type] = {}


def register(tag: str, handler: type) -> type:
    """Makes `handler` plan the action elements (and plan steps) named `tag`, case-insensitively."""
    HANDLERS[tag.lower()] = handler
    return handler


def load(module: str):
    """Imports a module of handlers (a module name, or a .py file) so that it registers them."""
    try:
        if module.endswith(".py"):
            if not os.path.isfile(module):
                raise ConfigError(f"--actions {module}: no such file")
            spec = importlib.util.spec_from_file_location(os.path.splitext(os.path.basename(module))[0], module)
            spec.loader.exec_module(importlib.util.module_from_spec(spec))
        else:
            importlib.import_module(module)
    except ConfigError:
        raise
    except Exception as e:  # noqa: BLE001 - whatever the user's module raises, reported as theirs
        raise ConfigError(f"--actions {module}: cannot load it: {type(e).__name__}: {e}")


@dataclass
class StepReport:
    choice: str           # what was chosen ("grasp 'top'", ...), printed with the step
    planning_time: float  # seconds of motion planning
    path_states: int


@dataclass
class Step:
    index: int            # 0-based position in the plan
    text: str             # "PICK TIAGO REDCAN COUNTERA"
    arguments: List[str]


class ActionHandler:
    roles: tuple = ()
    fixed_roles: Dict[str, str] = {}   # role -> why an element must name it (its data holds for one value)
    not_read: Dict[str, str] = {}      # child element -> why this action type refuses it (it would be ignored)

    def __init__(self, run, step: Step, action: Action):
        self.run, self.step, self.action = run, step, action
        self.where = action.where(run.config.file)

    @classmethod
    def fixed_for(cls, action: Action) -> Dict[str, str]:
        """The roles this element may not leave open, and why: by default fixed_roles."""
        return cls.fixed_roles

    @classmethod
    def variants(cls, action: Action, arguments: List[str]) -> List[Tuple[List[str], Action]]:
        """(plan-step arguments, element) for each step the element stands for, given its own
        arguments: by default only that step, as written."""
        return [(arguments, action)]

    def step_roles(self) -> Dict[str, str]:
        """Role -> the step's argument (robot, object, region, ...)."""
        from flextamp.binding import role_order   # binding reads the handlers: imported when bound
        parameters = self.run.domain.actions.get(self.action.kind, [])
        return dict(zip(role_order(self.roles, parameters, self.where), self.step.arguments))

    def needs_controls_of(self, what):
        """A ConfigError unless the motion server computes controls (ControlsOf), which `what` left out needs."""
        if not self.run.motion.has("ControlsOf"):
            raise ConfigError(f"{self.where}: no {what}, so the robot's configuration is computed by the motion server's "
                              f"ControlsOf, which it does not offer (Kautham's own server): give {what}")

    def validate(self):
        """What the motion server can check before planning: the control file, the robot, and
        that every control vector fits the control set."""
        a, motion = self.action, self.run.motion
        for tag, why in self.not_read.items():
            if tag in a.lines:
                raise ConfigError(f"{self.run.config.file}:{a.lines[tag]}: <{tag}> of {self.where}: {why}")
        try:
            motion.robot_pose(a.robot)
        except MotionError as e:
            raise ConfigError(f"{self.where} <Rob>{a.robot}</Rob>: {e}")
        try:
            motion.use_controls(a.control_file)
        except MotionError as e:
            raise ConfigError(f"{self.where} <Cont>: {e}")
        vectors = [("Regioncontrols", a.region_controls)] + a.grasps + [("Conf", c) for c in a.confs]
        for name, controls in vectors:
            if controls is not None:
                try:
                    collision = motion.collision(controls)
                except MotionError as e:
                    raise ConfigError(f"{self.where} {name}: {e}")
                # Every motion of the step starts and ends at the region: in collision, none can.
                if collision and name == "Regioncontrols":
                    raise ConfigError(f"{self.run.config.file}:{a.lines[name]}: <Regioncontrols> of {self.where}: the robot's "
                                      f"configuration at the region is in collision: {collision}")

    def check_in_plan(self):
        """What the step needs of the plan around it, checked before any motion is planned (a
        ConfigError): by default nothing."""

    def plan(self) -> StepReport:
        raise NotImplementedError(f"{type(self).__name__}.plan")

    def choices(self) -> Iterator[StepReport]:
        """The step's feasible choices, one at a time: each appends its paths and changes the scene
        as plan() does, and when the search comes back for another (after undoing this one: the
        scene, `self.run.holding` and `self.run.segments` as before the step) the next is planned.
        Ends, or raises StepFailure with what was tried, when there is none left. By default the
        one choice of plan(); Pick and Place offer every feasible grasp and placement."""
        yield self.plan()


def _register_builtin():
    from flextamp.actions import move, pick, place  # noqa: F401 - each registers its handler


_register_builtin()
