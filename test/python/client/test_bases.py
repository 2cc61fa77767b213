"""Base poses for a region (issue 21, item 3): the sampler against a fake motion server whose arm
reaches a target from 0.45 to 0.75 m of the base when the base faces it, and whose robot collides
with a wall at y > 1.2."""
import math

import pytest

from fake_motion import FakeMotion
from flextamp import bases
from flextamp.errors import Collision, MotionError

# A TIAGo-like arm at its initial configuration, seen by GetLinkPose: the root, the shoulder 0.15 m
# ahead at 0.8 m high, then upper arm, forearm and wrist (0.32, 0.32, 0.16 m: 0.8 m of chain).
LINKS = [(1.0, 0.0, 0.1), (1.15, 0.0, 0.8), (1.47, 0.0, 0.8), (1.79, 0.0, 0.8), (1.95, 0.0, 0.8)]
CAN = (2.0, 0.5, 0.9, 0, 0, 0, 1)


class ReachingMotion(FakeMotion):
    """The base's controls are its x y yaw (base.cntr); IK reaches a pose within the arm's band
    ahead of the base (within 45 degrees of its heading)."""

    def __init__(self):
        super().__init__()
        self.iks = 0

    def collision(self, controls):
        hit = super().collision(controls)
        if hit is None and controls[1] > 1.2:
            return Collision("tiago collides with wall", "wall")
        return hit

    def ik(self, robot, link, pose, seed, time_limit=0):
        self.iks += 1
        x, y, yaw = seed
        d = math.dist((x, y), pose[:2])
        ahead = math.atan2(pose[1] - y, pose[0] - x) - yaw
        if 0.45 <= d <= 0.75 and math.cos(ahead) > math.cos(math.pi / 4):
            return list(seed)
        raise MotionError(f"FindLinkIK: no configuration puts link {link} at the pose within {time_limit} s")


def controls_for(base):
    return "base.cntr", list(base)


def test_reach_band_from_the_links():
    inner, outer = bases.reach_band(LINKS)
    assert inner == pytest.approx(0.15 + 0.3 * 0.8)
    assert outer == pytest.approx(0.15 + 0.8 * 0.8)
    with pytest.raises(ValueError, match="needs the root, the shoulder"):
        bases.reach_band(LINKS[:2])


def test_ring_faces_the_target_across_the_band():
    pool = bases.ring(CAN[:2], (0.4, 0.8), rings=3, per_ring=8)
    assert len(pool) == 24
    radii = sorted({round(math.dist(c[:2], CAN[:2]), 6) for c in pool})
    assert radii == [0.4, 0.6, 0.8]
    for x, y, yaw in pool:   # the target straight ahead
        assert math.atan2(CAN[1] - y, CAN[0] - x) == pytest.approx(yaw)


def test_candidates_nearest_to_the_current_base_first():
    current = (1.0, 0.0)
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), current)
    distances = [math.dist(c[:2], current) for c in pool]
    assert distances == sorted(distances)
    assert len(pool) == bases.RINGS * bases.PER_RING


def test_box_targets_cover_the_region():
    points = bases.box_targets([1.8, 0.2, 0.85, 2.2, 0.8, 1.2])
    assert len(points) == 9 and (2.0, 0.5) in points
    assert min(points) == (1.8, 0.2) and max(points) == (2.2, 0.8)


def test_kept_bases_reach_and_are_free():
    motion = ReachingMotion()
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), (1.0, 0.0))
    check = bases.reach_check(motion, 0, 15, controls_for, [CAN], 0.5)
    good, why = bases.kept(pool, check)
    # the first KEEP of the pool (nearest to the current base first) within the arm's band and free
    fit = [c for c in pool if 0.45 <= math.dist(c[:2], CAN[:2]) <= 0.75 and c[1] <= 1.2]
    assert len(fit) > bases.KEEP and good == fit[:bases.KEEP]
    assert len(why) == pool.index(good[-1]) + 1 - bases.KEEP
    assert motion.iks == len(why) + bases.KEEP   # the pool's rest is not tried


def test_none_kept_when_nothing_reaches():
    motion = ReachingMotion()
    far = (5.0, 5.0, 0.9, 0, 0, 0, 1)   # a target far from every candidate
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), (1.0, 0.0))
    good, why = bases.kept(pool, bases.reach_check(motion, 0, 15, controls_for, [far], 0.5))
    assert good == [] and len(why) == len(pool)
    assert "the arm reaches none of the 1 target poses (last: FindLinkIK: no configuration" in why[0]


def test_wall_candidates_refused_for_collision():
    motion = ReachingMotion()
    wall_side = [(2.0, 1.1, -math.pi / 2), (2.0, 1.3, -math.pi / 2)]
    good, why = bases.kept(wall_side, bases.reach_check(motion, 0, 15, controls_for, [(2.0, 0.5, 0.9, 0, 0, 0, 1)], 0.5))
    assert good == [(2.0, 1.1, -math.pi / 2)]
    assert why == ["(2.000, 1.300, yaw -1.57): the robot collides there (tiago collides with wall)"]


def test_cache_samples_a_region_once():
    cache, sampled = bases.BaseCache(), []

    def sample(result):
        def run():
            sampled.append(result)
            return result
        return run

    a = cache.poses(0, "counterA", sample([(1.0, 0.0, 0.0)]))
    assert cache.poses(0, "counterA", sample([(9.0, 9.0, 0.0)])) == a == [(1.0, 0.0, 0.0)]
    assert cache.poses(0, "counterB", sample([])) == []
    assert cache.poses(0, "counterB", sample([(2.0, 0.0, 0.0)])) == []   # none reach: not sampled again
    assert cache.poses(1, "counterA", sample([(3.0, 0.0, 0.0)])) == [(3.0, 0.0, 0.0)]   # per robot
    assert len(sampled) == 3
