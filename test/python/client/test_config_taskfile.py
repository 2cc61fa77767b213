"""The client's pure logic: configuration parsing (both tag variants), plan binding, task files."""
import os

import pytest

from flextamp.actions import HANDLERS
from flextamp.binding import bind
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.poses import compose, from_axis_angle_pose
from flextamp.taskfile import Segment, read_task, write_task

PAPER_STYLE = """<?xml version="1.0"?>
<Config>
  <Problemfiles>
    <pddldomain name="d.pddl"/> <pddlproblem name="p.pddl"/> <kautham name="k.xml"/>
  </Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="can">0.8 0 0.9 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="controls/base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>
    <Pick robot="TIAGO" object="REDCAN" region="COUNTERA">
      <Obj>can</Obj> <Rob>0</Rob> <Link>14</Link> <Cont>controls/arm.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols>
      <Graspconf grasp="lateral">0.3 0.4</Graspconf>
      <Graspcontrols grasp="top">0.5 0.6</Graspcontrols>
    </Pick>
    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <InitControls>0.1 0.1 0</InitControls> <GoalControls>0.9 0.9 0.25</GoalControls>
    </Move>
  </Actions>
</Config>
"""


@pytest.fixture
def config_file(tmp_path):
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (tmp_path / name).write_text("x")
    path = tmp_path / "config.xml"
    path.write_text(PAPER_STYLE)
    return path


def test_reads_states_actions_and_variants(config_file):
    c = read_config(str(config_file))
    assert c.kautham.endswith("k.xml")
    assert c.objects[0].kautham == "can" and c.objects[0].pose[0] == 0.8
    assert c.robots[0].controls == [0.5, 0.5, 0.0]
    pick, move = c.actions
    assert pick.kind == "pick" and list(pick.attributes.values()) == ["TIAGO", "REDCAN", "COUNTERA"]
    assert pick.grasps == [("lateral", [0.3, 0.4]), ("top", [0.5, 0.6])]
    assert pick.link == 14 and pick.obj == "can"
    assert move.confs == [[0.1, 0.1, 0.0], [0.9, 0.9, 0.25]]


def test_binding_is_case_insensitive_and_reverses_moves(config_file):
    c = read_config(str(config_file))
    assert bind(c, "pick tiago redcan countera", HANDLERS, {})[0].kind == "pick"
    back, _ = bind(c, "MOVE TIAGO COUNTERB COUNTERA", HANDLERS, {})
    assert back.confs == [[0.9, 0.9, 0.25], [0.1, 0.1, 0.0]]
    with pytest.raises(ConfigError, match="no action element <Place> with arguments TIAGO REDCAN COUNTERB"):
        bind(c, "PLACE TIAGO REDCAN COUNTERB", HANDLERS, {})


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("<Regioncontrols>", "<RegionControls>").replace("</Regioncontrols>", "</RegionControls>"), "config.xml:"),
    (lambda t: t.replace("0.3 0.4", "0.3 x"), "holds '0.3 x': expected finite numbers"),
    (lambda t: t.replace("0.3 0.4", "0.3 \u00ad" + "9" * 100), r"holds '0\.3 \?9{35}\.\.\.': expected"),  # short, printable
    (lambda t: t.replace("<Link>14</Link>", "<Link>4294967310</Link>"), r"config.xml:12: <Link> 4294967310: expected an index below 2\^31"),
    (lambda t: t.replace("0.3 0.4", "0.3 1e300"), "config.xml:14: <Graspconf> holds '0.3 1e300': expected finite numbers"),
    (lambda t: t.replace("0.3 0.4", "0.3 nan"), "config.xml:14: <Graspconf> holds '0.3 nan': expected finite numbers"),
    (lambda t: t.replace("<Obj>can</Obj>", "<Obj>can</Obj"), "malformed XML"),
    (lambda t: t.replace('name="k.xml"', 'name="none.xml"'), "<kautham> names 'none.xml', not found"),
    (lambda t: t.replace("0.8 0 0.9 0 0 1 0", "0.8 0 0.9"), "<Object> needs 7 numbers, has 3"),
    (lambda t: t.replace("0.8 0 0.9 0 0 1 0", "0.8 0 0.9 0 0 0 1"), 'config.xml:7: <Object name="REDCAN">: the rotation axis .0, 0, 0. is zero'),
])
def test_bad_configurations_name_file_and_line(config_file, edit, message):
    config_file.write_text(edit(PAPER_STYLE))
    with pytest.raises(ConfigError, match=message.replace("(", r"\(").replace("<", "<")):
        read_config(str(config_file))


def test_task_file_round_trip_and_atomic_write(tmp_path):
    out = tmp_path / "task.xml"
    out.write_text("previous")
    segments = [Segment("Transit", [[0.0, 1.0], [0.5, 1.5]]), Segment("Transfer", [[0.5, 1.5], [1.0, 2.0]], "can", 0, 14)]
    write_task(str(out), "/a/k.xml", [("can", [0.8, 0, 0.9, 0, 0, 1, 0])], segments)
    objects, back = read_task(str(out))
    assert objects == [("can", [0.8, 0, 0.9, 0, 0, 1, 0])]
    assert [s.kind for s in back] == ["Transit", "Transfer"]
    assert back[1].obj == "can" and back[1].link == 14 and back[1].rows == [[0.5, 1.5], [1.0, 2.0]]
    assert [p.name for p in tmp_path.iterdir()] == ["task.xml"]  # no temporary file left


def test_pose_composition():
    yaw90 = [0, 0, 0, 0, 0, 0.7071067811865476, 0.7071067811865476]
    moved = compose([1, 2, 3] + yaw90[3:], [1, 0, 0, 0, 0, 0, 1])
    assert moved[:3] == pytest.approx([1, 3, 3])
    assert from_axis_angle_pose([0, 0, 0, 0, 0, 1, 3.141592653589793])[3:] == pytest.approx([0, 0, 1, 0], abs=1e-9)


def test_task_file_destination_is_checked_before_planning(tmp_path):
    from flextamp.taskfile import check_destination
    check_destination(str(tmp_path / "task.xml"))
    with pytest.raises(ConfigError, match=r"--out .*/nowhere/task.xml: the folder .*/nowhere does not exist"):
        check_destination(str(tmp_path / "nowhere" / "task.xml"))
    with pytest.raises(ConfigError, match=r"--out .*: is a directory"):
        check_destination(str(tmp_path))
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(ConfigError, match=r"--out .*fifo: is a FIFO"):
        write_task(str(tmp_path / "fifo"), "/a/k.xml", [], [])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fifo"]  # nothing written beside it


@pytest.mark.parametrize("status, error, text", [
    ("input-error", "ConfigError", "/a/domain.pddl:6:19: predicate 'at' takes 2 argument(s), given 1 (the PDDL named by the configuration"),
    ("unsolvable", "TaskPlanningError", "the task planner found no plan for /a/p.pddl: proven unsolvable [unsolvable]"),
    ("time-limit", "TaskPlanningError", "no plan for /a/p.pddl: proven unsolvable [time-limit]"),
    ("internal-error", "TaskPlanningError", "[internal-error]"),
    ("busy", "ServerLost", "the task planner is busy: proven unsolvable"),
    ("", "TaskPlanningError", "[no status]"),
])
def test_a_failed_plan_is_classified_by_its_status_not_its_message(status, error, text):
    """Issue 20, item 5: PlanPDDL's status decides; a message that looks like a parse error does not."""
    from flextamp import errors
    message = "/a/domain.pddl:6:19: predicate 'at' takes 2 argument(s), given 1" if status == "input-error" else "proven unsolvable"
    e = errors.planning_failure(status, message, "/a/p.pddl")
    assert type(e) is getattr(errors, error) and text in str(e)
    assert type(errors.planning_failure("unsolvable", "/a/domain.pddl:6:19: looks like a parse error", "/a/p.pddl")) is errors.TaskPlanningError


# Entities (issue 24, items 4 and 14): none is read, whichever kind, and the refusal names the cause.
EXTERNAL_GENERAL = '<!DOCTYPE Config [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
BILLION_LAUGHS = ('<!DOCTYPE Config [<!ENTITY a "aaaaaaaaaa">' + "".join(
    f'<!ENTITY {n} "{("&" + p + ";") * 10}">' for p, n in zip("abcdefgh", "bcdefghi")) + "]>\n")


def external_parameter(tmp_path):
    """The DTD defines an entity from another file, reached through a parameter entity."""
    (tmp_path / "evil.dtd").write_text('<!ENTITY % f SYSTEM "file:///etc/passwd"><!ENTITY % e "<!ENTITY x \'%f;\'>"> %e;')
    return f'<!DOCTYPE Config [<!ENTITY % p SYSTEM "file://{tmp_path}/evil.dtd"> %p;]>\n'


@pytest.mark.parametrize("doctype", ["general", "parameter", "laughs"])
def test_entities_are_not_read_and_the_refusal_names_them(config_file, tmp_path, doctype):
    declaration = {"general": EXTERNAL_GENERAL, "laughs": BILLION_LAUGHS}.get(doctype) or external_parameter(tmp_path)
    use = "&i;" if doctype == "laughs" else "&x;"
    text = PAPER_STYLE.replace('<?xml version="1.0"?>\n', '<?xml version="1.0"?>\n' + declaration)
    config_file.write_text(text.replace('kthname="can"', f'kthname="{use}"'))
    with pytest.raises(ConfigError) as e:
        read_config(str(config_file))
    assert str(e.value).startswith(f"{config_file}:2: declares an entity (<!ENTITY ...>)")
    assert "root:" not in str(e.value)


def test_an_output_that_is_an_input_is_refused(tmp_path):
    from flextamp.taskfile import check_not_an_input
    config = tmp_path / "config.xml"
    config.write_text("x")
    os.link(config, tmp_path / "hard.xml")
    for same in (config, tmp_path / "." / "config.xml", tmp_path / "hard.xml"):
        with pytest.raises(ConfigError, match=rf"--out: {same} is {config}, an input of the run: it would be overwritten"):
            check_not_an_input(str(same), [str(config)], "an input of the run")
    check_not_an_input(str(tmp_path / "task.xml"), [str(config)], "an input of the run")


def test_a_folder_that_takes_no_new_file_is_refused_before_planning():
    from flextamp.taskfile import check_destination
    with pytest.raises(ConfigError, match=r"--out /proc/task.xml: cannot write in /proc: "):
        check_destination("/proc/task.xml")  # as root too: permissions alone would say yes


def test_a_failed_write_says_which_file_and_why_and_leaves_nothing(tmp_path, monkeypatch):
    from flextamp.errors import OutputError
    from flextamp.taskfile import write_whole

    def full(*_):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "replace", full)
    with pytest.raises(OutputError, match=r"the report .*t.json: No space left on device"):
        write_whole(str(tmp_path / "t.json"), b"{}", "the report")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_files_written_have_the_umasks_mode(tmp_path, umask, mode):
    from flextamp.taskfile import write_whole
    previous = os.umask(umask)
    try:
        write_whole(str(tmp_path / "task.xml"), b"<Task/>")
    finally:
        os.umask(previous)
    assert (tmp_path / "task.xml").stat().st_mode & 0o777 == mode
