"""Kautham's axis-angle rule against the table the motion core runs too
(test/data/axis_angle.txt, src/kautham_core/test/test_pose.cpp)."""
from pathlib import Path

import pytest

from flextamp.poses import quaternion_from_axis_angle

TABLE = Path(__file__).resolve().parents[2] / "data" / "axis_angle.txt"


def table():
    rows = [line.split() for line in TABLE.read_text().splitlines() if line.strip() and not line.startswith("#")]
    return [([float(x) for x in row[:4]], None if row[4:] == ["error"] else [float(x) for x in row[4:]]) for row in rows]


def test_the_table_is_whole():
    assert len(table()) == 13 and all(expected is None or len(expected) == 4 for _, expected in table())


@pytest.mark.parametrize("axis_angle, expected", table(), ids=lambda v: " ".join(f"{x:g}" for x in v) if v else "error")
def test_axis_angle_as_the_shared_table(axis_angle, expected):
    if expected is None:
        with pytest.raises(ValueError, match=r"the rotation axis \(.*\) is zero"):
            quaternion_from_axis_angle(*axis_angle)
    else:
        assert list(quaternion_from_axis_angle(*axis_angle)) == pytest.approx(expected, abs=1e-12)
