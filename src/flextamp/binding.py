"""Binding a plan step ('PICK TIAGO REDCAN COUNTERA') to its action element.

An element whose attribute names are its handler's roles, or some of them (Pick: robot object
region, Move: robot region_from region_to), is bound by name, as the original ROS 1 client does:
the step's arguments are matched to the roles through the PDDL action's parameters read from the
domain, so the order in which the attributes are written does not matter. A role left out, or
given a PDDL variable (object="?obj"; one variable written twice asks for one argument twice),
stands for any argument: one element serves many ground actions, and a step takes the element
that fixes most of its arguments (a tie among those is a configuration error naming the lines).
Any other element is bound by its attribute values in document order (the ROS 2 client's rule,
for actions of any name; a variable there stands for any argument too).
"""
import dataclasses
import itertools
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

from flextamp.actions import ActionHandler
from flextamp.config import Action, Config
from flextamp.errors import ConfigError

# PDDL types and parameter names that say which role a parameter plays, besides the role's own
# name. PDDL's default type "object" says nothing (an untyped robot parameter has it).
ROLE_HINTS = {"robot": {"rob"}, "object": {"obstacle", "obj", "obs"}, "region": {"location", "loc"}}

# One argument of an element's pattern: a value (upper case), a variable ("?OBJ") or None (a role
# left out): the last two match any argument.
Pattern = List[Optional[str]]


def _hints(role):
    family = role.split("_")[0]  # region_from, region_to -> region
    return ROLE_HINTS.get(family, set()) | {family}


def role_order(roles: Sequence[str], parameters: List[Tuple[str, str]], where: str) -> List[str]:
    """The roles in the PDDL action's parameter order. Each parameter is given the role its type
    (else its name) says; roles of one family (region_from, region_to) take their parameters in
    order. When types and names do not tell every role apart, the roles are taken as listed."""
    if not parameters:
        return list(roles)
    if len(parameters) != len(roles):
        raise ConfigError(f"{where}: the PDDL action has {len(parameters)} parameters "
                          f"({' '.join('?' + n for n, _ in parameters)}), the element binds {len(roles)} ({' '.join(roles)})")
    free = list(roles)
    order = []
    for name, kind in parameters:
        role = next((r for r in free if kind != "object" and kind in _hints(r)), None)
        role = role or next((r for r in free if name in _hints(r)), None)
        if role is None:
            return list(roles)
        free.remove(role)
        order.append(role)
    return order


def fixed(value: Optional[str]) -> bool:
    """Whether a pattern argument names one argument (not a variable, not left out)."""
    return value is not None and not value.startswith("?")


def element_arguments(action: Action, roles: Sequence[str], parameters) -> Pattern:
    """The plan-step arguments an element stands for, in the step's order (see Pattern)."""
    names = set(action.attributes)
    if roles and names <= set(roles):
        return [action.attributes.get(r) for r in role_order(roles, parameters, f"<{action.tag}>")]
    return list(action.attributes.values())


def matches(pattern: Pattern, arguments: Sequence[str]) -> bool:
    """Whether a step's arguments fit the pattern: its values equal, each variable one argument."""
    if len(pattern) != len(arguments):
        return False
    values = {}
    for p, a in zip(pattern, arguments):
        if fixed(p) and p != a or p is not None and not fixed(p) and values.setdefault(p, a) != a:
            return False
    return True


def specificity(pattern: Pattern) -> int:
    """How many arguments an element fixes: of the elements matching a step, the highest binds it."""
    return sum(map(fixed, pattern))


def bind(config: Config, step: str, handlers: Dict[str, type], domain_actions: Dict[str, list]) -> Tuple[Action, type]:
    """(action element, handler class) of a plan step; a configuration error when no element, or
    more than one of the most specific, stands for it, or when its tag has no handler. An element
    standing for any object is given that object's Kautham obstacle (<Obj>) from <Initial>."""
    words = step.upper().split()
    kind, args = words[0].lower(), words[1:]
    handler = handlers.get(kind)
    if handler is None:
        raise ConfigError(f"{config.file}: the plan step '{step}' is a {kind.upper()}, and no action type '{kind}' is "
                          f"registered (known: {', '.join(sorted(handlers))}); see 'Action types' in the README")
    elements = [a for a in config.actions if a.kind == kind]
    parameters = domain_actions.get(kind, [])
    found = {}   # element line -> (pattern, element as it serves the step): its first variant that fits
    for a in elements:
        for pattern, served in _variants(config, handler, a, parameters):
            if matches(pattern, args):
                found.setdefault(a.line, (pattern, served))
    if not found:
        known = "; ".join(f"line {a.line}: {_shown(element_arguments(a, handler.roles, parameters))}" for a in elements)
        raise ConfigError(f"{config.file}: no action element <{words[0].capitalize()}> with arguments {' '.join(args)} "
                          f"for the plan step '{step}'" + (f" (the <{elements[0].tag}> elements bind: {known})" if elements else ""))
    best = max(specificity(p) for p, _ in found.values())
    winners = [(p, served) for p, served in found.values() if specificity(p) == best]
    if len(winners) > 1:
        raise ConfigError(f"{config.file}: the plan step '{step}' is bound by more than one element, at lines "
                          f"{', '.join(str(served.line) for _, served in winners)}" + (
                              ": keep one" if best == len(args) else
                              f", each fixing {best} of its {len(args)} arguments: fix one more in one of them, or keep one"))
    pattern, served = winners[0]
    return _with_object(config, step, handler, served, pattern, parameters), handler


def _with_object(config, step, handler, action, pattern, parameters):
    """The element with the roles it leaves open recorded and, when the object is one of them,
    <Obj> the Kautham obstacle <Initial> binds the step's object to."""
    if not handler.roles or not set(action.attributes) <= set(handler.roles):
        return action
    order = role_order(handler.roles, parameters, f"<{action.tag}>")
    open_roles = tuple(r for r, p in zip(order, pattern) if not fixed(p))
    if "object" not in open_roles:
        return dataclasses.replace(action, open_roles=open_roles) if open_roles else action
    where = action.where(config.file)
    if action.obj is not None:
        raise ConfigError(f"{config.file}:{action.lines['Obj']}: <Obj> of {where}: the element stands for any object, "
                          "so <Obj> cannot name one: leave it out (the object's kthname in <Initial> is used)")
    name = step.upper().split()[1 + order.index("object")]
    state = next((o for o in config.objects if o.name.upper() == name), None)
    if state is None:
        raise ConfigError(f"{where} stands for any object, and the plan step '{step}' names {name}, which has no "
                          f"<Object name=\"{name}\" kthname=\"...\"> in <Initial>: that is where its Kautham obstacle is read")
    return dataclasses.replace(action, obj=state.kautham, open_roles=open_roles)


def _shown(pattern: Pattern) -> str:
    return " ".join("*" if p is None else p for p in pattern)


def _variants(config, handler, action, parameters):
    """handler.variants of the element, its pattern read by its roles; errors at its line. A role
    whose data the element holds for one value (handler.fixed_for) must name that value."""
    try:
        if set(action.attributes) <= set(handler.roles):
            for role, why in handler.fixed_for(action).items():
                if not fixed(action.attributes.get(role)):
                    raise ConfigError(f"<{action.tag}> leaves {role} open, and {why}: give {role}=\"...\"")
        return handler.variants(action, element_arguments(action, handler.roles, parameters))
    except ConfigError as e:
        raise ConfigError(f"{config.file}:{action.line}: {e}")


def ground(pattern: Pattern, names: Iterable[str]) -> List[List[str]]:
    """The arguments a pattern stands for when its open arguments range over names."""
    names = list(dict.fromkeys(names))
    variables = list(dict.fromkeys(p for p in pattern if not fixed(p) and p is not None))
    left_out = [k for k, p in enumerate(pattern) if p is None]
    grounded = []
    for values in itertools.product(names, repeat=len(variables) + len(left_out)):
        given = dict(zip(variables, values))
        rest = dict(zip(left_out, values[len(variables):]))
        grounded.append([rest[k] if p is None else given.get(p, p) for k, p in enumerate(pattern)])
    return grounded


def bound_steps(config: Config, handlers: Dict[str, type], domain_actions: Dict[str, list],
                names: Iterable[str] = ()) -> List[str]:
    """Every ground action ("PICK TIAGO REDCAN COUNTERA") some element binds: the only steps a plan
    may hold for the configuration to execute it. An element's open arguments range over names
    (the PDDL names the problem and the configuration use: a superset of the ones that can fit,
    which is all the task planner needs). An element whose action type is not registered
    stands for its attribute values in document order, so that a plan using it is refused naming
    the missing type (not found unsolvable)."""
    names = [n.upper() for n in names] + [v for a in config.actions for v in a.attributes.values() if fixed(v)]
    steps = []
    for a in config.actions:
        handler = handlers.get(a.kind, ActionHandler)
        for pattern, _ in _variants(config, handler, a, domain_actions.get(a.kind, [])):
            steps += [" ".join([a.kind.upper()] + arguments) for arguments in ground(pattern, names)]
    return list(dict.fromkeys(steps))


def unbound_tags(config: Config, handlers) -> List[Action]:
    """Action elements whose tag no handler serves (reported as warnings: the plan may not use them)."""
    return [a for a in config.actions if a.kind not in handlers]
