"""Joint angles (and a base pose) to the controls of a Kautham control file: the arithmetic a
configuration's <Regioncontrols>, <Graspconf> and <Conf> need, done as the motion core does it
(src/kautham_core/parametrisation.cpp and controls.cpp), for `scripts/controls_of.py`.

A problem's robots give DOF parameters in [0, 1]: per robot X Y Z X1 X2 X3 (the base, from its
Limits and Home) and one per link after the root, in URDF order (the joint into it: lower + p
(upper - lower), soft limits when given, continuous joints over ±pi, prismatic lengths scaled).
A control file maps controls c to parameters p = offset + M (c - 0.5); the controls of wanted
parameters are its least-squares inverse, c = M+ (p - offset) + 0.5, clamped to [0, 1], as
`ControlSet::controls_for`. Where that cannot give the wanted joint values exactly (a value
outside its limits, joints coupled by one control that were given different values), the
differences are reported."""
import math
import os
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

import numpy as np
import rospkg

from flextamp.config import parse_xml
from flextamp.errors import ConfigError
from flextamp.poses import quaternion_from_axis_angle

BASE = ("X", "Y", "Z", "X1", "X2", "X3")


@dataclass
class Joint:
    name: str
    link: str                 # the link it moves: the DOF is robot/<link>
    fixed: bool
    lower: float = 0.0
    upper: float = 0.0


@dataclass
class Robot:
    name: str
    urdf: str
    home: np.ndarray                                   # 4x4
    limits: Dict[int, Tuple[float, float]]             # axis -> (min, max), as given
    joints: List[Joint] = field(default_factory=list)  # one per link after the root, in URDF order

    def dofs(self):
        return [f"{self.name}/{b}" for b in BASE] + [f"{self.name}/{j.link}" for j in self.joints]


def resolve(name, dirs, referrer):
    """A problem's file as the core finds it: the folders in order (--dir, the problem's, its
    ../../models); package://PKG/path as PKG/path then path there, then in the package PKG found
    by rospkg."""
    stripped = name[len("package://"):] if name.startswith("package://") else name
    if os.path.isabs(stripped) and os.path.isfile(stripped):
        return stripped
    candidates = [stripped] + ([stripped.split("/", 1)[1]] if name.startswith("package://") and "/" in stripped else [])
    for d in dirs:
        for c in candidates:
            if os.path.isfile(os.path.join(d, c)):
                return os.path.normpath(os.path.join(d, c))
    if name.startswith("package://") and "/" in stripped:
        try:
            root = rospkg.RosPack().get_path(stripped.split("/", 1)[0])
            if os.path.isfile(os.path.join(root, candidates[1])):
                return os.path.join(root, candidates[1])
        except rospkg.ResourceNotFound:
            pass
    raise ConfigError(f"{referrer}: file '{name}' not found (searched {', '.join(dirs)})")


def _number(e, attribute, file, default=None):
    text = e.get(attribute)
    if text is None:
        if default is None:
            raise ConfigError(f"{file}:{e.sourceline}: <{e.tag}> needs the attribute '{attribute}'")
        return default
    try:
        return float(text)
    except ValueError:
        raise ConfigError(f"{file}:{e.sourceline}: <{e.tag}> {attribute}=\"{text}\": expected a number") from None


def _rotation(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _quaternion(r):
    """x y z w of a rotation matrix (w >= 0)."""
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    q = np.array([x, y, z, w])
    return q / np.linalg.norm(q)


def read_urdf(path, scale):
    """(robot name, joints: one per link after the root, in URDF order)."""
    root = parse_xml(path).getroot()
    links = [e.get("name") for e in root.iter("link")]
    joints = {}
    for j in root.iter("joint"):
        child = j.find("child").get("link")
        kind = j.get("type")
        if kind not in ("fixed", "revolute", "continuous", "prismatic"):
            raise ConfigError(f"{path}:{j.sourceline}: joint type '{kind}' not supported (fixed, revolute, continuous, prismatic are)")
        joint = Joint(j.get("name"), child, kind == "fixed")
        limit, safety = j.find("limit"), j.find("safety_controller")
        if kind == "continuous":
            joint.lower, joint.upper = -math.pi, math.pi
        elif limit is not None and not joint.fixed:
            joint.lower, joint.upper = _number(limit, "lower", path, 0.0), _number(limit, "upper", path, 0.0)
        if safety is not None and not joint.fixed:
            joint.lower, joint.upper = _number(safety, "soft_lower_limit", path, 0.0), _number(safety, "soft_upper_limit", path, 0.0)
        if kind == "prismatic":
            joint.lower, joint.upper = joint.lower * scale, joint.upper * scale
        joints[child] = joint
    roots = [name for name in links if name not in joints]
    if len(roots) != 1:
        raise ConfigError(f"{path}: expected one root link, found {', '.join(roots) or 'none'}")
    return root.get("name"), [joints[name] for name in links if name != roots[0]]


def read_problem(path, dirs=()) -> List[Robot]:
    """The problem's robots, their URDFs found as the core finds them."""
    folder = os.path.dirname(os.path.abspath(path))
    search = [os.path.abspath(d) for d in dirs] + [folder, os.path.normpath(os.path.join(folder, "..", "..", "models"))]
    robots = []
    for e in parse_xml(path).getroot().iter("Robot"):
        urdf = resolve(e.get("robot", ""), search, f"{path}:{e.sourceline}: <Robot>")
        scale = _number(e, "scale", path, 1.0)
        home, limits = np.eye(4), {}
        for c in e:
            if c.tag == "Home":
                home[:3, 3] = [_number(c, k, path, 0.0) for k in ("X", "Y", "Z")]
                axis = [_number(c, k, path, d) for k, d in (("WX", 0.0), ("WY", 0.0), ("WZ", 1.0))]
                if math.hypot(*axis) > 1e-12:   # a zero axis is no rotation, as in Kautham
                    home[:3, :3] = _rotation(quaternion_from_axis_angle(*axis, _number(c, "TH", path, 0.0)))
            elif c.tag == "Limits":
                limits["XYZ".index(c.get("name"))] = (_number(c, "min", path), _number(c, "max", path))
        name, joints = read_urdf(urdf, scale)
        kautham = e.find("KauthamName")
        robots.append(Robot(kautham.get("name") if kautham is not None else name, urdf, home, limits, joints))
    if not robots:
        raise ConfigError(f"{path}: the problem has no <Robot>")
    return robots


def read_control_file(path, dofs):
    """(offsets, M) of a control file over the DOFs (offsets default to 0.5), and the control names."""
    index = {d: i for i, d in enumerate(dofs)}
    offsets = np.full(len(dofs), 0.5)
    columns, names = [], []

    def dof(d):
        if d.get("name") not in index:
            raise ConfigError(f"{path}:{d.sourceline}: unknown DOF '{d.get('name')}' (known: {', '.join(dofs)})")
        return index[d.get("name")]
    for e in parse_xml(path).getroot():
        if e.tag == "Offset":
            for d in e.iter("DOF"):
                offsets[dof(d)] = _number(d, "value", path)
        elif e.tag == "Control":
            column = np.zeros(len(dofs))
            eig = _number(e, "eigValue", path, 1.0)
            for d in e.iter("DOF"):
                column[dof(d)] = eig * _number(d, "value", path)
            columns.append(column)
            names.append(e.get("name"))
    if not columns:
        raise ConfigError(f"{path}: no <Control> in the control set")
    return offsets, np.stack(columns, axis=1), names


def base_parameters(robot, x, y, yaw):
    """X Y Z X1 X2 X3 of the robot's root at world (x, y) turned by yaw about the world's z, at Home's height."""
    low = np.array([robot.limits.get(a, (robot.home[a, 3],) * 2)[0] for a in range(3)])
    high = np.array([robot.limits.get(a, (robot.home[a, 3],) * 2)[1] for a in range(3)])
    inverse = np.linalg.inv(robot.home)
    base_min, base_max = ((inverse @ np.append(v, 1))[:3] for v in (low, high))
    same = np.abs(base_max - base_min) < 1e-12
    base_min[same] = base_max[same] = 0
    root = np.eye(4)
    root[:3, :3] = _rotation([0, 0, math.sin(yaw / 2), math.cos(yaw / 2)])
    root[:3, 3] = [x, y, robot.home[2, 3]]
    local = inverse @ root
    span = base_max - base_min
    p = [min(max((local[a, 3] - base_min[a]) / span[a], 0.0), 1.0) if span[a] != 0 else 0.5 for a in range(3)]
    q = _quaternion(local[:3, :3])
    if q[2] < 0 or (q[2] == 0 and q[3] < 0):
        q = -q
    p1 = min(max(q[0] ** 2 + q[1] ** 2, 0.0), 1.0)
    p2 = math.fmod(math.atan2(q[0], q[1]) + 2 * math.pi, 2 * math.pi) / (2 * math.pi) if p1 > 1e-12 else 0.0
    return p + [p1, p2, math.atan2(q[2], q[3]) / math.pi]


@dataclass
class Answer:
    controls: List[float]
    names: List[str]                 # the control file's control names
    differences: List[str]           # joints (or the base) the controls do not give as asked


def controls_of(problem, control_file, joints: Dict[str, float], base=None, robot_index=0, dirs=()) -> Answer:
    """The controls of `control_file` that put the named joints (URDF joint names, or ROBOT/JOINT)
    at their values (radians, metres) and, given as (x, y, yaw), the robot's base."""
    robots = read_problem(problem, dirs)
    dofs = [d for r in robots for d in r.dofs()]
    offsets, matrix, names = read_control_file(control_file, dofs)
    wanted = offsets.copy()
    moved = np.abs(matrix).sum(axis=1) > 0
    first = np.cumsum([0] + [len(r.dofs()) for r in robots])
    by_name = {}
    for k, r in enumerate(robots):
        for i, j in enumerate(r.joints):
            if not j.fixed:
                index = first[k] + len(BASE) + i
                by_name.setdefault(j.name, []).append((index, j))
                by_name[f"{r.name}/{j.name}"] = [(index, j)]
    asked = {}
    for name, value in joints.items():
        found = by_name.get(name)
        if not found:
            raise ConfigError(f"{problem}: no moving joint '{name}' (the robots' moving joints: "
                              + ", ".join(n for n in by_name if "/" not in n) + ")")
        if len(found) > 1:
            raise ConfigError(f"{problem}: joint '{name}' is in several robots: name it ROBOT/{name}")
        index, joint = found[0]
        if not moved[index]:
            raise ConfigError(f"{control_file}: no control moves joint '{name}' (DOF {dofs[index]}): it stays where the "
                              f"<Offset> puts it, {joint.lower + offsets[index] * (joint.upper - joint.lower):g}")
        span = joint.upper - joint.lower
        wanted[index] = (value - joint.lower) / span if span > 0 else 0.5
        asked[index] = (name, joint, value)
    robot = robots[robot_index]
    base_dofs = range(first[robot_index], first[robot_index] + len(BASE))
    if base is not None:
        wanted[list(base_dofs)] = base_parameters(robot, *base)
    elif any(moved[i] for i in base_dofs):
        raise ConfigError(f"{control_file}: its controls move the base of {robot.name}: give --base X Y YAW")
    missing = [n for n, found in by_name.items() if "/" not in n and len(found) == 1 and moved[found[0][0]] and found[0][0] not in asked]
    if missing:
        raise ConfigError(f"{control_file}: its controls move joints not given: {', '.join(missing)} (give each NAME=VALUE)")
    c = np.clip(np.linalg.pinv(matrix) @ (wanted - offsets) + 0.5, 0.0, 1.0)
    got = np.clip(offsets + matrix @ (c - 0.5), 0.0, 1.0)
    differences = [f"{name}: asked {value:g}, the controls give {joint.lower + got[i] * (joint.upper - joint.lower):g}"
                   + (f" (its limits are [{joint.lower:g}, {joint.upper:g}])" if not joint.lower <= value <= joint.upper else "")
                   for i, (name, joint, value) in sorted(asked.items()) if abs(got[i] - wanted[i]) * (joint.upper - joint.lower) > 1e-9]
    if base is not None and np.max(np.abs(got[list(base_dofs)] - wanted[list(base_dofs)])) > 1e-9:
        differences.append(f"the base: asked x y yaw {' '.join(f'{v:g}' for v in base)}, outside what its Limits and controls reach")
    return Answer([float(v) for v in c], names, differences)
