"""Just enough PDDL for binding: each action's parameters (name, type) in order, read from the
domain. The planner is the judge of the domain's syntax; what this reader cannot follow it skips."""
import re
from typing import Dict, List, Tuple

_ACTION = re.compile(r"\(\s*:action\s+([^\s()]+)\s+:parameters\s*\(([^()]*)\)", re.IGNORECASE)


def _typed_list(text) -> List[Tuple[str, str]]:
    """'?rob - robot ?from ?to - location' -> [(rob, robot), (from, location), (to, location)]."""
    parameters, pending, words = [], [], text.split()
    i = 0
    while i < len(words):
        if words[i] == "-" and i + 1 < len(words):
            parameters += [(name, words[i + 1].lower()) for name in pending]
            pending, i = [], i + 2
        else:
            pending.append(words[i].lstrip("?").lower())
            i += 1
    return parameters + [(name, "object") for name in pending]


def action_parameters(path) -> Dict[str, List[Tuple[str, str]]]:
    """Lower-cased action name -> [(parameter name, type)]; {} when the file cannot be read."""
    try:
        with open(path, errors="replace") as f:
            text = re.sub(r";[^\n]*", "", f.read())
    except OSError:
        return {}
    return {m.group(1).lower(): _typed_list(m.group(2)) for m in _ACTION.finditer(text)}
