"""scripts/rviz_snapshot.py, installed: RViz under Xvfb draws the kitchen, and the PNG shows it:
the counters' brown, the robot's grey and the red can in RViz's 3-D view. Skipped, with the
reason, where no X server can start (a pytest, so that junit records the skip: rosunit's runner
reports a skipped test as passed). The script runs its own ROS master."""
import os
import subprocess

import pytest
import rospkg
from PIL import Image
from roslib.packages import find_node

PKG = rospkg.RosPack().get_path("flextamp")
BASE = os.path.join(PKG, "demo/tiago_kitchen/tiago_kitchen_base.xml")
TASK = os.path.join(PKG, "test/data/task/redcan_a_to_b.xml")
SNAPSHOT = find_node("flextamp", "rviz_snapshot.py")[0]  # the first found: install space before the sources
NO_X_SERVER = 3
BACKGROUND = (48, 48, 48)  # rviz/flextamp.rviz


def scene_pixels(picture):
    """The pixels of RViz's 3-D view: the rows and columns that are mostly its background colour."""
    rgb = picture.convert("RGB")
    width, height = rgb.size
    background = [[p == BACKGROUND for p in row] for row in zip(*[iter(rgb.getdata())] * width)]
    rows = [y for y in range(height) if sum(background[y]) > 0.3 * width]
    columns = [x for x in range(width) if sum(background[y][x] for y in range(height)) > 0.3 * height]
    if not rows or not columns:
        return []
    return list(rgb.crop((columns[0], rows[0], columns[-1] + 1, rows[-1] + 1)).getdata())


def test_the_picture_shows_the_kitchen(tmp_path):
    out = str(tmp_path / "kitchen.png")
    run = subprocess.run([SNAPSHOT, BASE, TASK, out], capture_output=True, text=True, timeout=300)
    if run.returncode == NO_X_SERVER:
        pytest.skip(run.stderr.strip())
    assert run.returncode == 0, run.stderr + run.stdout
    picture = Image.open(out)
    pixels = scene_pixels(picture)
    assert len(pixels) > picture.size[0] * picture.size[1] // 4, "RViz's 3-D view fills much of its window"
    assert len(set(pixels)) > 50, "not blank: shaded shapes"
    # Lit and shaded, each keeps its hue: counters 0.6 0.45 0.3, can 0.8 0.1 0.1, robot 0.7 grey (the
    # grid's lines, 160 at half alpha on the background, stay darker than 120).
    brown = sum(1 for r, g, b in pixels if r > g + 12 and g > b + 12 and r < 2 * b + 40)
    red = sum(1 for r, g, b in pixels if r > 80 and r > 3 * g and r > 3 * b)
    grey = sum(1 for r, g, b in pixels if max(r, g, b) - min(r, g, b) < 8 and r > 120)
    assert brown > 2000, "the counters"
    assert red > 20, "the red can"
    assert grey > 500, "the robot"
