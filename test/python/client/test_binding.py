"""Binding plan steps to action elements: by attribute names through the domain's parameter order,
by document order for other elements; ambiguous and missing bindings are errors."""
import pytest

from flextamp.actions import HANDLERS
from flextamp.binding import bind
from flextamp.config import read_config
from flextamp.errors import ConfigError

CONFIG = """<?xml version="1.0"?>
<Config>
  <Problemfiles><pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/></Problemfiles>
  <Actions>
{actions}
  </Actions>
</Config>
"""
GEOMETRY = "<Rob>0</Rob><Cont>c</Cont>"


def config(tmp_path, *elements):
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (tmp_path / name).write_text("x")
    (tmp_path / "c.xml").write_text(CONFIG.format(actions="\n".join(elements)))
    return read_config(str(tmp_path / "c.xml"))


def test_attributes_in_any_order_bind_by_name(tmp_path):
    c = config(tmp_path, f'<Pick object="REDCAN" region="COUNTERA" robot="TIAGO">{GEOMETRY}</Pick>')
    action, handler = bind(c, "PICK TIAGO REDCAN COUNTERA", HANDLERS, {})
    assert handler.__name__ == "Pick" and action.line == 5


def test_the_domains_parameter_order_decides(tmp_path):
    c = config(tmp_path, f'<Pick robot="TIAGO" object="REDCAN" region="COUNTERA">{GEOMETRY}</Pick>')
    parameters = {"pick": [("obs", "obstacle"), ("rob", "robot"), ("from", "location")]}   # as ff describes the domain
    assert bind(c, "PICK REDCAN TIAGO COUNTERA", HANDLERS, parameters)[0].line == 5
    with pytest.raises(ConfigError, match="no action element <Pick> with arguments TIAGO REDCAN COUNTERA"):
        bind(c, "PICK TIAGO REDCAN COUNTERA", HANDLERS, parameters)


def test_moves_bind_by_name_and_serve_reversed(tmp_path):
    c = config(tmp_path, f'<Move region_to="B" robot="T" region_from="A">{GEOMETRY}<Conf>1</Conf><Conf>2</Conf></Move>')
    assert bind(c, "MOVE T A B", HANDLERS, {})[0].confs == [[1.0], [2.0]]
    assert bind(c, "MOVE T B A", HANDLERS, {})[0].confs == [[2.0], [1.0]]


def test_other_attributes_bind_in_document_order(tmp_path):
    handlers = dict(HANDLERS, serve=HANDLERS["move"].__mro__[1])  # the base handler: roles ()
    c = config(tmp_path, f'<Serve hand="LEFT" robot="T">{GEOMETRY}</Serve>')
    assert bind(c, "SERVE LEFT T", handlers, {})[0].line == 5
    with pytest.raises(ConfigError, match="no action element <Serve> with arguments T LEFT"):
        bind(c, "SERVE T LEFT", handlers, {})


def test_two_elements_for_one_step_are_ambiguous(tmp_path):
    pick = f'<Pick robot="T" object="O" region="R">{GEOMETRY}</Pick>'
    c = config(tmp_path, pick, pick.replace('robot="T" object="O"', 'object="O" robot="T"'))
    with pytest.raises(ConfigError, match="bound by more than one element, at lines 5, 6"):
        bind(c, "PICK T O R", HANDLERS, {})


def test_a_region_left_open_is_named(tmp_path):
    for region in ('', ' region="?R"'):
        c = config(tmp_path, f'<Pick robot="T" object="O"{region}>{GEOMETRY}<Regioncontrols>0.5</Regioncontrols></Pick>')
        with pytest.raises(ConfigError, match=r"c.xml:5: <Pick> leaves region open, and <Cont> and <Regioncontrols> are the robot's at one region"):
            bind(c, "PICK T O R", HANDLERS, {})
        c = config(tmp_path, f'<Move robot="T"{region.replace("region", "region_to")}>{GEOMETRY}<Conf>0.5</Conf><Conf>0.6</Conf></Move>')
        with pytest.raises(ConfigError, match=r"c.xml:5: <Move> leaves region_from open, and its two configurations are"):
            bind(c, "MOVE T A B", HANDLERS, {})


def test_a_region_left_open_without_its_configurations(tmp_path):
    # Without <Regioncontrols> a Pick stands where the robot is; without <Conf> a Move's goal is
    # sampled: one element serves every region.
    c = config(tmp_path, f'<Pick robot="T" object="O">{GEOMETRY}</Pick>', f'<Move robot="T">{GEOMETRY}</Move>')
    for step, tag in (("PICK T O R", "Pick"), ("PICK T O S", "Pick"), ("MOVE T R S", "Move")):
        action, handler = bind(c, step, HANDLERS, {})
        assert action.tag == tag


def test_a_domain_with_other_arity_is_an_error(tmp_path):
    c = config(tmp_path, f'<Pick robot="T" object="O" region="R">{GEOMETRY}</Pick>')
    with pytest.raises(ConfigError, match=r"c.xml:5: <Pick>: the PDDL action has 2 parameters \(\?rob \?obs\)"):
        bind(c, "PICK T O", HANDLERS, {"pick": [("rob", "robot"), ("obs", "obstacle")]})


def test_an_unregistered_step_names_the_known_types(tmp_path):
    c = config(tmp_path, f'<Pick robot="T" object="O" region="R">{GEOMETRY}</Pick>')
    with pytest.raises(ConfigError, match="no action type 'fill' is registered \\(known: move, pick, place\\)"):
        bind(c, "FILL T O", HANDLERS, {})
