"""The task file's schema (flextamp/task_file.rng) against the client's writer and reader; the
motion core's writer and reader against both: src/kautham_core/test/test_task_file.cpp runs this
reader and writer on what the core writes, and reads their output back to the last bit."""
import math
from pathlib import Path

import pytest
from lxml import etree

from flextamp.errors import ConfigError
from flextamp.taskfile import SCHEMA, Segment, read_task, write_task

DATA = Path(__file__).resolve().parents[2] / "data" / "task"
# Doubles that a writer or reader short of full precision changes (as the core's test).
AWKWARD = [0.1, 1 / 3, math.pi, -0.0, 1e-300, 5e-324, 1.7976931348623157e308, 123456789.123456789, -2.5e-7,
           0.25000199675559998, 1e16, 1e-5, 100.0]


def valid(path):
    schema = etree.RelaxNG(etree.parse(SCHEMA))
    return schema.validate(etree.parse(str(path))), str(schema.error_log)


def bits(values):
    return [v.hex() for v in values]


def test_what_the_client_writes_is_valid_and_reads_back_to_the_last_bit(tmp_path):
    objects = [('can "A" & <b>', [0.1, -1 / 3, 0.905, 0, 0, 1, math.pi / 3])]
    segments = [Segment("Transit", [AWKWARD, AWKWARD[::-1]]), Segment("Transfer", [AWKWARD], 'can "A" & <b>', 1, 14)]
    out = tmp_path / "task.xml"
    write_task(str(out), "/a/kitchen.xml", objects, segments)
    assert valid(out) == (True, "")
    back_objects, back = read_task(str(out))
    assert [(name, bits(pose)) for name, pose in back_objects] == [(name, bits(map(float, pose))) for name, pose in objects]
    assert [(s.kind, s.obj, s.robot, s.link, [bits(r) for r in s.rows]) for s in back] == \
           [(s.kind, s.obj, s.robot, s.link, [bits(r) for r in s.rows]) for s in segments]
    assert etree.parse(str(out)).getroot().get("name") == "kitchen.xml"


@pytest.mark.parametrize("name", ["golden_task.xml", "redcan_a_to_b.xml"])
def test_the_shipped_task_files_are_valid(name):
    assert valid(DATA / name) == (True, "")


REFUSED = sorted((DATA / "refused").glob("*.xml"))


def test_every_refused_file_is_here():
    assert len(REFUSED) == 13  # as the core's RefusesWhatTheClientRefuses


@pytest.mark.parametrize("path", REFUSED, ids=lambda p: p.stem)
def test_refused_by_the_reader_naming_the_file(path):
    with pytest.raises(ConfigError, match=f"^{path}(:[0-9]+)?: <"):
        read_task(str(path))


@pytest.mark.parametrize("path", [p for p in REFUSED if p.stem not in ("conf_beyond_a_double", "conf_infinite")], ids=lambda p: p.stem)
def test_refused_by_the_schema(path):
    """1e400 and INF are xsd:double, not finite: the readers refuse them."""
    assert not valid(path)[0]


def test_a_reader_error_says_what_was_expected():
    with pytest.raises(ConfigError, match=r"object_with_six_numbers.xml:2: <Object>: .*expected an attribute object and 7 finite numbers"):
        read_task(str(DATA / "refused" / "object_with_six_numbers.xml"))
    with pytest.raises(ConfigError, match=r"unknown_element.xml:3: <Pause>: Did not expect element Pause there: not a task file \(expected "
                                          r"an optional <Initialstate>, then <Transit> and <Transfer> elements"):
        read_task(str(DATA / "refused" / "unknown_element.xml"))
    with pytest.raises(ConfigError, match="nothing.xml: no such task file"):
        read_task(str(DATA / "nothing.xml"))
