"""Pictures of a task file: a PNG storyboard (the start of every Transit/Transfer, then the end)
and an animated GIF of the whole task, drawn headless with Pillow from the shapes that
`kautham_snapshot` places (boxes, cylinders, spheres, and mesh triangles)."""
import json
import math
import os
import subprocess
import tempfile

import numpy as np
from PIL import Image, ImageDraw

VIEW = np.array([-1.0, -1.3, 1.0]) / np.linalg.norm([-1.0, -1.3, 1.0])  # from the front left, above
RIGHT = np.cross([0, 0, 1.0], -VIEW) / np.linalg.norm(np.cross([0, 0, 1.0], -VIEW))
UP = np.cross(-VIEW, RIGHT)
LIGHT = np.array([0.3, -0.5, 1.0]) / np.linalg.norm([0.3, -0.5, 1.0])
COLOURS = {"counter": (150, 110, 75), "redcan": (200, 30, 30), "greencan": (40, 160, 60), "glass": (150, 200, 230)}


def _colour(shape):
    if shape["robot"]:
        return (170, 170, 180)
    for key, colour in COLOURS.items():
        if shape["owner"].lower().startswith(key):
            return colour
    return (120, 120, 120)


def _rotation(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _faces(shape):
    """Polygons (lists of 3-D points) of a shape in the world."""
    r, t = _rotation(shape["quaternion"]), np.array(shape["position"])
    size = shape["size"]
    world = lambda points: [r @ np.array(p) + t for p in points]
    if shape["kind"] == "box":
        hx, hy, hz = (s / 2 for s in size)
        c = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        return [world([c[i] for i in q]) for q in quads]
    if shape["kind"] == "cylinder":
        radius, half = size[0], size[1] / 2
        ring = [(radius * math.cos(a), radius * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 17)[:-1]]
        top, bottom = [(x, y, half) for x, y in ring], [(x, y, -half) for x, y in ring]
        sides = [[bottom[i], bottom[(i + 1) % 16], top[(i + 1) % 16], top[i]] for i in range(16)]
        return [world(top), world(bottom[::-1])] + [world(s) for s in sides]
    if shape["kind"] == "mesh":
        return [[np.array(v) for v in triangle] for triangle in shape["triangles"]]
    radius = size[0]
    ring = [(radius * math.cos(a), radius * math.sin(a), 0) for a in np.linspace(0, 2 * math.pi, 17)[:-1]]
    return [[t + radius * RIGHT * p[0] / radius + radius * UP * p[1] / radius for p in ring]]


def draw_frame(frame, size=(480, 360), centre=(0.3, 0.7, 0.6), scale=150.0):
    image = Image.new("RGB", size, (250, 250, 247))
    draw = ImageDraw.Draw(image)
    polygons = []
    for shape in frame["shapes"]:
        base = np.array(_colour(shape), dtype=float)
        for face in _faces(shape):
            points = np.array(face)
            normal = np.cross(points[1] - points[0], points[2] - points[0])
            if np.linalg.norm(normal) > 1e-12 and normal @ VIEW < 0:
                continue  # facing away
            shade = 0.55 + 0.45 * abs(normal @ LIGHT) / max(np.linalg.norm(normal), 1e-12)
            depth = float(np.mean(points, axis=0) @ VIEW)
            screen = [(size[0] / 2 + scale * ((p - centre) @ RIGHT), size[1] / 2 - scale * ((p - centre) @ UP)) for p in points]
            polygons.append((depth, screen, tuple(int(c * shade) for c in base)))
    for _, screen, colour in sorted(polygons, key=lambda p: p[0]):
        draw.polygon(screen, fill=colour, outline=(60, 60, 60))
    draw.text((8, 8), frame["label"], fill=(20, 20, 20))
    return image


def render_task(problem, task, png, gif, snapshot="kautham_snapshot", columns=3):
    """Writes the storyboard PNG and the animated GIF; returns their paths."""
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "frames.json")
        subprocess.run([snapshot, problem, task, data, "--frames", "40"], check=True, capture_output=True, text=True)
        with open(data) as f:
            frames = json.load(f)
    story = [draw_frame(f) for f in frames["storyboard"]]
    width, height = story[0].size
    rows = math.ceil(len(story) / columns)
    sheet = Image.new("RGB", (columns * width, rows * height), (255, 255, 255))
    for i, image in enumerate(story):
        sheet.paste(image, ((i % columns) * width, (i // columns) * height))
    for path, save in ((png, lambda p: sheet.save(p)), (gif, None)):
        if save:
            tmp_path = path + ".tmp.png"
            save(tmp_path)
            os.replace(tmp_path, path)
    animation = [draw_frame(f, size=(400, 300), scale=125.0) for f in frames["animation"]]
    tmp_gif = gif + ".tmp.gif"
    animation[0].save(tmp_gif, save_all=True, append_images=animation[1:], duration=120, loop=0)
    os.replace(tmp_gif, gif)
    return png, gif
