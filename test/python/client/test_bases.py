"""Base poses for a region (issue 21, item 3): the sampler against a fake motion server whose arm
reaches a target from 0.45 to 0.75 m of the base when the base faces it, and whose robot collides
with a wall at y > 1.2."""
import math
import subprocess
from pathlib import Path

import pytest
from lxml import etree
from roslib.packages import find_node

from fake_motion import FakeMotion
from flextamp import bases
from flextamp.errors import Collision, ConfigError, MotionError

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


def standing(motion):
    """at_base against the fake: the base's controls are its x y yaw under base.cntr, put in use."""
    def at_base(base):
        motion.use_controls("base.cntr")
        return "base.cntr", list(base)
    return at_base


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
    points = bases.box_targets([1.8, 2.2, 0.2, 0.8])
    assert len(points) == 9 and (2.0, 0.5) in points
    assert min(points) == (1.8, 0.2) and max(points) == (2.2, 0.8)


def kept(pool, check, key="counterA"):
    """(the poses the cache keeps, why the others checked were refused)."""
    cache = bases.BaseCache()
    good = list(cache.poses(key, lambda: pool, check))
    return good, cache.refused[key]


def test_kept_bases_reach_and_are_free():
    motion = ReachingMotion()
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), (1.0, 0.0))
    good, why = kept(pool, bases.reach_check(motion, 0, 15, standing(motion), lambda base: [CAN], 0.5))
    # the first KEEP of the pool (nearest to the current base first) within the arm's band and free
    fit = [c for c in pool if 0.45 <= math.dist(c[:2], CAN[:2]) <= 0.75 and c[1] <= 1.2]
    assert len(fit) > bases.KEEP and good == fit[:bases.KEEP]
    assert len(why) == pool.index(good[-1]) + 1 - bases.KEEP
    assert motion.iks == len(why) + bases.KEEP   # the pool's rest is not tried


def test_none_kept_when_nothing_reaches():
    motion = ReachingMotion()
    far = (5.0, 5.0, 0.9, 0, 0, 0, 1)   # a target far from every candidate
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), (1.0, 0.0))
    good, why = kept(pool, bases.reach_check(motion, 0, 15, standing(motion), lambda base: [far], 0.5))
    assert good == [] and len(why) == len(pool)
    assert "the arm reaches none of the 1 target poses (last: FindLinkIK: no configuration" in why[0]


def test_wall_candidates_refused_for_collision():
    motion = ReachingMotion()
    wall_side = [(2.0, 1.1, -math.pi / 2), (2.0, 1.3, -math.pi / 2)]
    good, why = kept(wall_side, bases.reach_check(motion, 0, 15, standing(motion), lambda base: [(2.0, 0.5, 0.9, 0, 0, 0, 1)], 0.5))
    assert good == [(2.0, 1.1, -math.pi / 2)]
    assert why == ["(2.000, 1.300, yaw -1.57): the robot collides there (tiago collides with wall)"]


def test_targets_are_asked_for_each_base():
    motion, asked = ReachingMotion(), []

    def targets(base):
        asked.append(base)
        return [CAN]
    wall_side = [(2.0, 1.3, -math.pi / 2), (2.0, 1.1, -math.pi / 2)]
    kept(wall_side, bases.reach_check(motion, 0, 15, standing(motion), targets, 0.5))
    assert asked == [(2.0, 1.1, -math.pi / 2)]   # not for a base that collides


def test_cache_finds_lazily_and_once():
    motion = ReachingMotion()
    cache, pools = bases.BaseCache(), []
    pool = bases.candidates([CAN[:2]], bases.reach_band(LINKS), (1.0, 0.0))

    def sample():
        pools.append(1)
        return pool
    check = bases.reach_check(motion, 0, 15, standing(motion), lambda base: [CAN], 0.5)
    first = next(cache.poses((0, "COUNTERA", "redcan"), sample, check))
    iks = motion.iks
    assert iks == len(cache.refused[(0, "COUNTERA", "redcan")]) + 1   # only up to the first kept
    again = list(cache.poses((0, "COUNTERA", "redcan"), sample, check))
    assert again[0] == first and len(again) == bases.KEEP and pools == [1]
    assert list(cache.poses((0, "COUNTERA", "redcan"), sample, check)) == again
    iks = motion.iks
    list(cache.poses((0, "COUNTERA", "redcan"), sample, check))
    assert motion.iks == iks   # all found: nothing checked again
    assert list(cache.poses((0, "COUNTERB", "redcan"), lambda: [], check)) == []
    assert list(cache.poses((1, "COUNTERA", "redcan"), lambda: [(3.0, 0.0, 0.0)], lambda b: None)) == [(3.0, 0.0, 0.0)]   # per robot


# The base pose into control files, by the core (kautham_console --controls-of --base, as the
# ControlsOf service computes them), on the kitchen demo: its arm file for counter A has the base at (0.25, 0, yaw 0) in its <Offset>.
KITCHEN = Path(__file__).resolve().parents[3] / "demo/tiago_kitchen"
PROBLEM, BASE_FILE, ARM_FILE = KITCHEN / "tiago_kitchen_base.xml", KITCHEN / "controls/base.cntr", KITCHEN / "controls/arm_counterA.cntr"


def console():
    return find_node("flextamp", "kautham_console")[0]


def console_controls(base):
    run = subprocess.run([console(), str(PROBLEM), str(BASE_FILE), "--controls-of", "--base", *map(str, base)],
                         capture_output=True, text=True, timeout=60, check=True)
    return [float(v) for v in run.stdout.split()]


def offsets(path):
    return {d.get("name"): float(d.get("value")) for d in etree.parse(str(path)).getroot().iterfind("Offset/DOF")}


def test_the_demo_arm_file_rewritten_from_the_core(tmp_path):
    before = ARM_FILE.read_bytes()
    values = console_controls((0.25, 0.0, 0.0))
    copy = bases.with_base(str(ARM_FILE), str(BASE_FILE), values, str(tmp_path))
    assert offsets(copy) == pytest.approx(offsets(ARM_FILE), abs=1e-6)   # the demo's own base pose
    moved = bases.with_base(str(ARM_FILE), str(BASE_FILE), console_controls((1.0, 0.5, math.pi / 2)),
                            str(tmp_path))
    got = offsets(moved)
    assert (got["tiago/X"], got["tiago/Y"], got["tiago/X3"]) == pytest.approx((0.666667, 0.583333, 0.25), abs=1e-6)
    assert {k: v for k, v in got.items() if k not in ("tiago/X", "tiago/Y", "tiago/X3")} == \
        {k: v for k, v in offsets(ARM_FILE).items() if k not in ("tiago/X", "tiago/Y", "tiago/X3")}
    # the controls below the offset as they were, the user's file untouched
    strip = lambda p: [etree.tostring(c) for c in etree.parse(str(p)).getroot().iterfind("Control")]
    assert strip(moved) == strip(ARM_FILE) and ARM_FILE.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted({Path(copy).name, Path(moved).name})   # no temporary left


class AnsweringMotion(FakeMotion):
    """ControlsOf answers as the core: the base's controls, or a difference beyond the Limits."""

    def controls_of(self, robot=0, joints=None, base=None):
        self.calls.append(("controls_of", self.current, base))
        if base[0] > 3:
            return [1.0, 0.5, 0.0], ["the base: asked x y yaw 100 0 0, outside what its Limits and controls reach"]
        return [0.5, 0.5, 0.0], []


def test_a_base_out_of_reach_is_refused():
    motion = AnsweringMotion()
    assert bases.base_controls(motion, "base.cntr", (1.0, 0.0, 0.0)) == [0.5, 0.5, 0.0]
    with pytest.raises(MotionError, match=r"base.cntr: no controls put the base at \(100.000, 0.000, yaw 0.00\): .*outside what its Limits"):
        bases.base_controls(motion, "base.cntr", (100.0, 0.0, 0.0))
    assert [c[1] for c in motion.calls] == ["base.cntr", "base.cntr"]   # asked under the base file


def test_a_base_control_of_two_dofs_is_refused(tmp_path):
    coupled = tmp_path / "coupled.cntr"
    coupled.write_text(BASE_FILE.read_text().replace('<DOF name="tiago/Y" value="1"/>',
                                                     '<DOF name="tiago/Y" value="1"/>\n    <DOF name="tiago/X3" value="0.5"/>'))
    with pytest.raises(ConfigError, match=r"coupled.cntr:\d+: <Control name=\"Y\">: a base pose is written"):
        bases.with_base(str(ARM_FILE), str(coupled), [0.5, 0.5, 0.0], str(tmp_path))


def test_a_control_file_the_client_cannot_read_is_named(tmp_path):
    with pytest.raises(ConfigError, match=r"nowhere.cntr: the client reads this control file \(the base is chosen for the step\)"):
        bases.moves_base(str(tmp_path / "nowhere.cntr"))
    broken = tmp_path / "broken.cntr"
    broken.write_text("<ControlSet><Control>")
    with pytest.raises(ConfigError, match=r"broken.cntr: the client reads this control file"):
        bases.with_base(str(broken), str(BASE_FILE), [0.5, 0.5, 0.0], str(tmp_path))


def test_a_base_the_controls_cannot_reach_is_refused_not_raised():
    # Beyond the base's Limits: ControlsOf says so, the candidate is refused with why.
    motion = ReachingMotion()

    def at_base(base):
        if base[0] > 3:
            raise MotionError("base.cntr: no controls put the base at (4.000, 0.000, yaw 0.00): the base: asked x y yaw 4 0 0, "
                              "outside what its Limits and controls reach")
        return standing(motion)(base)
    good, why = kept([(4.0, 0.5, 0.0), (1.4, 0.5, 0.0)], bases.reach_check(motion, 0, 15, at_base, lambda base: [CAN], 0.5))
    assert good == [(1.4, 0.5, 0.0)]
    assert why == ["(4.000, 0.500, yaw 0.00): base.cntr: no controls put the base at (4.000, 0.000, yaw 0.00): the base: asked x y "
                   "yaw 4 0 0, outside what its Limits and controls reach"]
