"""Base poses for a region (issue 21, item 3): where the robot's base may stand to pick an object or
to place it in a region, when the configuration gives no <Conf> for the Move that takes it there.

Candidates stand on rings around the targets (the object's position for a Pick, points of the
region's <Facts> box or the support for a Place), at distances from the arm's reach, each yawed to
face its target, nearest to the current base first. A candidate is kept when the robot standing
there is free and the arm reaches at least one of the target poses there (the best grasps, the
placements, as they are ranked for that base) by IK. The kept ones are cached per robot, region and
object for the run, and found lazily: the Move takes the first; the search, coming back, the next.

A base pose becomes controls by the core's parametrisation (the ControlsOf service), not here:
base_controls for the base file (a Move's <Cont>), and at_base for a Pick's or Place's <Cont>: a
copy of that arm control file with the base's values in its <Offset>, written whole in the run's
folder (the user's file is never written). A Pick or Place without <Regioncontrols> stands where
the robot is (at_base with no base): the Move before chose it.
"""
import math
import os
from typing import Callable, Dict, Iterator, List, Optional, Sequence, Tuple

import numpy as np
from lxml import etree

from flextamp.errors import ConfigError, MotionError
from flextamp.taskfile import write_whole

Base = Tuple[float, float, float]   # world x, y and yaw (rad) of the robot's root
BASE_DOFS = {"X", "Y", "Z", "X1", "X2", "X3"}

# The band of base-to-target distances, as fractions of the arm's length beyond its shoulder: nearer
# than the inner one the arm folds into the base, beyond the outer one it reaches only stretched out
# (a singular, barely reachable pose).
INNER_FRACTION = 0.3
OUTER_FRACTION = 0.8
RINGS = 3            # radii across the band
PER_RING = 16        # candidates on each ring
BOX_STEPS = 3        # targets per side of a region's box (3 x 3 points, its centre among them)
KEEP = 3             # kept poses per region: enough to try another where one fails


def reach_band(link_positions: Sequence[Sequence[float]]) -> Tuple[float, float]:
    """(inner, outer) distance from the base's root to a target, from the world positions of the
    robot's root, then of the arm's links from the shoulder to the tool (GetLinkPose at one
    configuration): the shoulder's horizontal offset plus fractions of the chain's length."""
    points = np.asarray(link_positions, dtype=float)
    if len(points) < 3:
        raise ValueError(f"reach_band: {len(points)} positions; needs the root, the shoulder and at least one link beyond")
    shoulder = float(np.linalg.norm(points[1, :2] - points[0, :2]))
    length = float(np.linalg.norm(np.diff(points[1:], axis=0), axis=1).sum())
    if length <= 0:
        raise ValueError("reach_band: the arm's links all stand at the shoulder: no reach")
    return shoulder + INNER_FRACTION * length, shoulder + OUTER_FRACTION * length


def arm_band(motion, robot, arm_file, link) -> Tuple[float, float]:
    """reach_band of the arm that an arm control file moves: the robot's root, then the links its
    controls move up to `link` (index order: parents first), then the link, where they are now."""
    root = _read(arm_file)
    names = {d.get("name", "").split("/", 1)[-1] for d in root.iterfind("Control/DOF")} - BASE_DOFS
    moved = {motion.link_index(robot, name, []) for name in names}
    chain = sorted(i for i in moved if i is not None and i < link) + [link]
    try:
        return reach_band([motion.robot_pose(robot)[:3]] + [motion.link_pose(robot, i, [])[:3] for i in chain])
    except ValueError as e:
        raise ConfigError(f"{arm_file}: the arm its controls move, up to link {link}: {e}") from None


def ring(target_xy, band, rings=RINGS, per_ring=PER_RING) -> List[Base]:
    """Candidates around a target: `rings` radii across the band, `per_ring` angles on each, each
    yawed to face the target."""
    inner, outer = band
    radii = [inner] if rings == 1 else list(np.linspace(inner, outer, rings))
    tx, ty = float(target_xy[0]), float(target_xy[1])
    out = []
    for r in radii:
        for k in range(per_ring):
            a = 2 * math.pi * k / per_ring
            x, y = tx + r * math.cos(a), ty + r * math.sin(a)
            out.append((x, y, math.atan2(ty - y, tx - x)))
    return out


def box_targets(box, steps=BOX_STEPS) -> List[Tuple[float, float]]:
    """Points of a region's box (xmin xmax ymin ymax, as <Facts> and <Poseregion> write it): a
    steps x steps grid over it, ends included."""
    xs, ys = np.linspace(box[0], box[1], steps), np.linspace(box[2], box[3], steps)
    return [(float(x), float(y)) for x in xs for y in ys]


def candidates(targets_xy, band, current_xy) -> List[Base]:
    """Candidates around every target, those nearest to the current base first (ties: in ring
    order), the ones within the band's inner radius of any target left out (the robot would stand
    on it)."""
    pool = [c for t in targets_xy for c in ring(t, band)]
    inner = band[0] - 1e-9
    pool = [c for c in pool if all(math.dist(c[:2], t[:2]) >= inner for t in targets_xy)]
    return sorted(pool, key=lambda c: math.dist(c[:2], current_xy[:2]))


def reach_check(motion, robot, link, at_base, targets, ik_time) -> Callable[[Base], Optional[str]]:
    """The check of a candidate base for BaseCache.poses: the robot there (at_base(base) -> (control
    file, controls), the robot put there and that file in use) collision-free, and IK of `link`
    reaching at least one of the target poses targets(base) (x y z qx qy qz qw each), each given
    ik_time seconds."""
    def check(base):
        try:
            _, arm = at_base(base)
            hit = motion.collision(arm)
        except MotionError as e:   # beyond the base's Limits, say
            return str(e)
        if hit is not None:
            return f"the robot collides there ({hit})"
        poses = targets(base)
        last = "no target poses"
        for pose in poses:
            try:
                motion.ik(robot, link, pose, arm, ik_time)
                return None
            except MotionError as e:
                last = str(e)
        return f"the arm reaches none of the {len(poses)} target poses (last: {last})"
    return check


class BaseCache:
    """The kept base poses per key ((robot, region, what for)), for the run, found lazily: a Move
    takes the first, and asks for the next only when the search comes back to it."""

    def __init__(self):
        self._found: Dict[tuple, List[Base]] = {}
        self._rest: Dict[tuple, Iterator[Base]] = {}
        self.refused: Dict[tuple, List[str]] = {}   # why each candidate checked and not kept was

    def poses(self, key, pool: Callable[[], Sequence[Base]], check: Callable[[Base], Optional[str]], keep=KEEP) -> Iterator[Base]:
        """The key's kept poses, in order: those found before, then the next candidates of pool()
        (asked the first time) that check passes, until `keep` are kept; a key none pass stays
        empty (checking it again finds the same)."""
        found = self._found.setdefault(key, [])
        if key not in self._rest:
            self._rest[key] = iter(pool())
            self.refused[key] = []
        k = 0
        while True:
            if k < len(found):
                yield found[k]
                k += 1
                continue
            if len(found) >= keep:
                return
            base = next(self._rest[key], None)
            if base is None:
                return
            problem = check(base)
            if problem is None:
                found.append(base)
            else:
                self.refused[key].append(f"({base[0]:.3f}, {base[1]:.3f}, yaw {base[2]:.2f}): {problem}")


def base_controls(motion, base_file, base: Base, robot=0) -> List[float]:
    """The controls of the base's control file (a Move's <Cont>, base.cntr) putting the robot's root
    at the base pose, the core's (the ControlsOf service); base_file is left in use."""
    motion.use_controls(base_file)
    controls, differences = motion.controls_of(robot, base=base)
    if differences:
        raise MotionError(f"{base_file}: no controls put the base at ({base[0]:.3f}, {base[1]:.3f}, yaw {base[2]:.2f}): "
                          + "; ".join(differences))
    return controls


def controls_here(motion, robot, control_file) -> List[float]:
    """The controls of control_file (put in use) for the robots where they are; a MotionError when
    they cannot give that configuration (an arm the file holds elsewhere, a base its <Offset> puts
    elsewhere): a path from there would start with a jump."""
    motion.use_controls(control_file)
    controls, differences = motion.controls_of(robot)
    if differences:
        raise MotionError(f"{control_file}: its controls cannot give the robot's configuration as it is: " + "; ".join(differences))
    return controls


def _read(control_file):
    """The root of a control file the client reads (a base pose is written into it, or it is told
    whether it moves the base), or a ConfigError saying why it cannot."""
    try:
        return etree.parse(control_file).getroot()
    except (OSError, etree.XMLSyntaxError) as e:
        raise ConfigError(f"{control_file}: the client reads this control file (the base is chosen for the step): {e}") from None


def moves_base(control_file) -> bool:
    """Whether a control file's controls move a robot's base (its DOFs X Y Z X1 X2 X3)."""
    root = _read(control_file)
    return any(d.get("name", "").rsplit("/", 1)[-1] in BASE_DOFS for d in root.iterfind("Control/DOF"))


def at_base(motion, robot, base_file, control_file, folder, base: Optional[Base] = None) -> Tuple[str, List[float]]:
    """(control file, controls) of the robot standing at `base` (None: where it stands now), its arm
    as the base file's <Offset> holds it while the base moves, under control_file: when the base file
    moves the base and control_file does not, a copy of it with the base there in its <Offset>
    (with_base, in `folder`). The robot is left there, that control file in use. A MotionError when
    the controls cannot put it there (beyond the base's Limits, an arm not as the base file holds it)."""
    if base_file and base_file != control_file and moves_base(base_file) and not moves_base(control_file):
        values = controls_here(motion, robot, base_file) if base is None else base_controls(motion, base_file, base, robot)
        motion.place_robots(values)
        control_file = with_base(control_file, base_file, values, folder)
    elif base is not None:
        raise ConfigError(f"{control_file}: a base pose is sampled for the robot, but its base file {base_file or '(none)'} "
                          "moves no base, or the control file moves the base itself")
    return control_file, controls_here(motion, robot, control_file)


def _base_dofs(base_file):
    """The DOF each control of the base's control file moves: one DOF, coefficient 1 and no offset,
    so that the control's value is the DOF's value in another file's <Offset>."""
    root = _read(base_file)
    offset = {d.get("name") for d in root.iterfind("Offset/DOF")}
    dofs = []
    for control in root.iterfind("Control"):
        moved = control.findall("DOF")
        if len(moved) != 1 or float(moved[0].get("value")) != 1 or moved[0].get("name") in offset:
            raise ConfigError(f"{base_file}:{control.sourceline}: <Control name=\"{control.get('name')}\">: a base pose is "
                              "written into an arm control file's <Offset> from base controls that each move one DOF "
                              "with value 1, not in the base file's <Offset>")
        dofs.append(moved[0].get("name"))
    return dofs


def with_base(control_file, base_file, values, folder) -> str:
    """A copy of control_file (a Pick's or Place's <Cont>) in `folder` whose <Offset> has the base's
    DOFs at the base controls `values` (base_controls of base_file), written whole; the user's
    file is never written. Its path: folder/<name>_<x>_<y>_<yaw>.cntr, one per base pose."""
    dofs = _base_dofs(base_file)
    if len(dofs) != len(values):
        raise ConfigError(f"{base_file}: {len(dofs)} controls, {len(values)} values given")
    tree = _read(control_file).getroottree()
    offset = tree.getroot().find("Offset")
    if offset is None:
        offset = etree.Element("Offset")
        tree.getroot().insert(0, offset)
    given = {d.get("name"): d for d in offset.iterfind("DOF")}
    for name, value in zip(dofs, values):
        dof = given.get(name)
        if dof is None:
            dof = etree.SubElement(offset, "DOF", name=name)
        dof.set("value", f"{value:.6f}")
    stem = os.path.splitext(os.path.basename(control_file))[0]
    path = os.path.join(folder, f"{stem}_" + "_".join(f"{v:.6f}" for v in values) + ".cntr")
    write_whole(path, etree.tostring(tree, xml_declaration=True, encoding="UTF-8"), "the control file")
    return path
