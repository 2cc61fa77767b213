"""The <Feedback> element of a TAMP configuration: geometric failures turned into PDDL facts.

    <Feedback>
      <Collision action="pick" fact="(obstructs ?obstacle ?object)"/>
      <Collision action="place" fact="(occupied ?region)"/>
    </Feedback>

A rule applies when a step of its action fails (every candidate, after backtracking) and some of
its candidates collided with an obstacle that is a PDDL object (an <Object> of <Initial>) other
than the step's own arguments. Its fact names the step's arguments by the roles of the action's
handler (?robot ?object ?region, ?region_from ?region_to) or by position (?1, ?2, ...), and
?obstacle the PDDL object hit (one fact per object hit). What a fact means is the domain's
business: the facts are asserted in the state the failure was met, and the planner asked again.
"""
import re
from dataclasses import dataclass
from typing import Dict, List

from flextamp.errors import ConfigError, StepFailure
from flextamp.pddl import ground_fact

VARIABLE = re.compile(r"\?[\w-]+")


@dataclass
class FeedbackRule:
    failure: str         # "collision"
    action: str          # PDDL action name, lower case
    fact: str            # "(obstructs ?obstacle ?object)"
    line: int

    def where(self, file):
        return f'{file}:{self.line}: <Collision action="{self.action}" fact="{self.fact}">'


def read_rules(feedback, file) -> List[FeedbackRule]:
    """The rules of a <Feedback> element (the schema has checked its shape)."""
    rules = []
    for e in feedback if feedback is not None else []:
        if isinstance(e.tag, str):
            rule = FeedbackRule(e.tag.lower(), e.get("action").lower(), e.get("fact").strip(), e.sourceline)
            try:
                ground_fact(rule.fact)
            except ValueError as err:
                raise ConfigError(f"{rule.where(file)}: {err}")
            rules.append(rule)
    return rules


def check_rules(rules, file, handlers, domain_actions: Dict[str, list], predicates: Dict[str, int]):
    """Each rule names an action of the domain, a predicate of the domain with its arity, and
    only variables its action gives."""
    for rule in rules:
        where = rule.where(file)
        if rule.action not in domain_actions:
            raise ConfigError(f"{where}: the domain has no action '{rule.action}' (it has: {', '.join(sorted(domain_actions))})")
        name, *arguments = ground_fact(rule.fact)
        if name not in predicates:
            raise ConfigError(f"{where}: the domain declares no predicate '{name}' (add it to :predicates)")
        if predicates[name] != len(arguments):
            raise ConfigError(f"{where}: '{name}' takes {predicates[name]} arguments in the domain, the fact gives {len(arguments)}")
        known = {"?obstacle"} | {f"?{r}" for r in getattr(handlers.get(rule.action), "roles", ())} \
            | {f"?{k + 1}" for k in range(len(domain_actions[rule.action]))}
        unknown = [v for v in VARIABLE.findall(rule.fact.lower()) if v not in known]
        if unknown:
            raise ConfigError(f"{where}: {unknown[0]} is not given by a {rule.action} step (known: {', '.join(sorted(known))})")


def learned_facts(rules, failure: StepFailure, roles, pddl_objects: Dict[str, str]) -> List[str]:
    """The facts (upper case, "(OBSTRUCTS GREENCAN REDCAN)") the rules draw from a failed step.
    roles: the step's argument of each role; pddl_objects: Kautham obstacle -> PDDL object."""
    words = failure.step.upper().split()
    action, arguments = words[0].lower(), words[1:]
    hit = list(dict.fromkeys(pddl_objects[a.obstacle] for a in failure.tried
                             if a.obstacle in pddl_objects and pddl_objects[a.obstacle] not in arguments))
    values = {f"?{r}": v for r, v in roles.items()} | {f"?{k + 1}": v for k, v in enumerate(arguments)}
    facts = []
    for rule in rules:
        if rule.action != action or not hit:
            continue
        for obstacle in hit if "?obstacle" in rule.fact.lower() else hit[:1]:
            fact = VARIABLE.sub(lambda m: (values | {"?obstacle": obstacle})[m.group(0).lower()], rule.fact)
            facts.append(fact.upper())
    return list(dict.fromkeys(facts))
