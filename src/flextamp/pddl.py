"""PDDL as the client handles it: atoms it writes (the facts of <Feedback> rules) and what a
domain declares, as ff tells it. The client parses no PDDL file: ff_node's DescribeDomain reads
the domain, and PlanPDDL plans from the original files with the executed prefix, the learned
facts and the excluded ground actions as request fields (flextamp.taskplanner)."""
import re
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

_ATOM = re.compile(r"\(\s*([^\s()]+)((?:\s+[^\s()]+)*)\s*\)")


def ground_fact(text):
    """'(obstructs GREENCAN REDCAN)' -> ['obstructs', 'greencan', 'redcan'] (variables such as
    ?object are words too); ValueError when the text is not one atom."""
    m = _ATOM.fullmatch(text.strip())
    if m is None:
        raise ValueError(f"'{text}' is not an atom such as (occupied COUNTERB): a predicate and its arguments "
                         "in one pair of parentheses")
    return [m.group(1).lower()] + m.group(2).lower().split()


@dataclass(frozen=True)
class Domain:
    """What a PDDL domain declares; names lower case."""
    actions: Dict[str, List[Tuple[str, str]]]               # action -> [(parameter name without '?', type)], in order
    predicates: Dict[str, int]                              # predicate -> number of arguments
    types: Dict[str, str] = field(default_factory=dict)     # type -> its parent ("" for object)
    initial: List[List[str]] = field(default_factory=list)  # with a problem: its initial atoms, ["in", "redcan", "countera"]
    objects: List[str] = field(default_factory=list)        # with a problem: its objects and the domain's constants
