"""Facts from the scene (issue 21, item 5): the initial PDDL facts geometry decides, computed from
the poses of <Initial> and the extents the configuration gives its regions.

    <Facts in="in" on="on" clear="clear" handempty="handempty" footprint="0.05">
      <Region name="COUNTERA">0.7 1.3 -0.6 0.6</Region>     (xmin xmax ymin ymax, world frame)
    </Facts>

Each attribute maps a relation to the domain's predicate; only the mapped ones are computed:
  in ?object ?region   the object's x y lies in the region's box;
  on ?top ?below       the top's x y is within `footprint` (m, default 0.05) of the one below, and it
                       stands higher (the nearest below it, when several);
  clear ?object        nothing is on it;
  handempty            the robots hold nothing (always so at the start: <Initial> attaches nothing).
Only objects of <Initial> and regions of <Region> are decided. The problem's :init is merged with
them: what geometry adds is sent to the task planner as PlanPDDL facts of the initial state (the
PDDL file is not rewritten); a given fact the geometry contradicts is warned about at its line.
"""
import math
import re
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from flextamp.errors import ConfigError

RELATIONS = {"in": 2, "on": 2, "clear": 1, "handempty": 0}   # relation -> its predicate's arity
DEFAULT_FOOTPRINT = 0.05


@dataclass
class FactsRule:
    """The <Facts> element: relation -> predicate (lower case), region boxes, the footprint."""
    predicates: Dict[str, str]
    regions: Dict[str, List[float]]      # region (upper case) -> xmin xmax ymin ymax
    footprint: float
    line: int
    lines: Dict[str, int] = field(default_factory=dict)   # region -> its <Region>'s line


def read_facts(element, file, numbers) -> Optional[FactsRule]:
    """The <Facts> element (the schema has checked its shape); numbers(element, file, count) reads
    a list of numbers as config.py does."""
    if element is None:
        return None
    where = f"{file}:{element.sourceline}: <Facts>"
    predicates = {r: element.get(r).lower() for r in RELATIONS if element.get(r)}
    try:
        footprint = float(element.get("footprint", DEFAULT_FOOTPRINT))
        if not (math.isfinite(footprint) and footprint > 0):
            raise ValueError
    except ValueError:
        raise ConfigError(f"{where}: footprint=\"{element.get('footprint')}\": expected a distance in metres above 0") from None
    rule = FactsRule(predicates, {}, footprint, element.sourceline)
    for e in element:
        if not isinstance(e.tag, str):
            continue
        box = numbers(e, file, 4)
        if box[0] > box[1] or box[2] > box[3]:
            raise ConfigError(f"{file}:{e.sourceline}: <Region name=\"{e.get('name')}\">: expected xmin xmax ymin ymax "
                              "with xmin <= xmax and ymin <= ymax")
        rule.regions[e.get("name").upper()] = box
        rule.lines[e.get("name").upper()] = e.sourceline
    if "in" in predicates and not rule.regions:
        raise ConfigError(f"{where}: in=\"{predicates['in']}\" needs the regions' extents: <Region name=\"...\">xmin xmax ymin ymax</Region>")
    return rule


def check_predicates(rule: FactsRule, file, predicates: Dict[str, int]):
    """Each mapped predicate is the domain's, with the relation's arity."""
    for relation, name in rule.predicates.items():
        where = f'{file}:{rule.line}: <Facts {relation}="{name}">'
        if name not in predicates:
            raise ConfigError(f"{where}: the domain declares no predicate '{name}' (it has: {', '.join(sorted(predicates))})")
        if predicates[name] != RELATIONS[relation]:
            raise ConfigError(f"{where}: '{name}' takes {predicates[name]} arguments in the domain; "
                              f"'{relation}' relates {RELATIONS[relation]}")


def geometric_facts(rule: FactsRule, objects) -> List[Tuple[str, ...]]:
    """The atoms (lower case tuples) the scene makes true; objects: <Initial>'s ObjectStates."""
    p = rule.predicates
    facts = []
    if "in" in p:
        for o in objects:
            facts += [(p["in"], o.name.lower(), region.lower()) for region, (x0, x1, y0, y1) in rule.regions.items()
                      if x0 <= o.pose[0] <= x1 and y0 <= o.pose[1] <= y1]
    below = {}   # object -> the object it stands on
    for o in objects:
        under = [b for b in objects if b is not o and b.pose[2] < o.pose[2]
                 and math.dist(o.pose[:2], b.pose[:2]) <= rule.footprint]
        if under:
            below[o.name.lower()] = max(under, key=lambda b: b.pose[2]).name.lower()
    if "on" in p:
        facts += [(p["on"], top, under) for top, under in below.items()]
    if "clear" in p:
        facts += [(p["clear"], o.name.lower()) for o in objects if o.name.lower() not in below.values()]
    if "handempty" in p:
        facts.append((p["handempty"],))
    return facts


def decided(rule: FactsRule, objects, atom) -> bool:
    """Whether geometry decides a given atom: its predicate is mapped, and its arguments are objects
    of <Initial> (and, for `in`, a region with a <Region>)."""
    names = {o.name.lower() for o in objects}
    relation = next((r for r, name in rule.predicates.items() if name == atom[0]), None)
    if relation is None or len(atom) - 1 != RELATIONS[relation]:
        return False
    if relation == "in":
        return atom[1] in names and atom[2].upper() in rule.regions
    return all(a in names for a in atom[1:])


def atom_text(atom) -> str:
    return "(" + " ".join(atom).upper() + ")"


def _atom_line(text, atom) -> Optional[int]:
    """The line of the problem file where an atom is written (None when it is not found as such)."""
    pattern = r"\(\s*" + r"\s+".join(map(re.escape, atom)) + r"\s*\)"
    for m in re.finditer(pattern, text, re.IGNORECASE):
        start = text.rfind("\n", 0, m.start()) + 1
        if ";" not in text[start:m.start()]:   # not in a comment
            return text.count("\n", 0, m.start()) + 1
    return None


@dataclass
class Merged:
    added: List[Tuple[str, ...]]          # atoms the geometry adds to the problem's :init
    warnings: List[str]                   # one per given atom the geometry contradicts


def merge(rule: FactsRule, objects, initial: List[List[str]], problem_file, config_file) -> Merged:
    """The geometric facts merged with the problem's initial atoms (lower case word lists)."""
    computed = geometric_facts(rule, objects)
    given = {tuple(a) for a in initial}
    with open(problem_file, encoding="utf-8", errors="replace") as f:
        text = f.read()
    warnings = []
    for atom in (tuple(a) for a in initial):
        if decided(rule, objects, atom) and atom not in computed:
            line = _atom_line(text, atom)
            warnings.append(f"{problem_file}{':' + str(line) if line else ''}: {atom_text(atom)} is in :init, and the scene "
                            f"contradicts it (poses of {config_file}'s <Initial>, its <Facts>): "
                            + _what_holds(atom, computed))
    return Merged([c for c in computed if c not in given], warnings)


def _what_holds(atom, computed):
    about = [c for c in computed if c[0] == atom[0] and c[1:2] == atom[1:2]]
    return "the scene has " + ", ".join(map(atom_text, about)) if about else "the scene has no such fact"


def merged_problem(problem_file, added) -> str:
    """The problem's text with the added atoms written at the start of its :init."""
    with open(problem_file, encoding="utf-8") as f:
        text = f.read()
    for m in re.finditer(r"\(\s*:init\b", text, re.IGNORECASE):
        start = text.rfind("\n", 0, m.start()) + 1
        if ";" not in text[start:m.start()]:
            facts = "".join(f" {atom_text(a).lower()}" for a in added)
            note = "\n   ; added from the scene (flextamp <Facts>):" if added else ""
            return text[:m.end()] + (note + "\n  " + facts if added else "") + text[m.end():]
    raise ConfigError(f"{problem_file}: no (:init ...) to merge the scene's facts into")
