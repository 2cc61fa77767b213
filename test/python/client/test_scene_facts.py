"""Facts from the scene (issue 21, item 5): the initial facts <Facts> maps, computed from the poses
of <Initial> and the regions' extents, sent to the task planner as facts of the initial state, a
given fact the scene contradicts warned about at its line, and the merged problem written whole."""
import dataclasses
import os
import re
import subprocess
import sys

import pytest

from fake_motion import FakeMotion
from fake_planner import KITCHEN, FakePlanner
from flextamp.config import read_config
from flextamp.errors import ConfigError
from flextamp.runner import TampRunner
from flextamp.scene_facts import geometric_facts

PROBLEM = """; two cans on counter A, one on the other
(define (problem p) (:domain kitchen)
  (:objects tiago - robot redcan greencan bluecan - obstacle countera counterb - location)
  (:init (at tiago countera)
         (in redcan counterb))
  (:goal (in redcan counterb)))
"""
DOMAIN = dataclasses.replace(KITCHEN, predicates=dict(KITCHEN.predicates, on=2, clear=1),
                             initial=[["at", "tiago", "countera"], ["in", "redcan", "counterb"]])
CONFIG = """<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <States><Initial>
    <Object name="REDCAN" kthname="redcan">0.8 0 0.9 0 0 1 0</Object>
    <Object name="GREENCAN" kthname="greencan">0.81 0.01 1.0 0 0 1 0</Object>
    <Object name="BLUECAN" kthname="greencan">3 3 0.9 0 0 1 0</Object>
  </Initial></States>
  <Actions>
    <Pick robot="TIAGO" object="REDCAN" region="COUNTERA"><Obj>redcan</Obj><Rob>0</Rob><Link>15</Link><Cont>arm.cntr</Cont>
      <Regioncontrols>0.1 0.2</Regioncontrols><Graspconf>0.3 0.4</Graspconf></Pick>
  </Actions>
  {facts}
</Config>
"""
FACTS = """<Facts in="in" on="on" clear="clear" handempty="handempty">
    <Region name="COUNTERA">0.7 1.3 -0.6 0.6</Region>
    <Region name="COUNTERB">-0.6 0.6 1.3 1.9</Region>
  </Facts>"""


def config(tmp_path, facts=FACTS):
    for name, text in (("d.pddl", "x"), ("p.pddl", PROBLEM), ("k.xml", "x")):
        (tmp_path / name).write_text(text)
    (tmp_path / "c.xml").write_text(CONFIG.format(facts=facts))
    return read_config(str(tmp_path / "c.xml"))


def run(c, domain=DOMAIN, **options):
    logged, planner = [], FakePlanner(["PICK TIAGO REDCAN COUNTERA"], domain=domain)
    TampRunner(c, FakeMotion(), planner, log=logged.append, **options).run()
    return planner, logged


def test_the_scene_decides_in_on_clear_and_handempty(tmp_path):
    c = config(tmp_path)
    assert sorted(geometric_facts(c.facts, c.objects)) == sorted([
        ("in", "redcan", "countera"), ("in", "greencan", "countera"),   # BLUECAN is in no region
        ("on", "greencan", "redcan"), ("clear", "greencan"), ("clear", "bluecan"), ("handempty",)])


def test_what_the_scene_adds_is_a_fact_of_the_initial_state_and_a_contradiction_is_warned_at_its_line(tmp_path):
    planner, logged = run(config(tmp_path))
    sent = planner.requests[0]["facts"]
    assert (0, "(IN REDCAN COUNTERA)") in sent and (0, "(HANDEMPTY)") in sent and (0, "(ON GREENCAN REDCAN)") in sent
    assert all(step == 0 for step, _ in sent) and len(sent) == 6
    warning, = [line for line in logged if line.startswith("warning")]
    assert f"{tmp_path}/p.pddl:5: (IN REDCAN COUNTERB) is in :init, and the scene contradicts it" in warning
    assert "the scene has (IN REDCAN COUNTERA)" in warning


def test_only_the_mapped_relations_are_computed(tmp_path):
    planner, logged = run(config(tmp_path, '<Facts handempty="handempty"/>'))
    assert planner.requests[0]["facts"] == [(0, "(HANDEMPTY)")] and not [w for w in logged if w.startswith("warning")]
    planner, _ = run(config(tmp_path, ""))
    assert planner.requests[0]["facts"] == []


def test_the_merged_problem_is_written_and_the_users_left_alone(tmp_path):
    out = tmp_path / "merged.pddl"
    run(config(tmp_path), write_problem=str(out))
    merged = out.read_text()
    assert (tmp_path / "p.pddl").read_text() == PROBLEM
    init = merged[merged.index("(:init"):merged.index("(:goal")]
    for atom in ("(in redcan countera)", "(on greencan redcan)", "(clear bluecan)", "(handempty)", "(at tiago countera)",
                 "(in redcan counterb)"):
        assert atom in init
    assert merged.replace(init, "") == PROBLEM.replace(PROBLEM[PROBLEM.index("(:init"):PROBLEM.index("(:goal")], "")


@pytest.mark.parametrize("facts, message", [
    ('<Facts on="stacked"/>', r"c.xml:\d+: <Facts on=\"stacked\">: the domain declares no predicate 'stacked'"),
    ('<Facts clear="in"/>', r"<Facts clear=\"in\">: 'in' takes 2 arguments in the domain; 'clear' relates 1"),
    ('<Facts in="in"/>', r"<Facts>: in=\"in\" needs the regions' extents"),
    ('<Facts in="in"><Region name="A">1 0 0 1</Region></Facts>', r"<Region name=\"A\">: expected xmin xmax ymin ymax with xmin <= xmax"),
    ('<Facts on="on" footprint="-1"/>', r"footprint=\"-1\": expected a distance in metres above 0"),
])
def test_a_wrong_facts_element_is_a_configuration_error_at_its_line(tmp_path, facts, message):
    with pytest.raises(ConfigError, match=message):
        run(config(tmp_path, facts))


def test_write_problem_may_not_name_an_input_or_another_output(tmp_path):
    # checked before any server is asked for: no ROS master needed
    client = os.path.join(os.path.dirname(__file__), "..", "..", "..", "scripts", "tamp_client.py")
    config(tmp_path)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path), ROS_MASTER_URI="http://localhost:1")
    for target, message in ((tmp_path / "p.pddl", "is .*p.pddl, an input of the run: it would be overwritten"),
                            (tmp_path / "t.xml", "is .*t.xml, an output of the run: it would be overwritten")):
        done = subprocess.run([sys.executable, client, str(tmp_path / "c.xml"), "--out", str(tmp_path / "t.xml"),
                               "--write-problem", str(target)], capture_output=True, text=True, env=env, timeout=60)
        assert done.returncode == 2 and "--write-problem: " in done.stderr, done.stderr
        assert re.search(message, done.stderr), done.stderr
    assert (tmp_path / "p.pddl").read_text() == PROBLEM
