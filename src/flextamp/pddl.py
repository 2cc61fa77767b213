"""Just enough PDDL for binding: each action's parameters (name, type) in order, read from the
domain. The planner is the judge of the domain's syntax; what this reader cannot follow it skips.
Trees are walked without recursion: formulas nest as deep as the planner accepts (1000)."""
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


# Replanning, for any domain, by rewriting the domain and problem (no simulator of our own: the
# planner applies the actions). The executed prefix becomes a chain of parameterless copies of
# its ground actions, flextamp-prefix-0 .. n-1, each enabled by a fresh stage fact, and every
# action of the domain (and the goal) requires the last stage: a plan is the prefix, then the new
# steps. A fact learned after k prefix steps is an add effect of copy k-1 (in the initial state
# when k = 0), so the prefix's effects act on it as on any fact. The problem's objects become
# constants of the domain, for the copies to name them. (Excluded ground actions are the
# planner's: PlanPDDL's `exclude`.)
PREFIX_ACTION = "flextamp-prefix-"
_STAGE = "flextamp-stage-"


def predicates(path) -> Dict[str, int]:
    """Lower-cased predicate name -> number of arguments, from the domain's :predicates."""
    with open(path, errors="replace") as f:
        section = _section(parse(f.read()), ":predicates") or [":predicates"]
    return {p[0].lower(): sum(1 for t in p[1:] if t.startswith("?")) for p in section[1:] if isinstance(p, list) and p}


def parse(text):
    """PDDL text as nested lists of atoms (comments dropped); ValueError when unbalanced."""
    stack, tree = [], []
    for token in re.findall(r"\(|\)|[^\s()]+", re.sub(r";[^\n]*", "", text)):
        if token == "(":
            stack.append(tree)
            tree = []
        elif token == ")":
            if not stack:
                raise ValueError("unbalanced ')'")
            stack[-1].append(tree)
            tree = stack.pop()
        else:
            tree.append(token)
    if stack or len(tree) != 1:
        raise ValueError("unbalanced '(' or more than one definition")
    return tree[0]


def dump(tree):
    if isinstance(tree, str):
        return tree
    parts, stack = ["("], [iter(tree)]
    first = [True]              # per open list: nothing written in it yet
    while stack:
        item = next(stack[-1], None)
        if item is None:
            stack.pop()
            first.pop()
            parts.append(")")
            continue
        parts.append("" if first[-1] else " ")
        first[-1] = False
        if isinstance(item, str):
            parts.append(item)
        else:
            parts.append("(")
            stack.append(iter(item))
            first.append(True)
    return "".join(parts)


def ground_fact(text):
    """'(obstructs GREENCAN REDCAN)' -> ['obstructs', 'greencan', 'redcan']."""
    tree = parse(text)
    if not tree or not all(isinstance(t, str) for t in tree):
        raise ValueError(f"'{text}' is not an atom such as (occupied COUNTERB)")
    return [t.lower() for t in tree]


def _section(tree, keyword):
    return next((t for t in tree if isinstance(t, list) and t and isinstance(t[0], str) and t[0].lower() == keyword), None)


def _slots(action):
    """An (:action name :key value ...) as {':parameters': ..., ':precondition': ..., ...}."""
    return {action[i].lower(): action[i + 1] for i in range(2, len(action) - 1, 2)}


def _substitute(tree, mapping):
    """The formula with parameters replaced by objects; a quantifier's own variables are left."""
    if isinstance(tree, str):
        return mapping.get(tree.lower(), tree)
    result = []
    pending = [(tree, result, mapping)]    # (source list, its copy being filled, mapping in force)
    while pending:
        source, target, names = pending.pop()
        children = source
        if len(source) == 3 and isinstance(source[0], str) and source[0].lower() in ("forall", "exists"):
            bound = {t.lower() for t in source[1] if t.startswith("?")}
            target += [source[0], source[1]]
            children, names = source[2:], {k: v for k, v in names.items() if k not in bound}
        for t in children:
            if isinstance(t, str):
                target.append(names.get(t.lower(), t))
            else:
                target.append([])
                pending.append((t, target[-1], names))
    return result


def _conjunction(*parts):
    parts = [p for p in parts if p is not None]
    return parts[0] if len(parts) == 1 else ["and"] + parts


def replanning_task(domain_text, problem_text, prefix, facts):
    """(domain text, problem text) whose plans start with the prefix (ground steps, as the planner
    prints them); facts: (number of prefix steps after which it was learned, atom as ground_fact
    gives)."""
    domain, problem = parse(domain_text), parse(problem_text)
    actions = {t[1].lower(): t for t in domain if isinstance(t, list) and len(t) > 1 and str(t[0]).lower() == ":action"}
    originals = {name: _slots(action) for name, action in actions.items()}  # below, actions get new slots; none is changed
    n = len(prefix)
    stage = lambda k: [f"{_STAGE}{k}"]  # noqa: E731
    predicates = _section(domain, ":predicates")
    if predicates is None:
        predicates = [":predicates"]
        domain.insert(2, predicates)
    predicates += [stage(k) for k in range(n + 1)] if n else []
    for action in actions.values() if n else ():
        slots = _slots(action)
        precondition = _conjunction(stage(n), slots.get(":precondition") or None)
        if ":precondition" in slots:  # by position: comparing formulas would recurse through them
            action[next(i for i in range(2, len(action) - 1, 2) if action[i].lower() == ":precondition") + 1] = precondition
        else:
            action += [":precondition", precondition]
    learned = {}
    for k, fact in facts:
        learned.setdefault(k, []).append(fact)
    for k, step in enumerate(prefix):
        name, *arguments = step.lower().split()
        slots = originals[name]
        mapping = dict(zip([p.lower() for p in slots.get(":parameters", []) if p.startswith("?")], arguments))
        precondition = _substitute(slots.get(":precondition") or ["and"], mapping)
        effect = _substitute(slots.get(":effect") or ["and"], mapping)
        domain.append([":action", f"{PREFIX_ACTION}{k}", ":parameters", [],
                       ":precondition", _conjunction(stage(k), precondition),
                       ":effect", _conjunction(["not", stage(k)], stage(k + 1), effect, *learned.get(k + 1, []))])
    init, goal = _section(problem, ":init"), _section(problem, ":goal")
    if init is None or goal is None:
        raise ValueError("the problem has no :init or no :goal")
    objects = _section(problem, ":objects")
    if n and objects is not None:  # the copies name objects: constants of the domain
        problem.remove(objects)
        constants = _section(domain, ":constants")
        if constants is None:
            domain.insert(domain.index(predicates), [":constants"] + objects[1:])
        else:
            constants += objects[1:]
    init += ([stage(0)] if n else []) + learned.get(0, [])
    if n:
        goal[1:] = [_conjunction(stage(n), *goal[1:])]
    return dump(domain), dump(problem)


def without_prefix(plan, n):
    """The new steps of a plan for replanning_task: after its n prefix copies, checked."""
    expected = [f"{PREFIX_ACTION}{k}".upper() for k in range(n)]
    if [s.upper() for s in plan[:n]] != expected:
        raise ValueError(f"the plan does not start with the executed prefix ({', '.join(plan[:n]) or 'nothing'})")
    return plan[n:]
