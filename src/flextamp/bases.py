"""Base poses for a region (issue 21, item 3): where the robot's base may stand to pick an object or
to place in a region, when the configuration gives no <Regioncontrols> (Pick/Place) or <Conf> (Move).

Candidates stand on rings around the targets (the object's position for Pick, points of the region's
<Facts> box for Place), at distances from the arm's reach, each yawed to face its target. A candidate
is kept when the robot standing there is free and the arm reaches at least one of the target poses
(the generated grasps, the sampled placements) by IK; the kept ones come nearest to the current base
first, and are cached per (robot, region) for the run, so that Pick, Place and Move of one region
stand at the same poses.

This module decides nothing about how a base pose becomes controls: `controls_for` (the caller's)
turns (x, y, yaw) into the control file and configuration to check, from the core's
parametrisation (kautham_console --controls-of ... --base X Y YAW).
"""
import math
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from flextamp.errors import MotionError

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
