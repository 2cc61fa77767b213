"""The TAMP configuration file: parsed, validated against the shipped schema, files resolved.

Both the paper's tag names and the variants of published configurations are read:
Graspconf / Graspcontrols, Move's two Conf elements / InitControls + GoalControls, Move's two
`region` attributes / region_from + region_to.
"""
import dataclasses
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from lxml import etree

SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tamp_config.rng")


class ConfigError(Exception):
    """A configuration problem, naming the file and line."""


@dataclass
class ObjectState:
    name: str            # PDDL name
    kautham_name: str    # obstacle name in the Kautham problem
    pose: List[float]    # x y z ax ay az angle


@dataclass
class RobotState:
    name: str
    control_file: str
    controls: List[float]


@dataclass
class Action:
    """One action element: its tag (PDDL action name), arguments, and geometry."""
    kind: str                          # lower-cased tag: pick, place, move, ...
    arguments: List[str]               # attribute values in document (= PDDL parameter) order, upper case
    line: int
    obj: Optional[str] = None          # Kautham obstacle name
    robot: int = 0
    link: Optional[int] = None
    control_file: str = ""
    region_controls: Optional[List[float]] = None
    grasps: List[List[float]] = field(default_factory=list)          # Graspconf / placement configurations
    grasp_names: List[str] = field(default_factory=list)
    pose: Optional[List[float]] = None                               # x y z qx qy qz qw
    grasp_transforms: List[List[float]] = field(default_factory=list)
    pose_region: Optional[List[float]] = None                        # xmin xmax ymin ymax z qx qy qz qw
    confs: List[List[float]] = field(default_factory=list)           # Move: from, to


@dataclass
class Config:
    file: str
    domain: str
    problem: str
    kautham: str
    directory: str
    objects: List[ObjectState]
    robots: List[RobotState]
    actions: List[Action]

    def object_named(self, pddl_name: str) -> Optional[ObjectState]:
        for o in self.objects:
            if o.name.upper() == pddl_name.upper():
                return o
        return None


def _numbers(element, file, expected=None):
    text = (element.text or "").split()
    try:
        values = [float(x) for x in text]
    except ValueError:
        raise ConfigError(f"{file}:{element.sourceline}: <{element.tag}> holds '{element.text.strip()}': expected numbers")
    if expected is not None and len(values) != expected:
        raise ConfigError(f"{file}:{element.sourceline}: <{element.tag}> needs {expected} numbers, has {len(values)}")
    return values


def _action(element, file) -> Action:
    a = Action(kind=element.tag.lower(), arguments=[v.upper() for v in element.attrib.values()], line=element.sourceline)
    for child in element:
        tag = child.tag
        if tag == "Obj":
            a.obj = (child.text or "").strip()
        elif tag == "Rob":
            a.robot = int(_numbers(child, file, 1)[0])
        elif tag == "Link":
            a.link = int(_numbers(child, file, 1)[0])
        elif tag == "Cont":
            a.control_file = (child.text or "").strip()
        elif tag == "Regioncontrols":
            a.region_controls = _numbers(child, file)
        elif tag in ("Graspconf", "Graspcontrols"):
            a.grasps.append(_numbers(child, file))
            a.grasp_names.append(child.get("grasp", f"grasp{len(a.grasps)}"))
        elif tag == "Pose":
            a.pose = _numbers(child, file, 7)
        elif tag == "Grasptransf":
            a.grasp_transforms.append(_numbers(child, file, 7))
        elif tag == "Poseregion":
            a.pose_region = _numbers(child, file, 9)
        elif tag in ("Conf", "InitControls", "GoalControls"):
            a.confs.append(_numbers(child, file))
    return a


def read_config(path: str) -> Config:
    if not os.path.isfile(path):
        raise ConfigError(f"{path}: no such configuration file")
    try:
        doc = etree.parse(path)
    except etree.XMLSyntaxError as e:
        raise ConfigError(f"{path}:{e.lineno}: malformed XML: {e.msg}")
    schema = etree.RelaxNG(etree.parse(SCHEMA))
    if not schema.validate(doc):
        err = schema.error_log.last_error
        raise ConfigError(f"{path}:{err.line}: {err.message}")
    root = doc.getroot()
    files = root.find("Problemfiles")
    base = os.path.dirname(os.path.abspath(path))
    directory = files.find("directory")
    if directory is not None:
        base = os.path.join(base, directory.get("name"))

    def resolve(tag):
        element = files.find(tag)
        name = os.path.join(base, element.get("name"))
        if not os.path.isfile(name):
            raise ConfigError(f"{path}:{element.sourceline}: <{tag}> names '{element.get('name')}', not found in {base}")
        return name

    objects, robots = [], []
    initial = root.find("States/Initial")
    if initial is not None:
        for e in initial:
            if e.tag == "Object":
                objects.append(ObjectState(e.get("name"), e.get("kthname", e.get("name")), _numbers(e, path, 7)))
            else:
                robots.append(RobotState(e.get("name"), e.get("controlfile"), _numbers(e, path)))
    actions = [_action(e, path) for e in root.find("Actions")]
    return Config(path, resolve("pddldomain"), resolve("pddlproblem"), resolve("kautham"), base, objects, robots, actions)


def bind(config: Config, step: str) -> Action:
    """The action element of a plan step such as 'PICK TIAGO REDCAN COUNTERA'; a Move defined only
    the other way round serves reversed (its confs swapped)."""
    words = step.upper().split()
    name, args = words[0].lower(), words[1:]
    for a in config.actions:
        if a.kind == name and a.arguments == args:
            return a
    if name == "move" and len(args) == 3:
        for a in config.actions:
            if a.kind == "move" and a.arguments == [args[0], args[2], args[1]] and len(a.confs) == 2:
                return dataclasses.replace(a, confs=[a.confs[1], a.confs[0]], arguments=args)
    raise ConfigError(f"{config.file}: no action element <{words[0].capitalize()}> with arguments {' '.join(args)} "
                      f"for the plan step '{step}'")
