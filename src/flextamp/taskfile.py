"""The task file: the initial state and the sequence of Transit and Transfer paths, written whole."""
import math
import os
import re
import tempfile
from dataclasses import dataclass
from typing import List, Optional

from lxml import etree

from flextamp.config import not_regular, parse_user_file
from flextamp.errors import ConfigError, OutputError


@dataclass
class Segment:
    kind: str                 # "Transit" or "Transfer"
    rows: List[List[float]]   # full configurations (GetPath rows)
    obj: Optional[str] = None  # Transfer: the Kautham obstacle carried
    robot: int = 0
    link: int = 0

    def length(self):
        """Its length in configuration space: the rows' Euclidean steps summed (metres and radians alike)."""
        return sum(math.dist(a, b) for a, b in zip(self.rows, self.rows[1:]))


SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "task_file.rng")


def _numbers(values):
    """Each in its shortest form that reads back as the same double (as the motion core writes)."""
    return " " + " ".join(repr(float(v)).removesuffix(".0") for v in values) + " "


def check_destination(path, option="--out", what="the task file"):
    """A task file (or another output: `what`, given by `option`) can be written at path: its folder
    exists and takes new files (not read-only), and no directory, device or FIFO is in the way (a
    rename would replace it). Checked before any planning."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ConfigError(f"{option} {path}: the folder {folder} does not exist")
    kind = not_regular(path)
    if kind:
        raise ConfigError(f"{option} {path}: is {kind}; name a file ({what} is written whole, replacing it)")
    try:  # as the writing will: permissions alone do not tell (root, read-only mounts)
        fd, probe = tempfile.mkstemp(prefix=".flextamp-", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise ConfigError(f"{option} {path}: cannot write in {folder}: {e.strerror}")


def _same_file(a, b):
    if os.path.realpath(a) == os.path.realpath(b):
        return True
    try:
        return os.path.samefile(a, b)  # hard links
    except OSError:
        return False


def check_not_an_input(path, inputs, what, option="--out"):
    """An output is none of the files the run reads: they would be overwritten."""
    for given in inputs:
        if given and _same_file(path, given):
            raise ConfigError(f"{option}: {path} is {given}, {what}: it would be overwritten; name another file")


def write_task(path, kautham_problem, objects, segments):
    """objects: (kautham name, pose x y z ax ay az angle) pairs; written whole."""
    check_destination(path)
    root = etree.Element("Task", name=os.path.basename(kautham_problem))
    initial = etree.SubElement(root, "Initialstate")
    for name, pose in objects:
        etree.SubElement(initial, "Object", object=name).text = _numbers(pose)
    for s in segments:
        attributes = {"object": s.obj, "robot": str(s.robot), "link": str(s.link)} if s.kind == "Transfer" else {}
        element = etree.SubElement(root, s.kind, **attributes)
        for row in s.rows:
            etree.SubElement(element, "Conf").text = _numbers(row)
    write_whole(path, etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8"))


def write_whole(path, data: bytes, what="the task file"):
    """Written to a temporary file in the same folder, then renamed: a reader never sees half a
    file. Its mode is the umask's (mkstemp's own is 0600), as other programs write. OutputError
    says which file could not be written and why (a full disk)."""
    folder = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".flextamp-", suffix=os.path.splitext(path)[1], dir=folder)
    except OSError as e:
        raise OutputError(f"{what} {path}: {e.strerror}") from None
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException as e:
        os.unlink(tmp)
        if isinstance(e, OSError):
            raise OutputError(f"{what} {path}: {e.strerror}") from None
        raise


EXPECTED = {  # what task_file.rng wants in each element, for its errors
    "Task": "an optional <Initialstate>, then <Transit> and <Transfer> elements",
    "Initialstate": "<Object object=\"NAME\"> elements",
    "Object": "an attribute object and 7 finite numbers: x y z ax ay az angle",
    "Transit": "<Conf> elements",
    "Transfer": "an attribute object (the obstacle carried), robot and link (whole numbers from 0), and <Conf> elements",
    "Conf": "finite numbers (a configuration), at least one",
}


def _schema_error(path, errors):
    """The first error, where it is (libxml2 gives some no line) and what should be there."""
    located = next((e for e in errors if e.line), errors[0])
    steps = next((e.path.split("/")[1:] for e in errors if e.path), [])
    steps = [step.split("[")[0] for step in steps] or re.findall(r"^Element (\w+)", located.message) or ["Task"]
    misplaced = located.message.startswith(("Did not expect element", "Expecting element"))
    expected = EXPECTED.get(steps[-2] if misplaced and len(steps) > 1 else steps[-1], EXPECTED["Task"])
    where = f"{path}:{located.line}" if located.line else path
    return ConfigError(f"{where}: <{steps[-1]}>: {located.message}: not a task file (expected {expected}; see {SCHEMA})")


def read_task(path):
    """(objects, segments) of a task file, validated against task_file.rng; ConfigError names the
    file, the line and what is wrong."""
    doc = parse_user_file(path, "task")
    schema = etree.RelaxNG(etree.parse(SCHEMA))
    if not schema.validate(doc):
        raise _schema_error(path, list(schema.error_log))

    def numbers(element):
        values = [float(x) for x in element.text.split()]
        if not all(math.isfinite(v) for v in values):
            raise ConfigError(f"{path}:{element.sourceline}: <{element.tag}> holds a number that is not finite (INF, NaN, or beyond a double's range)")
        return values
    root = doc.getroot()
    initial = root.find("Initialstate")
    objects = [(o.get("object"), numbers(o)) for o in (initial.iterfind("Object") if initial is not None else [])]
    segments = [Segment(e.tag, [numbers(c) for c in e.iterfind("Conf")], e.get("object"), int(e.get("robot", 0)), int(e.get("link", 0)))
                for e in root if e.tag in ("Transit", "Transfer")]
    return objects, segments
