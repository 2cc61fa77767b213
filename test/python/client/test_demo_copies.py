"""The demo's configurations rewritten in each published style (test/data/published/) read as the
same task: the same files, initial state and, for every action element, the same bound arguments
and geometry. test_tamp_demo.py plans them through the servers."""
import dataclasses
import glob
import importlib.util
import os

import pytest

from fake_planner import KITCHEN
from flextamp.actions import HANDLERS
from flextamp.binding import element_arguments
from flextamp.config import read_config

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
PUBLISHED = os.path.join(ROOT, "test", "data", "published")
spec = importlib.util.spec_from_file_location("make_copies", os.path.join(PUBLISHED, "make_copies.py"))
make_copies = importlib.util.module_from_spec(spec)
spec.loader.exec_module(make_copies)
OBSTACLES = make_copies.obstacle_names(make_copies.SCENE / "tiago_kitchen_base.xml")
PAPER_KIND = "[1-4]_*.xml"   # instances 1-4, which the paper's client plans too; 5-7 need feedback, ours
COPIES = sorted(glob.glob(os.path.join(PUBLISHED, "demos", "tamp_configs", "*", "*.xml")))


def obstacle(ref):
    return OBSTACLES[int(ref)] if ref.isdigit() else ref


def task(path):
    """What a configuration asks for, with obstacles by name and elements by bound arguments."""
    c = read_config(path)
    domain = KITCHEN.actions   # every copy names the demo's domain (its files are compared below)
    files = [os.path.realpath(f) for f in (c.domain, c.problem, c.kautham)]
    objects = [(o.name, obstacle(o.kautham), o.pose) for o in c.objects]
    actions = {}
    for a in c.actions:
        key = (a.kind, tuple(element_arguments(a, HANDLERS[a.kind].roles, domain.get(a.kind, []))))
        actions[key] = dataclasses.replace(a, attributes={}, line=0, lines={}, obj=a.obj and obstacle(a.obj),
                                           control_file=os.path.realpath(a.control_file))
    return files, objects, [(r.name, os.path.realpath(r.control_file), r.controls) for r in c.robots], actions


def test_every_style_of_every_demo_configuration_is_there():
    originals = sorted(os.path.basename(p) for p in glob.glob(os.path.join(ROOT, "demo", "tiago_kitchen", "configs", PAPER_KIND)))
    assert [os.path.relpath(p, os.path.join(PUBLISHED, "demos", "tamp_configs")) for p in COPIES] == \
        [f"{style}/{name}" for style in ("ros1", "ros2") for name in originals]


@pytest.mark.parametrize("copy", COPIES, ids=lambda p: os.path.relpath(p, PUBLISHED))
def test_a_copy_reads_as_its_original(copy):
    original = os.path.join(ROOT, "demo", "tiago_kitchen", "configs", os.path.basename(copy))
    assert task(copy) == task(original)
