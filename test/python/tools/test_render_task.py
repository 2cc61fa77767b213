"""render_task.py, installed (issue 25, item 13): a 4-step task of a robot whose visual meshes hold
about 120,000 triangles (demo/arm_table/tools/make_models.py, written at test time) is drawn in
under 10 s and 200 MB, from its collision geometry in its URDF materials' colours, the camera
framing the scene; and the decimation keeps the shape of what it thins."""
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image
from roslib.packages import find_node

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "src"))
from flextamp.render import STORYBOARD_SIZE, decimated  # noqa: E402

RENDER = find_node("flextamp", "render_task.py")[0]   # the first found: install space before the sources
MAKE = ROOT / "demo/arm_table/tools/make_models.py"
BACKGROUND = (250, 250, 247)


def measured(command):
    """(completed process, wall seconds, peak RSS in MB of it and every process it waited for)."""
    probe = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, file=sys.stderr); sys.exit(r.returncode)")
    began = time.monotonic()
    run = subprocess.run([sys.executable, "-c", probe, *map(str, command)], capture_output=True, text=True, timeout=600)
    wall = time.monotonic() - began
    return run, wall, int(run.stderr.strip().splitlines()[-1]) / 1024


def test_a_robot_with_heavy_visual_meshes_is_drawn_within_10_s_and_200_mb(tmp_path):
    made = subprocess.run([sys.executable, MAKE, tmp_path], capture_output=True, text=True, timeout=120)
    assert made.returncode == 0, made.stderr
    assert int(made.stdout.split("visual triangles: ")[1]) > 100_000
    png, gif = tmp_path / "story.png", tmp_path / "task.gif"
    run, wall, peak = measured([RENDER, tmp_path / "heavy_arm_blocks.xml", tmp_path / "heavy_arm_task.xml", "--png", png, "--gif", gif])
    assert run.returncode == 0, run.stdout + run.stderr
    assert wall < 10, f"{wall:.1f} s"
    assert peak < 200, f"{peak:.0f} MB"

    sheet = Image.open(png).convert("RGB")
    width, height = STORYBOARD_SIZE
    assert sheet.size == (3 * width, 2 * height), "4 steps and the end: 5 pictures in 2 rows of 3"
    pixels = np.asarray(sheet).astype(int)
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    # The URDF materials: the blue block (0.15 0.3 0.85), the table (0.55 0.4 0.25), the arm's
    # links (0.9 0.9 0.92) and its hand (0.25 0.25 0.28), each shaded (0.55 to 1 of its colour).
    assert ((b > r + 60) & (b > g + 40)).sum() > 30, "the blue block"
    assert ((r > g + 15) & (g > b + 15) & (r < 160)).sum() > 3000, "the table"
    assert ((abs(r - g) < 6) & (abs(g - b) < 10) & (r > 125) & (r < 240)).sum() > 1500, "the arm's light links"
    assert ((abs(r - g) < 6) & (r < 75) & (r > 25)).sum() > 30, "the dark hand"
    # Framed: what is drawn spans most of the first picture's width or height.
    first = pixels[:height, :width]
    drawn = np.argwhere(np.any(np.abs(first - BACKGROUND) > 8, axis=2)[30:])   # below the label
    extent = drawn.max(axis=0) - drawn.min(axis=0)
    assert extent[1] > 0.75 * width or extent[0] > 0.65 * (height - 30), extent
    assert Image.open(gif).n_frames >= 30


def test_decimation_thins_a_fine_sphere_and_keeps_its_shape_and_its_outward_faces():
    polar, around = np.linspace(0, np.pi, 101), np.linspace(0, 2 * np.pi, 200, endpoint=False)
    vertices = np.array([(np.sin(p) * np.cos(t), np.sin(p) * np.sin(t), np.cos(p)) for p in polar for t in around])
    index = lambda i, j: i * 200 + j % 200
    triangles = np.array([t for i in range(100) for j in range(200)
                          for t in ((index(i, j), index(i + 1, j), index(i + 1, j + 1)), (index(i, j), index(i + 1, j + 1), index(i, j + 1)))])
    v, t = decimated(vertices, triangles, 0.1)
    assert len(t) < len(triangles) / 10
    assert np.all(np.abs(np.linalg.norm(v, axis=1) - 1) < 0.05), "the vertices stay on the sphere"
    faces = v[t]
    normals = np.cross(faces[:, 1] - faces[:, 0], faces[:, 2] - faces[:, 0])
    assert np.mean(np.einsum("ij,ij->i", normals, faces.mean(axis=1)) > 0) > 0.95, "faces still face out"
    _, kept = decimated(vertices, triangles, 1e-6)
    assert len(kept) >= len(triangles) - 400, "a fine cell drops only the triangles with two corners at a pole"
