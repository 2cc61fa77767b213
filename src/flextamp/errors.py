"""The client's errors, one per cause, each mapped to an exit status by tamp_client.py."""
import re

# PlanPDDL reports a file it could not read as "file:line:column: ...".
PARSE_ERROR = re.compile(r"^(?P<file>[^\n]+?):\d+:\d+: ")


class ConfigError(Exception):
    """A configuration problem, naming the file, the line and what was expected (exit 2)."""


class TaskPlanningError(Exception):
    """The task planner found no plan (exit 3)."""


class MotionError(Exception):
    """A motion request that failed, with the server's reason."""


class ServerLost(Exception):
    """A server did not answer or stopped answering (exit 4)."""


class StepFailure(Exception):
    """A plan step found no feasible motion: every candidate tried and why (exit 1)."""

    def __init__(self, index, step, tried):
        self.index, self.step, self.tried = index, step, tried
        lines = [f"step {index + 1} ({step}) failed; tried:"] + [f"  - {name}: {why}" for name, why in tried]
        super().__init__("\n".join(lines) if tried else f"step {index + 1} ({step}) failed: no candidate to try")


def planning_failure(message, domain, problem):
    """The error for a failed PlanPDDL: a configuration error when a PDDL file is broken."""
    m = PARSE_ERROR.match(message or "")
    if m and m.group("file") in (domain, problem):
        return ConfigError(f"{message} (PDDL file named by the configuration)")
    return TaskPlanningError(f"the task planner found no plan for {problem}: {message or 'no reason given'}")
