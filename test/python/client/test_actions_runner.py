"""The runner and the action handlers on a fake motion server: validation before any motion,
plug-in handlers, Pick's grasp sources and reach check, and the server's refusals reported as
configuration errors at their line."""
import math

import pytest

from fake_motion import FakeMotion
from fake_planner import FakePlanner
from flextamp import actions
from flextamp.actions import ActionHandler, StepReport
from flextamp.config import read_config
from flextamp.errors import ConfigError, StepFailure
from flextamp.pddl import Domain
from flextamp.runner import TampRunner
from flextamp.taskfile import Segment

DOMAIN = """(define (domain kitchen) (:requirements :strips :typing) (:types obstacle robot location)
  (:predicates (at ?r - robot ?l - location) (holding ?r - robot ?o - obstacle) (in ?o - obstacle ?l - location))
  (:action move :parameters (?rob - robot ?from ?to - location) :precondition (at ?rob ?from) :effect (at ?rob ?to))
  (:action pick :parameters (?rob - robot ?obs - obstacle ?from - location) :precondition (in ?obs ?from) :effect (holding ?rob ?obs))
  (:action wave :parameters (?rob - robot ?l - location) :precondition (at ?rob ?l) :effect (at ?rob ?l)))
"""
# DOMAIN as ff describes it.
DESCRIBED = Domain(actions={"move": [("rob", "robot"), ("from", "location"), ("to", "location")],
                            "pick": [("rob", "robot"), ("obs", "obstacle"), ("from", "location")],
                            "wave": [("rob", "robot"), ("l", "location")]},
                   predicates={"at": 2, "holding": 2, "in": 2})

PICK = """<Pick robot="TIAGO" object="REDCAN" region="COUNTERA">
      <Obj>{obj}</Obj> <Rob>{rob}</Rob> <Link>{link}</Link> <Cont>arm.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols>
      {grasp}
    </Pick>"""


def write(tmp_path, pick="", extra="", robot_controls="0.5 0.5 0", kthname="redcan"):
    for name, text in (("d.pddl", DOMAIN), ("p.pddl", "(define (problem p) (:domain kitchen) (:init) (:goal (and)))"), ("k.xml", "<Problem/>")):
        (tmp_path / name).write_text(text)
    (tmp_path / "c.xml").write_text(f"""<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="{kthname}">0.8 0 0.9 0 0 1 0</Object>
    <Robot name="TIAGO" controlfile="base.cntr">{robot_controls}</Robot>
  </Initial></States>
  <Actions>
    {pick}
    {extra}
  </Actions>
</Config>
""")
    return read_config(str(tmp_path / "c.xml"))


def pick(obj="redcan", rob=0, link=15, grasp='<Graspconf grasp="lateral">0.3 0.4</Graspconf>'):
    return PICK.format(obj=obj, rob=rob, link=link, grasp=grasp)


def runner(config, plan, motion=None, handlers=None, motion_planner=None):
    return TampRunner(config, motion or FakeMotion(), FakePlanner(plan, domain=DESCRIBED), log=lambda *_: None, handlers=handlers,
                      motion_planner=motion_planner)


def test_pick_plans_transit_then_transfer_with_the_link_of_the_element(tmp_path):
    motion = FakeMotion()
    result = runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert [s.kind for s in result.segments] == ["Transit", "Transfer"]
    assert ("attach", 0, 15, "redcan") in motion.calls


def test_obstacles_by_index_kthindex_and_obj(tmp_path):
    config = write(tmp_path, pick(obj="1"), kthname="x")
    config.objects[0].kautham = "2"     # as read from kthindex="2"
    motion = FakeMotion()
    result = runner(config, ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert result.objects[0][0] == "greencan"
    assert ("attach", 0, 15, "redcan") in motion.calls


class Wave(ActionHandler):
    """The test's own action type: a no-op move of the base, recorded."""
    roles = ("robot", "region")
    validated, planned = [], []

    def validate(self):
        Wave.validated.append(self.step.text)

    def plan(self):
        Wave.planned.append(self.step.text)
        self.run.segments.append(Segment("Transit", [[0.5, 0.5, 0], [0.5, 0.5, 0]]))
        return StepReport("waved", 0.0, 2)


def test_a_handler_of_the_tests_own_is_validated_before_any_plan_and_planned(tmp_path):
    handlers = dict(actions.HANDLERS)
    handlers["wave"] = Wave
    Wave.validated, Wave.planned = [], []
    config = write(tmp_path, pick(), extra='<Wave region="COUNTERA" robot="TIAGO"><Rob>0</Rob><Cont>base.cntr</Cont></Wave>')
    motion = FakeMotion()
    result = runner(config, ["WAVE TIAGO COUNTERA", "PICK TIAGO REDCAN COUNTERA"], motion, handlers).run()
    assert Wave.validated == ["WAVE TIAGO COUNTERA"] and Wave.planned == ["WAVE TIAGO COUNTERA"]
    assert len(result.segments) == 3 and result.reports[0].choice == "waved"


def test_register_adds_an_action_type(tmp_path):
    saved = dict(actions.HANDLERS)
    try:
        actions.register("Wave", Wave)
        assert actions.HANDLERS["wave"] is Wave
    finally:
        actions.HANDLERS.clear()
        actions.HANDLERS.update(saved)


def test_unknown_action_tag_is_found_before_any_motion(tmp_path):
    config = write(tmp_path, pick(), extra='<Serve robot="TIAGO" region="COUNTERA"><Rob>0</Rob><Cont>base.cntr</Cont></Serve>')
    motion = FakeMotion()
    with pytest.raises(ConfigError, match="no action type 'serve' is registered"):
        runner(config, ["PICK TIAGO REDCAN COUNTERA", "SERVE TIAGO COUNTERA"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]


def test_a_later_steps_bad_element_is_found_before_any_motion(tmp_path):
    extra = '<Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB"><Rob>0</Rob><Cont>base.cntr</Cont><Conf>0 0 0</Conf></Move>'
    motion = FakeMotion()
    with pytest.raises(ConfigError, match=r"c.xml:\d+: <Move .*needs two configurations"):
        runner(write(tmp_path, pick(), extra=extra), ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERB"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]


def test_pick_pose_without_transform_grasps_from_geometry_which_needs_get_shapes(tmp_path):
    config = write(tmp_path, pick(grasp="<Pose>0.8 0 0.9 0 0 1 0</Pose>"))
    with pytest.raises(ConfigError, match=r"c.xml:\d+: <Pick .*: no <Graspconf> or <Grasptransf>, so its grasps are computed from the "
                                          r"geometry .*: the motion server has no /kautham_node/GetShapes"):
        runner(config, ["PICK TIAGO REDCAN COUNTERA"]).run()


# The base away from the origin and turned a quarter turn: a world-frame <Pose> must not move with it.
BASE_AWAY = [3.0, 2.0, 0.1, 0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)]


def test_pick_pose_is_the_object_pose_in_the_world_composed_with_each_transform(tmp_path):
    # x y z ax ay az angle, as <Initial> writes it: the published files copy the object's pose
    grasp = '<Pose>0.5 0 0.9 0 0 1 0</Pose> <Grasptransf grasp="top">0 0 0.25 0 0 0 1</Grasptransf>'
    motion = FakeMotion()
    motion.base = BASE_AWAY
    motion.link_at[(0.5, 0.5)] = [0.5, 0.0, 1.15, 0, 0, 0, 1]   # where the IK solution puts the link
    runner(write(tmp_path, pick(grasp=grasp)), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    # the object at 0.5 0 0.9 in the world, the gripper 0.25 above it, link 15
    assert [c for c in motion.calls if c[0] == "ik"] == [("ik", 15, (0.5, 0.0, 1.15, 0.0, 0.0, 0.0, 1.0))]


def test_pick_pose_orientation_is_axis_angle(tmp_path):
    # a quarter turn about z: the transform's x offset turns into y
    grasp = '<Pose>0.5 0 0.9 0 0 1 1.5707963267948966</Pose> <Grasptransf grasp="side">-0.2 0 0 0 0 0 1</Grasptransf>'
    motion = FakeMotion()
    motion.link_at[(0.5, 0.5)] = [0.5, -0.2, 0.9, 0, 0, 0.70710678, 0.70710678]
    runner(write(tmp_path, pick(grasp=grasp)), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    (_, _, target), = [c for c in motion.calls if c[0] == "ik"]
    assert target[:3] == pytest.approx((0.5, -0.2, 0.9)) and target[3:] == pytest.approx((0, 0, 0.707107, 0.707107))


def test_a_pose_with_a_zero_axis_is_refused_at_its_line(tmp_path):
    with pytest.raises(ConfigError, match=r"c.xml:12: <Pose>: the rotation axis \(0, 0, 0\) is zero"):
        write(tmp_path, pick(grasp='<Pose>0.5 0 0.9 0 0 0 1</Pose> <Grasptransf grasp="top">0 0 0.25 0 0 0 1</Grasptransf>'))


PLACE = """<Place robot="TIAGO" object="REDCAN" region="COUNTERB">
      <Obj>redcan</Obj> <Rob>0</Rob> <Cont>arm.cntr</Cont> <Regioncontrols>0.1 0.2</Regioncontrols>
      <Poseregion>-0.25 0.1 1.4 1.5 0.905 0 0 1 1.5707963267948966</Poseregion>
    </Place>"""


def test_place_pose_region_is_sampled_in_the_world(tmp_path):
    grasp = '<Graspconf grasp="top">0.3 0.4</Graspconf> <Grasptransf grasp="top">0 0 0.25 0 0 0 1</Grasptransf>'
    motion = FakeMotion()
    motion.base = BASE_AWAY
    motion.link_at[(0.3, 0.4)] = [0.8, 0.0, 1.15, 0, 0, 0, 1]   # the grasp holds the can as its transform says
    runner(write(tmp_path, pick(grasp=grasp), extra=PLACE), ["PICK TIAGO REDCAN COUNTERA", "PLACE TIAGO REDCAN COUNTERB"], motion).run()
    targets = [c[2] for c in motion.calls if c[0] == "ik"]
    assert targets, "the placement is found by IK"
    for x, y, z, *q in targets:   # the box in the world, the gripper 0.25 above the can, turned with it
        assert -0.25 <= x <= 0.1 and 1.4 <= y <= 1.5 and z == pytest.approx(1.155)
        assert q == pytest.approx([0, 0, 0.707107, 0.707107])


def test_a_grasp_configuration_whose_gripper_is_off_the_object_is_refused_with_the_distance(tmp_path):
    # issue 25: the demo's cans swapped, the lateral grasp's gripper 0.36 m from the can it picks
    motion = FakeMotion()
    motion.link_at[(0.3, 0.4)] = [1.16, 0.0, 0.9, 0, 0, 0, 1]
    motion.gap_at[(0.3, 0.4)] = 0.331
    with pytest.raises(StepFailure, match=r"lateral: does not hold the object: the gripper \(link 15 and the links below it\) "
                                          r"is 0.331 m from the object 'redcan' \(its extent; at most 0.01 m to hold it\)"):
        runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert not [c for c in motion.calls if c[0] == "attach"]


def test_a_grasp_found_by_ik_that_does_not_hold_the_object_is_refused(tmp_path):
    grasp = '<Grasptransf grasp="far">0 0 0.6 0 0 0 1</Grasptransf>'   # a transform half a metre above the can
    motion = FakeMotion()
    motion.link_at[(0.5, 0.5)] = [0.8, 0.0, 1.5, 0, 0, 0, 1]
    motion.gap_at[(0.5, 0.5)] = 0.49
    with pytest.raises(StepFailure, match=r"far: does not hold the object: the gripper .* is 0.490 m from the object 'redcan'"):
        runner(write(tmp_path, pick(grasp=grasp)), ["PICK TIAGO REDCAN COUNTERA"], motion).run()


def test_the_place_uses_the_transform_measured_at_the_grasp(tmp_path):
    # a Graspconf with no Grasptransf: the link 0.2 m behind the can, turned a quarter turn
    motion = FakeMotion()
    motion.link_at[(0.3, 0.4)] = [0.6, 0.0, 0.9, 0, 0, 0.70710678, 0.70710678]
    place = PLACE.replace("<Poseregion>-0.25 0.1 1.4 1.5 0.905 0 0 1 1.5707963267948966</Poseregion>", "<Pose>0 1.5 0.905 0 0 1 0</Pose>")
    runner(write(tmp_path, pick(), extra=place), ["PICK TIAGO REDCAN COUNTERA", "PLACE TIAGO REDCAN COUNTERB"], motion).run()
    (_, _, target), = [c for c in motion.calls if c[0] == "ik"]
    assert target == pytest.approx((-0.2, 1.5, 0.905, 0, 0, 0.707107, 0.707107), abs=1e-6)


def test_a_grasp_configuration_is_checked_against_its_transform_when_known(tmp_path):
    grasp = '<Graspconf grasp="top">0.3 0.4</Graspconf> <Grasptransf grasp="top">0 0 0.25 0 0 0 1</Grasptransf>'
    motion = FakeMotion()
    motion.link_at[(0.3, 0.4)] = [0.8, 0.0, 0.9, 0, 0, 0, 1]    # at the can's origin, not 0.25 above
    with pytest.raises(StepFailure, match=r"the link is 0.250 m and .* rad from object pose ∘ Grasptransf 'top'"):
        runner(write(tmp_path, pick(grasp=grasp)), ["PICK TIAGO REDCAN COUNTERA"], motion).run()


@pytest.mark.parametrize("edit, message", [
    (dict(kthname="bluecan"), r"c.xml:5: <Object name=\"REDCAN\">: no obstacle 'bluecan' in .*k.xml"),
    (dict(robot_controls="0.5 0.5"), r"c.xml:6: <Robot name=\"TIAGO\">: CheckCollision: config has 2"),
    (dict(pick=pick(link=99)), r"c.xml:\d+: <Pick .*> <Link>99</Link>: GetLinkPose: robot tiago has no link '99'"),
    (dict(pick=pick(link="arm_tol_link")), r"c.xml:\d+: <Pick .*> <Link>arm_tol_link</Link>: GetLinkPose: robot tiago has no link "
                                            r"'arm_tol_link' \(its links, by index: 15 arm_tool_link\)"),
    (dict(pick=pick(rob=5)), r"c.xml:\d+: <Pick .*> <Rob>5</Rob>: GetRobotPos: no robot 5"),
    (dict(pick=pick().replace("arm.cntr", "nothing.cntr")), r"c.xml:\d+: <Pick .*> <Cont>: SetRobControlsNoQuery: cannot open"),
])
def test_what_the_server_refuses_is_a_configuration_error_at_its_line(tmp_path, edit, message):
    config = write(tmp_path, **{"pick": pick(), **edit})
    motion = FakeMotion()
    with pytest.raises(ConfigError, match=message):
        runner(config, ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]


def test_another_motion_planner_is_set_after_the_problem_opens_and_an_unknown_one_refused(tmp_path):
    motion = FakeMotion()
    runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], motion, motion_planner="omplPRM").run()
    names = [c[0] for c in motion.calls]
    assert names.index("open") < names.index("planner") < names.index("path")
    assert ("planner", "omplPRM") in motion.calls
    with pytest.raises(ConfigError, match=r"--motion-planner RRT: SetPlannerByName: unknown planner 'RRT'"):
        runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], FakeMotion(), motion_planner="RRT").run()


def test_an_object_pose_the_server_refuses_is_a_configuration_error_at_its_line(tmp_path):
    motion = FakeMotion()
    motion.refusals["SetObstaclePos"] = "SetObstaclePos: the pose is outside the obstacle's limits"
    with pytest.raises(ConfigError, match=r"c.xml:5: <Object name=\"REDCAN\">: SetObstaclePos: the pose is outside"):
        runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], motion).run()


def test_an_action_module_that_cannot_be_loaded_is_named(tmp_path):
    with pytest.raises(ConfigError, match=r"--actions .*none.py: no such file"):
        actions.load(str(tmp_path / "none.py"))
    (tmp_path / "broken.py").write_text("import nothing_of_the_kind\n")
    with pytest.raises(ConfigError, match=r"--actions .*broken.py: cannot load it: ModuleNotFoundError"):
        actions.load(str(tmp_path / "broken.py"))
    (tmp_path / "wave.py").write_text("from flextamp.actions import ActionHandler, register\nregister('wave2', ActionHandler)\n")
    try:
        actions.load(str(tmp_path / "wave.py"))
        assert actions.HANDLERS["wave2"] is ActionHandler
    finally:
        del actions.HANDLERS["wave2"]


def test_region_controls_in_collision_are_a_configuration_error_naming_the_pair(tmp_path):
    # issue 25, item 11: every motion of the step starts there; the run used to replan and exit 1
    motion = FakeMotion()
    motion.collisions[(0.1, 0.2)] = ("tiago/arm_4_link collides with counterA", "counterA")
    with pytest.raises(ConfigError, match=r"c.xml:11: <Regioncontrols> of .*c.xml:9: <Pick robot=\"TIAGO\" object=\"REDCAN\" "
                                          r"region=\"COUNTERA\">: the robot's configuration at the region is in collision: "
                                          r"tiago/arm_4_link collides with counterA"):
        runner(write(tmp_path, pick()), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]


def test_link_by_name_attaches_by_its_index(tmp_path):
    # issue 25, item 9
    motion = FakeMotion()
    runner(write(tmp_path, pick(link="arm_tool_link")), ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert ("attach", 0, 15, "redcan") in motion.calls


def test_a_configuration_left_out_needs_a_server_that_computes_controls(tmp_path):
    """Issue 21, item 3: without <Regioncontrols> (or a Move's <Conf>) the configuration is the
    server's ControlsOf; Kautham's own server has none: a configuration error before any motion."""
    without = write(tmp_path, PICK.format(obj="redcan", rob=0, link=15, grasp='<Grasptransf grasp="top">0 0 0.2 0 0 0 1</Grasptransf>')
                    .replace("<Regioncontrols>0.1 0.2</Regioncontrols>", ""))
    motion = FakeMotion()
    with pytest.raises(ConfigError, match=r"c.xml:\d+: <Pick .*>: no <Regioncontrols>, so the robot's configuration is computed by the "
                                          r"motion server's ControlsOf, which it does not offer"):
        runner(without, ["PICK TIAGO REDCAN COUNTERA"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]
    move = write(tmp_path, pick(), extra='<Move robot="TIAGO"><Rob>0</Rob><Cont>base.cntr</Cont></Move>')
    with pytest.raises(ConfigError, match=r"c.xml:\d+: <Move robot=\"TIAGO\">: no <Conf>, so the robot's configuration"):
        runner(move, ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERB"], FakeMotion()).run()


def test_a_failure_of_the_step_a_move_samples_for_is_the_moves(tmp_path):
    """Issue 21, item 3: what the step after a Move without <Conf> cannot give for the sampling (no
    grasp fits, no room on the support) fails the Move itself, at its own index: the search backs
    up from the Move, and a replan keeps the steps before it, not the Move."""
    from types import SimpleNamespace

    from flextamp.actions import Step
    from flextamp.actions.move import Move
    config = write(tmp_path, pick(), extra='<Move robot="TIAGO"><Rob>0</Rob><Cont>base.cntr</Cont></Move>')
    move = Move(runner(config, []), Step(1, "MOVE TIAGO COUNTERA COUNTERB", ["TIAGO", "COUNTERA", "COUNTERB"]), config.actions[1])
    place = SimpleNamespace(step=Step(2, "PLACE TIAGO REDCAN COUNTERB", []))

    def no_room():
        raise StepFailure(2, "PLACE TIAGO REDCAN COUNTERB", [("support", "no room for 'redcan' on counterB")])
    with pytest.raises(StepFailure) as failed:
        move._for_target(place, no_room)
    assert failed.value.index == 1 and failed.value.step == "MOVE TIAGO COUNTERA COUNTERB"
    assert [str(t) for t in failed.value.tried] == ["bases for PLACE TIAGO REDCAN COUNTERB: support: no room for 'redcan' on counterB"]


@pytest.mark.parametrize("child, why", [("<Obj>redcan</Obj>", "a Move carries what the Pick before it took"),
                                        ("<Link>15</Link>", "a Move grasps nothing; <Link> belongs to the Pick"),
                                        ("<Regioncontrols>0.1 0.2 0.3</Regioncontrols>", "a Move's configurations are its two <Conf>"),
                                        ("<Poseregion>0 1 0 1 0.9 0 0 1 0</Poseregion>", "a Move puts nothing down")])
def test_a_move_refuses_what_it_would_ignore(tmp_path, child, why):
    extra = f'<Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB"><Rob>0</Rob><Cont>base.cntr</Cont>{child}' \
            '<Conf>0 0 0</Conf><Conf>1 1 1</Conf></Move>'
    motion = FakeMotion()
    with pytest.raises(ConfigError, match=rf"c.xml:\d+: <\w+> of .*<Move .*>: {why}"):
        runner(write(tmp_path, pick(), extra=extra), ["PICK TIAGO REDCAN COUNTERA", "MOVE TIAGO COUNTERA COUNTERB"], motion).run()
    assert not [c for c in motion.calls if c[0] == "path"]
