"""Every variant of the published configurations is read; bad input names file, line and what
was expected."""
import os

import pytest

from flextamp.config import read_config
from flextamp.errors import ConfigError

VARIANT = """<?xml version="1.0"?>
<Config>
  <Problemfiles>
    <pddldomain name="d.pddl"/> <pddlproblem name="p.pddl"/> <kautham name="k.xml"/>
    {directory}
    <graspit name=""/>
    <rviz name="tiago.rviz"/>
  </Problemfiles>
  <States><Initial>
    <!-- the cans -->
    <Object name="REDCAN" kthindex="3">0.8 0 0.9 0 0 1 0</Object>
    <!-- the robot -->
    <Robot name="TIAGO" controlfile="controls/base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>
    <!-- pick, attributes in another order -->
    <Pick object="REDCAN" region="COUNTERA" robot="TIAGO">
      <Obj>3</Obj> <Rob>0</Rob> <Link>14</Link> <!-- the tool link --> <Cont>controls/arm.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols>
      <Graspcontrols grasp="top">0.5 0.6</Graspcontrols>
    </Pick>
    <!-- move -->
    <Move region_to="COUNTERB" robot="TIAGO" region_from="COUNTERA">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <GoalControls>0.9 0.9 0.25</GoalControls> <InitControls>0.1 0.1 0</InitControls>
    </Move>
    <Place robot="TIAGO" region="COUNTERB" object="REDCAN">
      <Obj>3</Obj> <Rob>0</Rob> <Cont>controls/arm.cntr</Cont> <Regioncontrols>0.1 0.2</Regioncontrols>
      <Poseregion>-0.25 0.1 1.4 1.5 0.905 1 0 0 0 1 2 3 4 5</Poseregion>
    </Place>
  </Actions>
</Config>
"""


def files(folder):
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (folder / name).write_text("x")


@pytest.fixture
def variant(tmp_path):
    files(tmp_path)
    path = tmp_path / "config.xml"
    path.write_text(VARIANT.format(directory=""))
    return path


def test_every_published_variant_is_read(variant):
    c = read_config(str(variant))
    assert c.graspit == ""
    assert c.objects[0].kautham == "3" and c.robots[0].controls == [0.5, 0.5, 0.0]
    pick, move, place = c.actions
    assert pick.obj == "3" and pick.link == 14 and pick.grasps == [("top", [0.5, 0.6])]
    assert move.confs == [[0.1, 0.1, 0.0], [0.9, 0.9, 0.25]]          # Init before Goal, as written or not
    # the published files' orientation `1 0 0 0` is the axis-angle of <Initial>: no rotation
    assert place.pose_region == [-0.25, 0.1, 1.4, 1.5, 0.905, 0, 0, 0, 1]
    assert c.warnings == [f"{variant}:29: <Poseregion> has 14 numbers: the first nine are used (xmin xmax ymin ymax z ax ay az angle)"]


def test_a_short_pose_region_is_an_error(variant):
    variant.write_text(VARIANT.format(directory="").replace("0.905 1 0 0 0 1 2 3 4 5", "0.905 0 0"))
    with pytest.raises(ConfigError, match=r"config.xml:29: <Poseregion> needs 9 numbers \(xmin xmax ymin ymax z ax ay az angle\), has 7"):
        read_config(str(variant))


def test_directory_given_the_original_clients_way_is_found_inside_the_tree(tmp_path):
    """The original joins '/demos/...' to its package root: a file left inside a tree holding
    demos/ finds its files from any folder below the tree's root."""
    files(tmp_path / "tree" / "demos" / "OMPL_geo_demos" / "kitchen")
    config = tmp_path / "tree" / "demos" / "tamp" / "configs" / "config.xml"
    config.parent.mkdir(parents=True)
    config.write_text(VARIANT.format(directory='<directory name="/demos/OMPL_geo_demos/kitchen/"/>'))
    c = read_config(str(config))
    assert c.kautham == str(tmp_path / "tree" / "demos" / "OMPL_geo_demos" / "kitchen" / "k.xml")


def test_a_directory_found_nowhere_reports_the_places_tried(tmp_path):
    config = tmp_path / "a" / "config.xml"
    config.parent.mkdir()
    config.write_text(VARIANT.format(directory='<directory name="/demos/nowhere/"/>'))
    with pytest.raises(ConfigError) as e:
        read_config(str(config))
    text = str(e.value)
    assert f"{config}:5: <directory name=\"/demos/nowhere/\">" in text and "tried:" in text
    assert str(tmp_path / "a" / "demos" / "nowhere") in text and str(tmp_path / "demos" / "nowhere") in text


def test_a_misplaced_element_names_file_line_and_the_schema(variant):
    variant.write_text(VARIANT.format(directory="").replace('<rviz name="tiago.rviz"/>', '<viewer name="x"/>'))
    with pytest.raises(ConfigError, match=r"config.xml:7: Element Problemfiles has extra content: viewer "
                                          r"\(expected in <Problemfiles>: pddldomain, .*, graspit, rviz\)"):
        read_config(str(variant))
    variant.write_text(VARIANT.format(directory="").replace("<Rob>0</Rob> <Link>", "<Rob>first</Rob> <Link>"))
    with pytest.raises(ConfigError, match=r"config.xml:18: <Rob>: .*'first' \(expected an index"):
        read_config(str(variant))


def test_not_a_regular_file_says_what_it_is(tmp_path):
    with pytest.raises(ConfigError, match="is a directory, not a configuration file"):
        read_config(str(tmp_path))
    fifo = tmp_path / "fifo.xml"
    os.mkfifo(fifo)
    with pytest.raises(ConfigError, match="fifo.xml: is a FIFO, not a configuration file"):
        read_config(str(fifo))
    with pytest.raises(ConfigError, match="no such configuration file"):
        read_config(str(tmp_path / "none.xml"))


def test_a_problem_file_that_is_a_directory_says_so(variant, tmp_path):
    (tmp_path / "k.xml").unlink()
    (tmp_path / "k.xml").mkdir()
    with pytest.raises(ConfigError, match=r"config.xml:4: <kautham> names 'k.xml', which is a directory"):
        read_config(str(variant))


def test_a_file_missing_from_the_folder_found_is_named(tmp_path):
    files(tmp_path / "tree" / "demos" / "kitchen")
    (tmp_path / "tree" / "demos" / "kitchen" / "p.pddl").unlink()
    config = tmp_path / "tree" / "config.xml"
    config.write_text(VARIANT.format(directory='<directory name="/demos/kitchen/"/>'))
    with pytest.raises(ConfigError, match=rf"config.xml:4: <pddlproblem> names 'p.pddl', not found in {tmp_path}/tree/demos/kitchen$"):
        read_config(str(config))


def test_control_files_are_found_in_the_configurations_folder_first(variant, tmp_path):
    (tmp_path / "controls").mkdir()
    (tmp_path / "controls" / "base.cntr").write_text("<ControlSet/>")
    c = read_config(str(variant))
    assert c.robots[0].control_file == str(tmp_path / "controls" / "base.cntr")
    assert c.actions[0].control_file == "controls/arm.cntr"  # not there: left to the motion server's search
