"""Pictures of a task file: a PNG storyboard (the start of every Transit/Transfer, then the end)
and an animated GIF of the whole task, drawn headless with Pillow from what `kautham_snapshot`
places: the collision geometry the core checks (boxes, cylinders, spheres, meshes), each shape in
the colour of its link's URDF material.

A robot description's visual meshes can hold hundreds of thousands of triangles; the collision
meshes are what is drawn, each sent once (not once per frame) and decimated here by vertex
clustering to cells of a few pixels, so that what is drawn is what the picture can show. The
camera frames the scene: every shape's box in every frame drawn, as the view projects them."""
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
BACKGROUND = (250, 250, 247)
CELL_PIXELS = 2.5     # decimation: mesh vertices closer than this on the picture are merged
MARGIN = 0.06         # of the picture, around the scene's box
LABEL_PIXELS = 22     # room for the label at the top
STORYBOARD_SIZE, ANIMATION_SIZE = (480, 360), (400, 300)


def _rotation(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class Solid:
    """Polygons of one shape in its own frame: vertices (N, 3) and faces (F, k) of vertex indices,
    counter-clockwise seen from outside; outlined: primitives' faces get an edge, mesh triangles none."""

    def __init__(self, vertices, faces, outlined):
        self.vertices, self.faces, self.outlined = np.asarray(vertices, float), np.asarray(faces, int), outlined


def _primitive(kind, size):
    """The Solids of a box, cylinder (about z) or sphere."""
    if kind == "box":
        c = np.array([(sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * np.asarray(size) / 2
        return [Solid(c, [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)], True)]
    a = np.linspace(0, 2 * math.pi, 17)[:-1]
    if kind == "cylinder":
        radius, half = size[0], size[1] / 2
        ring = np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)
        vertices = np.concatenate([np.column_stack([ring, np.full(16, -half)]), np.column_stack([ring, np.full(16, half)])])
        sides = [(i, (i + 1) % 16, 16 + (i + 1) % 16, 16 + i) for i in range(16)]
        return [Solid(vertices, sides, True), Solid(vertices, [list(range(16, 32)), list(range(15, -1, -1))], True)]
    radius = size[0]   # a sphere: 8 bands of 16 quads
    polar = np.linspace(0, math.pi, 9)
    vertices = np.array([(radius * math.sin(p) * math.cos(t), radius * math.sin(p) * math.sin(t), radius * math.cos(p))
                         for p in polar for t in a])
    quads = [(i * 16 + j, (i + 1) * 16 + j, (i + 1) * 16 + (j + 1) % 16, i * 16 + (j + 1) % 16) for i in range(8) for j in range(16)]
    return [Solid(vertices, quads, False)]


def decimated(vertices, triangles, cell):
    """Vertex clustering: the vertices in one cube of side `cell` become their mean; triangles that
    collapse, and repeated ones, go. The winding (which side faces out) is kept."""
    if len(triangles) == 0:
        return vertices, triangles
    _, cluster, counts = np.unique(np.floor(vertices / cell).astype(np.int64), axis=0, return_inverse=True, return_counts=True)
    cluster = cluster.reshape(-1)
    means = np.zeros((len(counts), 3))
    np.add.at(means, cluster, vertices)
    means /= counts[:, None]
    t = cluster[triangles]
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    if len(t):
        _, first = np.unique(np.sort(t, axis=1), axis=0, return_index=True)
        t = t[np.sort(first)]
    return means, t


class Camera:
    """An orthographic view along VIEW framing world points (the corners of every shape's box in
    every frame) in a picture of `size`."""

    def __init__(self, points, size):
        self.size = size
        across, up = points @ RIGHT, points @ UP
        span_x, span_y = (np.ptp(across) or 1.0), (np.ptp(up) or 1.0)
        width, height = size[0] * (1 - 2 * MARGIN), size[1] * (1 - 2 * MARGIN) - LABEL_PIXELS
        self.scale = min(width / span_x, height / span_y)   # pixels per unit of length
        self.middle = np.array([(across.max() + across.min()) / 2, (up.max() + up.min()) / 2])
        self.offset = np.array([size[0] / 2, size[1] / 2 + LABEL_PIXELS / 2])

    def screen(self, points):
        """(..., 3) world points -> (..., 2) pixels."""
        return np.stack([self.offset[0] + self.scale * (points @ RIGHT - self.middle[0]),
                         self.offset[1] - self.scale * (points @ UP - self.middle[1])], axis=-1)


class Scene:
    """The snapshot's frames with the solids of every shape, meshes decimated for a camera."""

    def __init__(self, snapshot):
        self.meshes = [(np.array(m["vertices"], float).reshape(-1, 3), np.array(m["triangles"], int).reshape(-1, 3))
                       for m in snapshot["meshes"]]
        self.storyboard, self.animation = snapshot["storyboard"], snapshot["animation"]
        self._decimated = {}

    def solids(self, shape, cell):
        if shape["kind"] != "mesh":
            return _primitive(shape["kind"], shape["size"])
        key = (shape["mesh"], cell)
        if key not in self._decimated:
            self._decimated[key] = [Solid(*decimated(*self.meshes[shape["mesh"]], cell), False)]
        return self._decimated[key]

    def corners(self):
        """The corners of every shape's own box, placed, in every frame: what the camera frames."""
        def corners(v):
            low, high = v.min(axis=0), v.max(axis=0)
            return np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])])
        mesh_corners = [corners(v) if len(v) else np.zeros((1, 3)) for v, _ in self.meshes]
        placed = []
        for frame in self.storyboard + self.animation:
            for shape in frame["shapes"]:
                local = mesh_corners[shape["mesh"]] if shape["kind"] == "mesh" else \
                    corners(np.concatenate([s.vertices for s in _primitive(shape["kind"], shape["size"])]))
                placed.append(local @ _rotation(shape["quaternion"]).T + np.array(shape["position"]))
        return np.concatenate(placed) if placed else np.array([[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]])

    def draw(self, frame, camera):
        cell = CELL_PIXELS / camera.scale
        image = Image.new("RGB", camera.size, BACKGROUND)
        draw = ImageDraw.Draw(image)
        depths, polygons = [], []
        for shape in frame["shapes"]:
            r, t = _rotation(shape["quaternion"]), np.array(shape["position"])
            red, green, blue, alpha = shape["colour"]
            base = alpha * np.array([red, green, blue]) * 255 + (1 - alpha) * np.array(BACKGROUND)
            for solid in self.solids(shape, cell):
                if not len(solid.faces):
                    continue
                world = solid.vertices @ r.T + t
                faces = world[solid.faces]                                          # (F, k, 3)
                # Both halves of a quad (the second is nothing for a triangle): a quad with two
                # corners at a sphere's pole still has its normal.
                normals = np.cross(faces[:, 1] - faces[:, 0], faces[:, 2] - faces[:, 0]) \
                    + np.cross(faces[:, 2] - faces[:, 0], faces[:, -1] - faces[:, 0])
                length = np.linalg.norm(normals, axis=1)
                facing = (length > 1e-18) & (normals @ VIEW >= 0)                   # the side seen
                if not facing.any():
                    continue
                faces, normals, length = faces[facing], normals[facing], length[facing]
                shade = 0.55 + 0.45 * np.abs(normals @ LIGHT) / length
                colours = (shade[:, None] * base).astype(int)
                screen = camera.screen(faces)
                depths.append(faces.mean(axis=1) @ VIEW)
                polygons += [(s, tuple(c), solid.outlined) for s, c in zip(screen.tolist(), colours.tolist())]
        if depths:
            for k in np.argsort(np.concatenate(depths), kind="stable"):   # far to near
                points, colour, outlined = polygons[k]
                draw.polygon([tuple(p) for p in points], fill=colour, outline=(60, 60, 60) if outlined else colour)
        draw.text((8, 6), frame["label"], fill=(20, 20, 20))
        return image


def _save_whole(path, save):
    tmp = f"{path}.tmp{os.path.splitext(path)[1]}"
    save(tmp)
    os.replace(tmp, path)


def render_task(problem, task, png, gif, snapshot="kautham_snapshot", columns=3, dirs=()):
    """Writes the storyboard PNG and the animated GIF; returns their paths. dirs: where the
    problem's relative and package:// files are searched first (kautham_snapshot --dir)."""
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "frames.json")
        command = [snapshot, problem, task, data, "--frames", "40"] + [a for d in dirs for a in ("--dir", d)]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError(run.stderr.strip() or f"{snapshot} exited {run.returncode}")
        with open(data) as f:
            scene = Scene(json.load(f))
    corners = scene.corners()
    camera = Camera(corners, STORYBOARD_SIZE)
    story = [scene.draw(f, camera) for f in scene.storyboard]
    width, height = STORYBOARD_SIZE
    rows = math.ceil(len(story) / columns)
    sheet = Image.new("RGB", (columns * width, rows * height), (255, 255, 255))
    for i, image in enumerate(story):
        sheet.paste(image, ((i % columns) * width, (i // columns) * height))
    _save_whole(png, sheet.save)
    camera = Camera(corners, ANIMATION_SIZE)
    animation = [scene.draw(f, camera) for f in scene.animation]
    _save_whole(gif, lambda p: animation[0].save(p, save_all=True, append_images=animation[1:], duration=120, loop=0))
    return png, gif
