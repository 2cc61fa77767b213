"""Binding a plan step ('PICK TIAGO REDCAN COUNTERA') to its action element.

An element whose attribute names are exactly its handler's roles (Pick: robot object region,
Move: robot region_from region_to) is bound by name, as the original ROS 1 client does: the step's
arguments are matched to the roles through the PDDL action's parameters read from the domain, so
the order in which the attributes are written does not matter. Any other element is bound by its
attribute values in document order (the ROS 2 client's rule, for actions of any name).
"""
from typing import Dict, List, Sequence, Tuple

from flextamp.actions import ActionHandler
from flextamp.config import Action, Config
from flextamp.errors import ConfigError

# PDDL types and parameter names that say which role a parameter plays, besides the role's own
# name. PDDL's default type "object" says nothing (an untyped robot parameter has it).
ROLE_HINTS = {"robot": {"rob"}, "object": {"obstacle", "obj", "obs"}, "region": {"location", "loc"}}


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


def element_arguments(action: Action, roles: Sequence[str], parameters) -> List[str]:
    """The plan-step arguments an element stands for."""
    names = set(action.attributes)
    if roles and names < set(roles):
        missing = " ".join(r for r in roles if r not in names)
        raise ConfigError(f"<{action.tag}> lacks the attribute(s) {missing} (it binds by {' '.join(roles)})")
    if roles and names == set(roles):
        return [action.attributes[r] for r in role_order(roles, parameters, f"<{action.tag}>")]
    return list(action.attributes.values())


def bind(config: Config, step: str, handlers: Dict[str, type], domain_actions: Dict[str, list]) -> Tuple[Action, type]:
    """(action element, handler class) of a plan step; a configuration error when no element, or
    more than one, stands for it, or when its tag has no handler."""
    words = step.upper().split()
    kind, args = words[0].lower(), words[1:]
    handler = handlers.get(kind)
    if handler is None:
        raise ConfigError(f"{config.file}: the plan step '{step}' is a {kind.upper()}, and no action type '{kind}' is "
                          f"registered (known: {', '.join(sorted(handlers))}); see 'Action types' in the README")
    elements = [a for a in config.actions if a.kind == kind]
    parameters = domain_actions.get(kind, [])
    matches = []
    for a in elements:
        matches += [served for arguments, served in _variants(config, handler, a, parameters) if arguments == args]
    if len(matches) > 1:
        raise ConfigError(f"{config.file}: the plan step '{step}' is bound by more than one element, at lines "
                          f"{', '.join(str(a.line) for a in matches)}: keep one")
    if not matches:
        known = "; ".join(f"line {a.line}: {' '.join(element_arguments(a, handler.roles, parameters))}" for a in elements)
        raise ConfigError(f"{config.file}: no action element <{words[0].capitalize()}> with arguments {' '.join(args)} "
                          f"for the plan step '{step}'" + (f" (the <{elements[0].tag}> elements bind: {known})" if elements else ""))
    return matches[0], handler


def _variants(config, handler, action, parameters):
    """handler.variants of the element, its arguments read by its roles; errors at its line."""
    try:
        return handler.variants(action, element_arguments(action, handler.roles, parameters))
    except ConfigError as e:
        raise ConfigError(f"{config.file}:{action.line}: {e}")


def bound_steps(config: Config, handlers: Dict[str, type], domain_actions: Dict[str, list]) -> List[str]:
    """Every ground action ("PICK TIAGO REDCAN COUNTERA") some element binds: the only steps a plan
    may hold for the configuration to execute it. An element whose action type is not registered
    stands for its attribute values in document order, so that a plan using it is refused naming
    the missing type (not found unsolvable)."""
    steps = []
    for a in config.actions:
        handler = handlers.get(a.kind, ActionHandler)
        steps += [" ".join([a.kind.upper()] + arguments) for arguments, _ in _variants(config, handler, a, domain_actions.get(a.kind, []))]
    return list(dict.fromkeys(steps))


def unbound_tags(config: Config, handlers) -> List[Action]:
    """Action elements whose tag no handler serves (reported as warnings: the plan may not use them)."""
    return [a for a in config.actions if a.kind not in handlers]
