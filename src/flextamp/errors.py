"""The client's errors, one per cause, each mapped to an exit status by tamp_client.py."""
from dataclasses import dataclass
from typing import Optional


class ConfigError(Exception):
    """A configuration problem, naming the file, the line and what was expected (exit 2)."""


class TaskPlanningError(Exception):
    """The task planner found no plan (exit 3)."""


class MotionError(Exception):
    """A motion request that failed, with the server's reason."""


class ServerLost(Exception):
    """A server did not answer or stopped answering (exit 4)."""


class ServerBusy(ServerLost):
    """The motion server's scene is held by another client (exit 4)."""


class SceneLost(ServerLost):
    """Another caller changed the motion server's scene during the run: no result of it stands (exit 4)."""


class BudgetSpent(Exception):
    """The run's budget (--max-steps, --time-budget) cannot hold, or held, the plan (exit 1)."""


class OutputError(Exception):
    """The task file or the report could not be written (exit 5), naming the file and why."""


@dataclass(frozen=True)
class Collision:
    """What CheckCollision found: its message ("redcan (attached) collides with counterA") and the
    obstacle it names (collidedObs; "" when a robot collides with itself or another robot)."""
    text: str
    obstacle: str

    def __str__(self):
        return self.text


@dataclass(frozen=True)
class Attempt:
    """One candidate of a step and why it failed; a collision names the Kautham obstacle hit."""
    candidate: str
    why: str
    obstacle: Optional[str] = None

    def __str__(self):
        return f"{self.candidate}: {self.why}"


class StepFailure(Exception):
    """A plan step found no feasible motion: every candidate tried and why (exit 1). `tried`
    holds Attempts (or (candidate, why) pairs); `history`, lines on what was tried before
    (earlier plans and branches), is printed after them."""

    def __init__(self, index, step, tried, history=()):
        self.index, self.step, self.history = index, step, list(history)
        self.tried = [t if isinstance(t, Attempt) else Attempt(*t) for t in tried]
        lines = [f"step {index + 1} ({step}) failed; tried:"] + [f"  - {t}" for t in self.tried]
        text = "\n".join(lines) if tried else f"step {index + 1} ({step}) failed: no candidate to try"
        if self.history:
            text += "\n" + "\n".join(self.history)
        super().__init__(text)


def planning_failure(status, message, problem):
    """The error for a PlanPDDL that did not solve, by its status (srv/PlanPDDL.srv):
    input-error: the PDDL the configuration names, or a fact its <Feedback> rules drew, is wrong
    (the message says where): ConfigError, exit 2; busy: ff_node plans for others as much as it
    may: ServerLost, exit 4; unsolvable, time-limit, memory-limit, internal-error (and a status
    this client does not know): TaskPlanningError, exit 3."""
    reason = message or "no reason given"
    if status == "input-error":
        return ConfigError(f"{reason} (the PDDL named by the configuration, or a fact its <Feedback> rules drew)")
    if status == "busy":
        return ServerLost(f"the task planner is busy: {reason}")
    return TaskPlanningError(f"the task planner found no plan for {problem}: {reason} [{status or 'no status'}]")
