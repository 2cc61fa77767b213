"""The TAMP configuration file: parsed, validated against the shipped schema, files resolved.

The paper's tag names and every variant of the published configurations are read: graspit and
rviz entries, comments anywhere, a `directory` given the original client's way, kthname or
kthindex, <Obj> as a name or an index, Graspconf / Graspcontrols, two Conf / InitControls +
GoalControls, and Poseregions longer than nine numbers.
"""
import copy
import math
import os
import re
import stat
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple, Union

from lxml import etree

from flextamp.errors import ConfigError
from flextamp.feedback import FeedbackRule, read_rules
from flextamp.poses import quaternion_from_axis_angle
from flextamp.scene_facts import FactsRule, read_facts

SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tamp_config.rng")
PROBLEM_FILES = ("pddldomain", "pddlproblem", "kautham")
FLOAT32_MAX = 3.4028234663852886e38
WORLD_FRAME = "world"   # the frame kautham_node publishes the scene and the robots' base tf in (scene_publisher.cpp)
# No DTD is loaded and no entity resolved, from files or the network: an entity naming
# file:///etc/passwd would otherwise be quoted back in an error or sent to a server.
PARSER = etree.XMLParser(resolve_entities=False, load_dtd=False, no_network=True)


@dataclass
class ObjectState:
    name: str                      # PDDL name
    kautham: str                   # Kautham obstacle: its name, or its index in the problem (kthindex) as written
    pose: Optional[List[float]]    # x y z ax ay az angle; None: from tf (frame) at start, flextamp.perception
    line: int
    frame: Optional[str] = None    # the object's tf frame (frame="..."), as object-detection nodes publish it


@dataclass
class RobotState:
    name: str
    control_file: str
    controls: List[float]
    line: int


@dataclass
class Action:
    """One action element: its tag (PDDL action name), attributes (PDDL arguments), and geometry."""
    tag: str                                   # as written: Pick, Place, Move, Serve, ...
    attributes: Dict[str, str]                 # name -> value (upper case), in document order
    line: int
    obj: Optional[str] = None                  # Kautham obstacle name, or its index as written
    robot: int = 0
    link: Union[int, str, None] = None          # an index, or a link name until the server gives its index
    control_file: str = ""
    region_controls: Optional[List[float]] = None
    grasps: List[Tuple[str, List[float]]] = field(default_factory=list)            # (name, controls)
    pose: Optional[List[float]] = None             # world x y z qx qy qz qw (written x y z ax ay az angle)
    grasp_transforms: List[Tuple[str, List[float]]] = field(default_factory=list)  # (name, x y z qx qy qz qw)
    pose_region: Optional[List[float]] = None      # world xmin xmax ymin ymax z qx qy qz qw (written ... z ax ay az angle)
    confs: List[List[float]] = field(default_factory=list)                          # Move: from, to
    gripper: Optional[Tuple[float, float, float, List[float]]] = None   # <Gripper>: opening depth width, its frame in the link's (flextamp.grasps)
    support: Optional[Dict[str, str]] = None       # <Support>: what a Place puts the object on (flextamp.placements)
    lines: Dict[str, int] = field(default_factory=dict)   # child tag -> the line of its first element
    open_roles: Tuple[str, ...] = ()   # roles left out or variables, as bound to a step (flextamp.binding)

    @property
    def kind(self):
        return self.tag.lower()

    def where(self, file):
        attributes = " ".join(f'{k}="{v}"' for k, v in self.attributes.items())
        return f"{file}:{self.line}: <{self.tag}{' ' if attributes else ''}{attributes}>"


@dataclass
class Config:
    file: str
    domain: str
    problem: str
    kautham: str
    directory: str
    graspit: str                 # "" when none is named
    objects: List[ObjectState]
    robots: List[RobotState]
    actions: List[Action]
    world_frame: str = WORLD_FRAME   # <Initial world_frame=".."> : the tf frame of the Kautham problem's world
    warnings: List[str] = field(default_factory=list)
    feedback: List[FeedbackRule] = field(default_factory=list)   # <Feedback>: failures -> facts
    facts: Optional[FactsRule] = None                             # <Facts>: initial facts from the scene
    dirs: List[str] = field(default_factory=list)   # --dir: where the problem's files are searched first (absolute)


def not_regular(path) -> Optional[str]:
    """What path is when it exists but is not a regular file ("a directory", "a FIFO", ...)."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return None
    kinds = [(stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
             (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket")]
    return next((name for test, name in kinds if test(mode)), None if stat.S_ISREG(mode) else "not a regular file")


def _refuse_entities(path):
    """A ConfigError when the file declares entities, at the first declaration's line."""
    with open(path, "rb") as f:
        text = f.read()
    at = text.find(b"<!ENTITY")
    if at >= 0:
        line = text.count(b"\n", 0, at) + 1
        raise ConfigError(f"{path}:{line}: declares an entity (<!ENTITY ...>): entities and "
                          "DTDs are not read (they could name other files or expand without end); write the text out")


def parse_xml(path):
    """The lxml document of a user's XML file; entity declarations are refused, naming their line,
    and malformed XML names the line."""
    try:
        doc = etree.parse(path, PARSER)
    except etree.XMLSyntaxError as e:
        _refuse_entities(path)  # libxml2 names an entity's effect ("entity reference loop"), not its cause
        raise ConfigError(f"{path}:{e.lineno}: malformed XML: {e.msg}")
    if doc.docinfo.internalDTD is not None:
        _refuse_entities(path)
    return doc


def excerpt(text, limit=40):
    """A short, printable quotation of what a user wrote, for error messages."""
    shown = "".join(c if c.isprintable() else "?" for c in text[:limit])
    return shown + ("..." if len(text) > limit else "")


def elements(parent):
    """The child elements, without the comments and processing instructions lxml also yields."""
    return [e for e in parent if isinstance(e.tag, str)]


def _numbers(element, file, expected=None):
    text = (element.text or "").strip()
    try:
        values = [float(x) for x in text.split()]
        if not all(math.isfinite(v) and abs(v) <= FLOAT32_MAX for v in values):  # the requests carry float32
            raise ValueError
    except ValueError:
        raise ConfigError(f"{file}:{element.sourceline}: <{element.tag}> holds '{excerpt(text)}': expected finite numbers (at most 3.4e38 in size)")
    if expected is not None and len(values) != expected:
        raise ConfigError(f"{file}:{element.sourceline}: <{element.tag}> needs {expected} numbers, has {len(values)}")
    return values


def _index(element, file):
    """A robot or link index (the schema has checked it is a non-negative integer)."""
    value = int(element.text)
    if value >= 2 ** 31:
        raise ConfigError(f"{file}:{element.sourceline}: <{element.tag}> {excerpt(element.text.strip())}: "
                          "expected an index below 2^31")
    return value


def _quaternion(element, file, axis_angle, what=None):
    """The quaternion x y z w of an element's axis-angle; a zero axis is refused with the line,
    here rather than by the server mid-run."""
    try:
        return list(quaternion_from_axis_angle(*axis_angle))
    except ValueError as error:
        raise ConfigError(f"{file}:{element.sourceline}: {what or '<' + element.tag + '>'}: {error}") from None


def _frame(element, attribute, file):
    """A tf frame id an attribute names (None when absent): tf2 refuses an empty id and one that
    begins with '/', and an id with blanks is a typo, so these are refused here with the line."""
    value = element.get(attribute)
    if value is None:
        return None
    what = f'{file}:{element.sourceline}: <{element.tag}{_name_attribute(element)}> {attribute}="{excerpt(value)}"'
    if not value or any(c.isspace() or not c.isprintable() for c in value):
        raise ConfigError(f"{what}: expected a tf frame id (no blanks), such as redcan_detected")
    if value.startswith("/"):
        raise ConfigError(f"{what}: tf2 frame ids do not begin with '/': write {value.lstrip('/') or 'a name'}")
    return value


def _name_attribute(element):
    return f' name="{element.get("name")}"' if element.get("name") is not None else ""


def _object(e, file) -> ObjectState:
    """An <Initial> object: its pose as written, or frame="..." alone (the pose from tf at start)."""
    kautham = e.get("kthname") or e.get("kthindex") or e.get("name")
    frame = _frame(e, "frame", file)
    if frame is not None and not (e.text or "").strip():
        return ObjectState(e.get("name"), kautham, None, e.sourceline, frame)
    if not (e.text or "").strip():
        raise ConfigError(f'{file}:{e.sourceline}: <Object name="{e.get("name")}"> needs 7 numbers (x y z ax ay az angle), '
                          'or frame="..." to take its pose from tf')
    pose = _numbers(e, file, 7)
    _quaternion(e, file, pose[3:], f'<Object name="{e.get("name")}">')
    return ObjectState(e.get("name"), kautham, pose, e.sourceline, frame)


def _pose(element, file):
    """A world pose written x y z ax ay az angle, as <Initial>'s objects (the published files copy
    them: `1 0 0 0` is no rotation), as x y z qx qy qz qw."""
    values = _numbers(element, file, 7)
    return values[:3] + _quaternion(element, file, values[3:])


def _pose_region(element, file, warnings):
    values = _numbers(element, file)
    if len(values) < 9:
        raise ConfigError(f"{file}:{element.sourceline}: <Poseregion> needs 9 numbers "
                          f"(xmin xmax ymin ymax z ax ay az angle), has {len(values)}")
    if len(values) > 9:  # the original client reads the first nine; a published file gives 14
        warnings.append(f"{file}:{element.sourceline}: <Poseregion> has {len(values)} numbers: "
                        "the first nine are used (xmin xmax ymin ymax z ax ay az angle)")
    return values[:5] + _quaternion(element, file, values[5:9])


def _gripper(element, file):
    """<Gripper opening= depth= width=>x y z qx qy qz qw</Gripper>: sizes in metres above 0, the
    grasp frame in the link's frame."""
    sizes = []
    for name in ("opening", "depth", "width"):
        try:
            value = float(element.get(name))
            if not (math.isfinite(value) and value > 0):
                raise ValueError
        except ValueError:
            raise ConfigError(f"{file}:{element.sourceline}: <Gripper {name}=\"{excerpt(element.get(name))}\">: "
                              "expected a length in metres above 0") from None
        sizes.append(value)
    pose = _numbers(element, file, 7)
    if not any(pose[3:]):
        raise ConfigError(f"{file}:{element.sourceline}: <Gripper>: the quaternion qx qy qz qw is zero")
    return sizes[0], sizes[1], sizes[2], pose


def _action(element, file, warnings) -> Action:
    a = Action(element.tag, {k: v.upper() for k, v in element.attrib.items()}, element.sourceline)
    move_slots = {}
    for child in elements(element):
        tag = child.tag
        a.lines.setdefault(tag, child.sourceline)
        if tag == "Obj":
            a.obj = (child.text or "").strip()
        elif tag == "Rob":
            a.robot = _index(child, file)
        elif tag == "Link":  # an index, or a link name the motion server resolves (Pick.validate)
            a.link = _index(child, file) if child.text.strip().isdigit() else child.text.strip()
        elif tag == "Cont":
            a.control_file = (child.text or "").strip()
        elif tag == "Regioncontrols":
            a.region_controls = _numbers(child, file)
        elif tag in ("Graspconf", "Graspcontrols"):
            a.grasps.append((child.get("grasp", f"grasp {len(a.grasps) + 1}"), _numbers(child, file)))
        elif tag == "Pose":
            a.pose = _pose(child, file)
        elif tag == "Grasptransf":
            a.grasp_transforms.append((child.get("grasp", f"transform {len(a.grasp_transforms) + 1}"), _numbers(child, file, 7)))
        elif tag == "Poseregion":
            a.pose_region = _pose_region(child, file, warnings)
        elif tag == "Conf":
            a.confs.append(_numbers(child, file))
        elif tag == "Gripper":
            a.gripper = _gripper(child, file)
        elif tag == "Support":
            a.support = dict(child.attrib)
        elif tag in ("InitControls", "GoalControls"):
            move_slots[tag] = _numbers(child, file)
    if move_slots:
        if a.confs or len(move_slots) != 2:
            raise ConfigError(f"{a.where(file)}: give two <Conf> or one <InitControls> and one <GoalControls>")
        a.confs = [move_slots["InitControls"], move_slots["GoalControls"]]
    return a


RNG = "{http://relaxng.org/ns/structure/1.0}"


def _element_names(node):
    """Names an RNG <element> gives, or "*" for any name."""
    if node.get("name"):
        return [node.get("name")]
    choice = node.find(f"{RNG}choice")
    return [n.text for n in choice.iter(f"{RNG}name")] if choice is not None else ["*"]


def schema_children(schema_doc):
    """Element name -> the names of the elements it may hold, read from the schema."""
    defines = {d.get("name"): d for d in schema_doc.iter(f"{RNG}define")}

    def children(node):
        for c in node:
            if c.tag == f"{RNG}element":
                yield from _element_names(c)
            elif c.tag == f"{RNG}ref":
                yield from children(defines[c.get("name")])
            elif isinstance(c.tag, str):
                yield from children(c)
    return {name: list(dict.fromkeys(children(e))) for e in schema_doc.iter(f"{RNG}element") for name in _element_names(e)}


def schema_attributes(schema_doc, tag):
    """(every attribute, the required ones) an element named `tag` takes, read from the schema;
    required: not under an optional, a choice or a repetition."""
    every, required = [], []
    for e in schema_doc.iter(f"{RNG}element"):
        if e.get("name") != tag:
            continue
        for a in e.iter(f"{RNG}attribute"):
            every.append(a.get("name"))
            ancestors = []
            node = a.getparent()
            while node is not e:
                ancestors.append(etree.QName(node).localname)
                node = node.getparent()
            if not {"optional", "choice", "zeroOrMore", "oneOrMore"} & set(ancestors):
                required.append(a.get("name"))
    return list(dict.fromkeys(every)), list(dict.fromkeys(required))


def _part_errors(doc, schema_doc, errors):
    """libxml2 reports what is wrong inside a child of an <interleave> (a mistyped attribute of an
    <Object>) only as "Extra element States in interleave", at line 0: that child, validated alone
    against its define, gives the error itself, with its line."""
    while errors[0].type_name == "RELAXNG_ERR_INTEREXTRA":
        name = re.match(r"Extra element (\S+) in interleave", errors[0].message)
        element = doc.getroot().find(f".//{name.group(1)}") if name else None
        define = next((d for d in schema_doc.iter(f"{RNG}define") if name and any(
            e.get("name") == name.group(1) for e in d.iterfind(f"{RNG}element"))), None)
        if element is None or define is None:
            break
        grammar = copy.deepcopy(schema_doc.getroot())
        start = grammar.find(f"{RNG}start")
        start.clear()
        etree.SubElement(start, f"{RNG}ref", name=define.get("name"))
        part = etree.RelaxNG(etree.ElementTree(grammar))
        doc = etree.ElementTree(copy.deepcopy(element))   # copies keep their source lines
        if part.validate(doc):
            break
        errors = list(part.error_log)
    return errors


def _schema_error(path, doc, schema, schema_doc):
    """The first (most specific) error, with what was expected there."""
    errors = _part_errors(doc, schema_doc, list(schema.error_log))
    err = errors[0]
    if err.type_name == "RELAXNG_ERR_TYPEVAL":  # the element comes in a later entry
        element = next((e.message.split()[1] for e in errors if e.type_name == "RELAXNG_ERR_CONTENTVALID"), "?")
        return ConfigError(f"{path}:{err.line}: <{element}>: {err.message} (expected an index: 0, 1, ...)")
    words = err.message.split()
    if err.message.endswith("failed to validate attributes"):   # libxml2 names neither the attribute nor what is missing
        tag = words[1]
        element = next((e for e in doc.iter(tag) if e.sourceline == err.line), None)
        every, required = schema_attributes(schema_doc, tag)
        missing = [a for a in required if element is None or element.get(a) is None]
        given = ", ".join(element.attrib) if element is not None and element.attrib else "none"
        what = f"missing attribute {', '.join(missing)}" if missing else f"its attributes ({given}) do not fit"
        return ConfigError(f"{path}:{err.line}: <{tag}>: {what} (it takes {', '.join(every)}"
                           f"{'; required: ' + ', '.join(required) if required else ''})")
    if err.line == 0 and err.message.startswith("Extra element ") and err.message.endswith(" in interleave"):
        tag = words[2]   # libxml2 gives no line: the repeated element's own
        second = next((e for e in doc.iter(tag) if any(s.tag == tag for s in e.itersiblings(preceding=True))), None)
        if second is not None:
            return ConfigError(f"{path}:{second.sourceline}: a second <{tag}> in <{second.getparent().tag}>: it takes one")
    if err.message.startswith("Invalid attribute ") and len(words) == 6:
        every, _ = schema_attributes(schema_doc, words[5])
        if every:
            what = f"no attribute {words[2]}" if words[2] not in every else f"attribute {words[2]} does not go with the others given"
            return ConfigError(f"{path}:{err.line}: <{words[5]}>: {what} (it takes {', '.join(every)})")
    parent = words[1] if err.message.startswith("Element ") else None
    children = schema_children(schema_doc)
    allowed = (children.get(parent) or children.get("*")) if parent else None  # "*": an action element
    expected = f"expected in <{parent}>: {', '.join(allowed)}" if allowed else f"see {SCHEMA}"
    return ConfigError(f"{path}:{err.line}: {err.message} ({expected})")


def _directory_candidates(config_dir, name):
    """Where a <directory> may be, in order. The original client joins the name, as a string, to
    its package's root, so '/demos/x/' means 'demos/x/ inside some tree': tried relative to the
    configuration's folder and to each folder above it, as written, then inside ROS packages."""
    relative = name.lstrip("/")
    above, folder = [], config_dir
    while True:
        above.append(os.path.normpath(os.path.join(folder, relative)))
        parent = os.path.dirname(folder)
        if parent == folder:
            break
        folder = parent
    candidates = above + ([name] if os.path.isabs(name) else [])
    for root in filter(None, os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep)):
        candidates.append(os.path.join(root, relative))
        if os.path.isdir(root):
            candidates += [os.path.join(root, p, relative) for p in sorted(os.listdir(root))
                           if os.path.isfile(os.path.join(root, p, "package.xml"))]
    return list(dict.fromkeys(candidates))


def _resolve_files(path, files):
    """(base folder, {tag: file}) for the three problem files: the first candidate base folder
    holding all three. Else the folder holding most of them names the first missing one, or,
    when none holds any, every place tried is listed."""
    config_dir = os.path.dirname(os.path.abspath(path))
    directory = files.find("directory")
    bases = _directory_candidates(config_dir, directory.get("name")) if directory is not None else [config_dir]
    named = {tag: files.find(tag) for tag in PROBLEM_FILES}
    held = []
    for base in bases:
        found = {tag: os.path.join(base, e.get("name")) for tag, e in named.items()}
        if all(os.path.isfile(f) for f in found.values()):
            return base, found
        held.append((sum(os.path.isfile(f) for f in found.values()), base, found))
    count, base, found = max(held, key=lambda h: h[0])  # the first of the best
    if count or len(bases) == 1:
        tag, e = next((t, e) for t, e in named.items() if not os.path.isfile(found[t]))
        what = not_regular(found[tag])
        raise ConfigError(f"{path}:{e.sourceline}: <{tag}> names '{e.get('name')}', "
                          + (f"which is {what}" if what else f"not found in {base}"))
    names = ", ".join(e.get("name") for e in named.values())
    raise ConfigError(f"{path}:{directory.sourceline}: <directory name=\"{directory.get('name')}\">: no folder holds "
                      f"{names}; tried:\n" + "\n".join(f"  {b}" for b in bases))


def control_file(base, name, dirs=()):
    """A control file found in the configuration's folder (the original client's base), else in
    the --dir folders, else the name as written, for the motion server to find as it finds the
    problem's files (the --dir folders, then beside its problem)."""
    if not name:
        return name
    return next((f for f in (os.path.join(d, name) for d in (base, *dirs)) if os.path.isfile(f)), name)


def parse_user_file(path, kind):
    """parse_xml of a `kind` file ("configuration", "task"), refused when path is no regular file."""
    what = not_regular(path)
    if what:
        raise ConfigError(f"{path}: is {what}, not a {kind} file")
    if not os.path.exists(path):
        raise ConfigError(f"{path}: no such {kind} file")
    return parse_xml(path)


def read_config(path: str, dirs=()) -> Config:
    """dirs: --dir, the folders where the Kautham problem's relative and package:// files are
    searched first (made absolute here: the motion server runs elsewhere)."""
    dirs = [os.path.abspath(d) for d in dirs]
    doc = parse_user_file(path, "configuration")
    schema_doc = etree.parse(SCHEMA)
    schema = etree.RelaxNG(schema_doc)
    if not schema.validate(doc):
        raise _schema_error(path, doc, schema, schema_doc)
    root = doc.getroot()
    files = root.find("Problemfiles")
    base, found = _resolve_files(path, files)
    graspit = files.find("graspit")
    warnings, objects, robots = [], [], []
    initial = root.find("States/Initial")
    for e in elements(initial) if initial is not None else []:
        if e.tag == "Object":
            objects.append(_object(e, path))
        else:
            robots.append(RobotState(e.get("name"), control_file(base, e.get("controlfile"), dirs), _numbers(e, path), e.sourceline))
    actions = [_action(e, path, warnings) for e in elements(root.find("Actions"))]
    for a in actions:
        a.control_file = control_file(base, a.control_file, dirs)
    world_frame = (_frame(initial, "world_frame", path) if initial is not None else None) or WORLD_FRAME
    return Config(path, found["pddldomain"], found["pddlproblem"], found["kautham"], base,
                  graspit.get("name", "") if graspit is not None else "", objects, robots, actions, world_frame,
                  warnings, read_rules(root.find("Feedback"), path), read_facts(root.find("Facts"), path, _numbers), dirs)
