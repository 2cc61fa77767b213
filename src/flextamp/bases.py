"""Base poses for a region (issue 21, item 3): where the robot's base may stand to pick an object or
to place in a region, when the configuration gives no <Regioncontrols> (Pick/Place) or <Conf> (Move).

Candidates stand on rings around the targets (the object's position for Pick, points of the region's
<Facts> box for Place), at distances from the arm's reach, each yawed to face its target. A candidate
is kept when the robot standing there is free and the arm reaches at least one of the target poses
(the generated grasps, the sampled placements) by IK; the kept ones come nearest to the current base
first, and are cached per (robot, region) for the run, so that Pick, Place and Move of one region
stand at the same poses.

A base pose becomes controls by the core's parametrisation, not here: base_controls asks
kautham_console --controls-of --base X Y YAW for the base file's controls (a Move's <Conf>), and
with_base writes a copy of an arm control file with those values in its <Offset> (a Pick's or
Place's <Cont>). reach_check takes the caller's controls_for(base) -> (control file, arm
configuration) built from them. Not yet used by the client (Pick, Place and Move still need their
<Regioncontrols> and <Conf>).
"""
import math
import os
import subprocess
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
from lxml import etree

from flextamp.errors import ConfigError, MotionError
from flextamp.taskfile import write_whole

Base = Tuple[float, float, float]   # world x, y and yaw (rad) of the robot's root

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
    """Points of a region's <Facts> box (xmin ymin zmin xmax ymax zmax, or xmin ymin xmax ymax):
    a steps x steps grid over it, ends included."""
    lo, hi = (box[:2], box[3:5]) if len(box) == 6 else (box[:2], box[2:4])
    xs, ys = np.linspace(lo[0], hi[0], steps), np.linspace(lo[1], hi[1], steps)
    return [(float(x), float(y)) for x in xs for y in ys]


def candidates(targets_xy, band, current_xy) -> List[Base]:
    """Candidates around every target, those nearest to the current base first (ties: in ring
    order), the ones within the band's inner radius of any target left out (the robot would stand
    on it)."""
    pool = [c for t in targets_xy for c in ring(t, band)]
    inner = band[0] - 1e-9
    pool = [c for c in pool if all(math.dist(c[:2], t[:2]) >= inner for t in targets_xy)]
    return sorted(pool, key=lambda c: math.dist(c[:2], current_xy[:2]))


def kept(pool: Sequence[Base], check: Callable[[Base], Optional[str]], keep=KEEP) -> Tuple[List[Base], List[str]]:
    """(the first `keep` candidates check passes, in the pool's order; why each refused one was);
    check answers None for a kept base, else why not."""
    good, why = [], []
    for base in pool:
        problem = check(base)
        if problem is None:
            good.append(base)
            if len(good) == keep:
                break
        else:
            why.append(f"({base[0]:.3f}, {base[1]:.3f}, yaw {base[2]:.2f}): {problem}")
    return good, why


def reach_check(motion, robot, link, controls_for, targets, ik_time) -> Callable[[Base], Optional[str]]:
    """The check of a base for `kept`: the robot there (controls_for(base) -> (control file,
    configuration of the arm at that base)) collision-free, and IK of `link` reaching at least one
    of the target poses (x y z qx qy qz qw), each given ik_time seconds."""
    def check(base):
        control_file, arm = controls_for(base)
        motion.use_controls(control_file)
        hit = motion.collision(arm)
        if hit is not None:
            return f"the robot collides there ({hit})"
        last = "no target poses"
        for pose in targets:
            try:
                motion.ik(robot, link, pose, arm, ik_time)
                return None
            except MotionError as e:
                last = str(e)
        return f"the arm reaches none of the {len(targets)} target poses (last: {last})"
    return check


class BaseCache:
    """The kept base poses per (robot, region), for the run."""

    def __init__(self):
        self._poses: Dict[tuple, List[Base]] = {}

    def poses(self, robot, region, sample: Callable[[], List[Base]]) -> List[Base]:
        """The region's cached poses, sampled (sample()) the first time; a region none reach is
        cached too (empty): sampling it again finds the same."""
        key = (robot, region)
        if key not in self._poses:
            self._poses[key] = list(sample())
        return self._poses[key]


def base_controls(console, problem, base_file, base: Base, dirs=(), robot=0) -> List[float]:
    """The controls of the base's control file (a Move's <Cont>, base.cntr) putting the robot's root
    at the base pose: the core's (kautham_console PROBLEM CONTROLS --controls-of --base X Y YAW)."""
    args = [console, problem, base_file, "--controls-of", "--base", *(f"{v:.6f}" for v in base), "--robot", str(robot)]
    for d in dirs:
        args += ["--dir", d]
    run = subprocess.run(args, capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        raise ConfigError(f"{base_file}: no controls put the base at ({base[0]:.3f}, {base[1]:.3f}, yaw {base[2]:.2f}): "
                          + (run.stderr.strip().splitlines() or [f"kautham_console exit {run.returncode}"])[-1])
    return [float(v) for v in run.stdout.split()]


def _base_dofs(base_file):
    """The DOF each control of the base's control file moves: one DOF, coefficient 1 and no offset,
    so that the control's value is the DOF's value in another file's <Offset>."""
    root = etree.parse(base_file).getroot()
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
    tree = etree.parse(control_file)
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
