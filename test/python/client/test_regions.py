"""The symbolic initial state against the geometric one (flextamp.regions): an object the PDDL
problem puts at a region must stand nearest the robot's base at that region (issue 25, item 3)."""
import dataclasses
import shutil

import pytest

from fake_motion import FakeMotion
from fake_planner import KITCHEN, FakePlanner
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.runner import TampRunner
from test_feedback import DEMO, PLAN

# The robot's base, by the controls that put it there: at counter A (arm_a.cntr) and at counter B (arm_b.cntr).
BASES = {("arm_a.cntr", (0.1, 0.2)): [0.25, 0.0, 0, 0, 0, 0, 1], ("arm_b.cntr", (0.1, 0.2)): [0.0, 0.85, 0, 0, 0, 0.7071, 0.7071],
         ("base.cntr", (0.5, 0.5, 0.0)): [0.25, 0.0, 0, 0, 0, 0, 1], ("base.cntr", (0.6, 0.6, 0.2)): [0.0, 0.85, 0, 0, 0, 0.7071, 0.7071]}


class Bases(FakeMotion):
    def __init__(self):
        super().__init__(controls={"base.cntr": 3, "arm_a.cntr": 2, "arm_b.cntr": 2})

    def robot_pose(self, robot):
        super().robot_pose(robot)
        return BASES.get((self.current, self.placed), self.base)


def write(tmp_path, red_at):
    shutil.copy(DEMO / "domain.pddl", tmp_path / "d.pddl")
    shutil.copy(DEMO / "redcan_a_to_b.pddl", tmp_path / "p.pddl")
    (tmp_path / "k.xml").write_text("<Problem/>")
    (tmp_path / "c.xml").write_text(f"""<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="redcan">{red_at} 0.905 0 0 1 0</Object>
    <Object name="GREENCAN" kthname="greencan">0.75 -0.3 0.905 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>
    <Pick robot="TIAGO" object="REDCAN" region="COUNTERA"><Obj>redcan</Obj><Rob>0</Rob><Link>15</Link><Cont>arm_a.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols><Graspconf grasp="top">0.3 0.4</Graspconf></Pick>
    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB"><Rob>0</Rob><Cont>base.cntr</Cont>
      <Conf>0.5 0.5 0</Conf><Conf>0.6 0.6 0.2</Conf></Move>
    <Place robot="TIAGO" object="REDCAN" region="COUNTERB"><Obj>redcan</Obj><Rob>0</Rob><Cont>arm_b.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols><Graspconf grasp="top">0.5 0.6</Graspconf></Place>
  </Actions>
</Config>
""")
    return read_config(str(tmp_path / "c.xml"))


# The problem's initial state as ff tells it (redcan_a_to_b.pddl).
DESCRIBED = dataclasses.replace(KITCHEN, initial=[["at", "tiago", "countera"], ["in", "redcan", "countera"],
                                                  ["in", "greencan", "countera"], ["handempty"]])


def run(config, motion):
    return TampRunner(config, motion, FakePlanner(PLAN, domain=DESCRIBED), log=lambda *_: None).run()


def test_an_object_at_another_region_than_the_problem_says_is_named_before_any_motion(tmp_path):
    motion = Bases()
    with pytest.raises(ConfigError, match=r"the initial state of .*c.xml disagrees with the PDDL problem .*p.pddl:\n"
                                          r"  .*c.xml:5: <Object name=\"REDCAN\"> stands at \(-0.15, 1.45, 0.905\), 0.62 m from the robot's "
                                          r"base at COUNTERB \(.*c.xml:\d+: <Place .*\) and 1.50 m from it at COUNTERA, where the PDDL "
                                          r"problem's \(in redcan countera\) puts it$"):
        run(write(tmp_path, "-0.15 1.45"), motion)
    assert not [c for c in motion.calls if c[0] in ("path", "ik")]


def test_objects_where_the_problem_says_plan(tmp_path):
    motion = Bases()
    motion.link_at[(0.3, 0.4)] = [0.8, -0.05, 1.0, 0, 0, 0, 1]
    assert len(run(write(tmp_path, "0.8 -0.05"), motion).segments) == 5
