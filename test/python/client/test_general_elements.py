"""One action element for many ground actions (issue 21, item 4): attributes left out or PDDL
variables stand for any argument, the most specific element binds a step, an element for any
object takes the object's Kautham obstacle from <Initial> and grasps it by <Grasptransf>."""
import pytest

from fake_motion import FakeMotion
from fake_planner import FakePlanner
from flextamp.actions import HANDLERS
from flextamp.binding import bind, bound_steps
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.runner import TampRunner

CONFIG = """<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="redcan">0.8 0 0.9 0 0 1 0</Object>
    <Object name="GREENCAN" kthname="greencan">0.8 0 0.9 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="base.cntr">0.5 0.5 0</Robot>
  </Initial></States>
  <Actions>
{actions}
  </Actions>
</Config>
"""
ARM = "<Rob>0</Rob> <Link>15</Link> <Cont>arm.cntr</Cont> <Regioncontrols>0.1 0.2</Regioncontrols>"
TRANSFORM = '<Grasptransf grasp="around">0 0 0 0 0 0 1</Grasptransf>'
ANY_CAN = f'<Pick robot="TIAGO" object="?can" region="COUNTERA">{ARM} {TRANSFORM}</Pick>'
RED_ONLY = f'<Pick robot="TIAGO" object="REDCAN" region="COUNTERA"><Obj>redcan</Obj> {ARM} <Graspconf grasp="red">0.3 0.4</Graspconf></Pick>'


def config(tmp_path, *actions):
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (tmp_path / name).write_text("x")
    (tmp_path / "c.xml").write_text(CONFIG.format(actions="\n".join(actions)))
    return read_config(str(tmp_path / "c.xml"))


def run(c, plan):
    motion, planner = FakeMotion(), FakePlanner(plan)
    TampRunner(c, motion, planner, log=lambda *_: None).run()
    return motion, planner


@pytest.mark.parametrize("pick", [ANY_CAN, ANY_CAN.replace(' object="?can"', '')])
def test_an_element_for_any_object_binds_each_with_its_kautham_name(tmp_path, pick):
    c = config(tmp_path, pick)
    for can in ("REDCAN", "GREENCAN"):
        action, _ = bind(c, f"PICK TIAGO {can} COUNTERA", HANDLERS, {})
        assert action.line == 10 and action.obj == can.lower() and action.open_roles == ("object",)
    assert c.actions[0].obj is None   # the element itself is left as written


def test_the_most_specific_element_wins(tmp_path):
    c = config(tmp_path, ANY_CAN, RED_ONLY)
    assert bind(c, "PICK TIAGO REDCAN COUNTERA", HANDLERS, {})[0].line == 11
    assert bind(c, "PICK TIAGO GREENCAN COUNTERA", HANDLERS, {})[0].line == 10
    motion, planner = run(c, ["PICK TIAGO GREENCAN COUNTERA"])
    assert ("attach", 0, 15, "greencan") in motion.calls
    # ff is told every ground action the elements bind, the general one over the names in use
    assert {"PICK TIAGO REDCAN COUNTERA", "PICK TIAGO GREENCAN COUNTERA"} <= set(planner.requests[0]["allowed"])


def test_equally_specific_elements_are_an_error_naming_both_lines(tmp_path):
    c = config(tmp_path, ANY_CAN, ANY_CAN.replace('robot="TIAGO" object="?can"', 'robot="?r" object="GREENCAN"'))
    assert bind(c, "PICK TIAGO REDCAN COUNTERA", HANDLERS, {})[0].line == 10
    with pytest.raises(ConfigError, match="bound by more than one element, at lines 10, 11, each fixing 2 of its 3 arguments"):
        bind(c, "PICK TIAGO GREENCAN COUNTERA", HANDLERS, {})


def test_one_variable_twice_asks_for_one_argument_twice(tmp_path):
    handlers = dict(HANDLERS, swap=HANDLERS["move"].__mro__[1])   # the base handler: document order
    c = config(tmp_path, '<Swap a="?x" b="?x" c="K"><Rob>0</Rob><Cont>c</Cont></Swap>')
    assert bind(c, "SWAP P P K", handlers, {})[0].line == 10
    with pytest.raises(ConfigError, match="no action element <Swap> with arguments P Q K"):
        bind(c, "SWAP P Q K", handlers, {})
    assert bound_steps(c, handlers, {}, ["P", "Q"]) == ["SWAP P P K", "SWAP Q Q K", "SWAP K K K"]


def test_what_a_general_element_cannot_say_is_a_configuration_error(tmp_path):
    c = config(tmp_path, ANY_CAN.replace(TRANSFORM, "<Obj>redcan</Obj>"))
    with pytest.raises(ConfigError, match=r"c.xml:10: <Obj> of .*stands for any object, so <Obj> cannot name one"):
        bind(c, "PICK TIAGO REDCAN COUNTERA", HANDLERS, {})
    c = config(tmp_path, ANY_CAN)
    with pytest.raises(ConfigError, match=r'plan step .PICK TIAGO BLUECAN COUNTERA. names BLUECAN, which has no <Object name="BLUECAN"'):
        bind(c, "PICK TIAGO BLUECAN COUNTERA", HANDLERS, {})
    c = config(tmp_path, ANY_CAN.replace(TRANSFORM, '<Graspconf grasp="g">0.3 0.4</Graspconf>'))
    with pytest.raises(ConfigError, match=r"c.xml:10: <Graspconf> of .*stands for any object.*give <Grasptransf>"):
        run(c, ["PICK TIAGO REDCAN COUNTERA"])
    c = config(tmp_path, '<Move robot="TIAGO" region_from="?a" region_to="COUNTERB"><Rob>0</Rob><Cont>base.cntr</Cont>'
                         '<Conf>1 2 3</Conf><Conf>1 2 3</Conf></Move>')
    with pytest.raises(ConfigError, match="c.xml:10: <Move> leaves region_from open, and its two configurations are the robot's at two regions"):
        bind(c, "MOVE TIAGO COUNTERA COUNTERB", HANDLERS, {})


def test_a_link_named_in_a_general_element_is_resolved_for_every_step_it_serves(tmp_path):
    # binding gives each step a copy of the element: each is the one validated (its link's index)
    pick = ANY_CAN.replace("<Link>15</Link>", "<Link>arm_tool_link</Link>")
    place = ('<Place robot="TIAGO" object="?can" region="COUNTERB"><Rob>0</Rob><Cont>arm.cntr</Cont>'
             '<Regioncontrols>0.1 0.2</Regioncontrols><Graspconf grasp="around">0.3 0.4</Graspconf></Place>')
    motion, _ = run(config(tmp_path, pick, place), ["PICK TIAGO REDCAN COUNTERA", "PLACE TIAGO REDCAN COUNTERB",
                                                    "PICK TIAGO REDCAN COUNTERA"])
    assert [c for c in motion.calls if c[0] == "attach"] == [("attach", 0, 15, "redcan")] * 2
