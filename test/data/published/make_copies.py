#!/usr/bin/python3
"""Writes copies of the kitchen demo's configurations in the styles of the published ones, into
demos/tamp_configs/<style>/ of this folder tree (laid out like Kautham's: demos/ holds the
scene, reached through the link demos/tiago_kitchen -> the demo):

- ros1, the original ROS 1 client's: <directory name="/demos/tiago_kitchen/"/> (joined to the
  tree's root), empty graspit and an rviz entry, comments in <Initial> and <Actions>, obstacles by
  index (kthindex, integer <Obj>), attributes written object region robot, Graspcontrols,
  InitControls / GoalControls, a Poseregion of 14 numbers;
- ros2, the ROS 2 client's: the same directory, kthname, comments, attributes written in yet
  another order, Graspconf, two Conf.

Each copy must plan the same task as its original (test_demo_copies.py, test_tamp_demo.py).
Run again after the demo's configurations change: python3 test/data/published/make_copies.py
"""
import copy
import os
from pathlib import Path

from lxml import etree

HERE = Path(__file__).resolve().parent
SCENE = HERE / "demos" / "tiago_kitchen"
DIRECTORY = "/demos/tiago_kitchen/"
ATTRIBUTE_ORDER = {
    "ros1": {"Pick": ("object", "region", "robot"), "Place": ("object", "region", "robot"),
             "Move": ("region_from", "region_to", "robot")},
    "ros2": {"Pick": ("region", "robot", "object"), "Place": ("region", "robot", "object"),
             "Move": ("region_to", "robot", "region_from")},
}
POSE_REGION_TAIL = " 0 0 0 0 0"   # the published file's five numbers after the nine the client reads


def obstacle_names(problem):
    """The problem's obstacles in file order: KauthamName, else the URDF's robot name."""
    names = []
    for o in etree.parse(str(problem)).getroot().iter("Obstacle"):
        renamed = o.find("KauthamName")
        urdf = problem.parent / o.get("obstacle")
        names.append(renamed.get("name") if renamed is not None else etree.parse(str(urdf)).getroot().get("name"))
    return names


def comment_before(element, text):
    """An XML comment before element, on its own line at its indentation."""
    previous = element.getprevious()
    indent = previous.tail if previous is not None else element.getparent().text
    element.addprevious(etree.Comment(f" {text} "))
    element.getprevious().tail = indent


def append(parent, tag, **attributes):
    """A new last child of parent, on its own line at its siblings' indentation."""
    last = parent[-1]
    etree.SubElement(parent, tag, **attributes).tail, last.tail = last.tail, parent.text


def reorder(element, order):
    values = dict(element.attrib)
    element.attrib.clear()
    for name in order:
        element.set(name, values[name])


def rename(element, tags):
    for child in element:
        if child.tag in tags:
            child.tag = tags[child.tag]


def restyle(root, style, obstacles):
    files = root.find("Problemfiles")
    files.find("directory").set("name", DIRECTORY)
    comment_before(files[0], f"{style} style: the folder is found inside the tree holding demos/")
    if style == "ros1":
        append(files, "graspit", name="")
    append(files, "rviz", name="tiago_kitchen.rviz")
    initial = root.find("States/Initial")
    for e in list(initial):
        if e.tag == "Object":
            comment_before(e, e.get("name"))
            if style == "ros1":
                e.set("kthindex", str(obstacles.index(e.attrib.pop("kthname"))))
    for action in list(root.find("Actions")):
        comment_before(action, f"{action.tag} {' '.join(action.attrib.values())}")
        reorder(action, ATTRIBUTE_ORDER[style][action.tag])
        if style != "ros1":
            continue
        obj = action.find("Obj")
        if obj is not None:
            obj.text = str(obstacles.index(obj.text.strip()))
        rename(action, {"Graspconf": "Graspcontrols"})
        confs = action.findall("Conf")
        if confs:
            confs[0].tag, confs[1].tag = "InitControls", "GoalControls"
        region = action.find("Poseregion")
        if region is not None:
            region.text += POSE_REGION_TAIL


def main():
    obstacles = obstacle_names(SCENE / "tiago_kitchen_base.xml")
    for style in ATTRIBUTE_ORDER:
        out = HERE / "demos" / "tamp_configs" / style
        out.mkdir(parents=True, exist_ok=True)
        for original in sorted((SCENE / "configs").glob("*.xml")):
            doc = etree.parse(str(original))
            root = copy.deepcopy(doc.getroot())
            restyle(root, style, obstacles)
            text = etree.tostring(root, xml_declaration=True, encoding="UTF-8").decode()
            note = f"<!-- Written by test/data/published/make_copies.py from {original.name}, {style} style. -->\n"
            tmp = out / f".{original.name}.tmp"
            tmp.write_text(text.replace("?>\n", "?>\n" + note, 1))
            os.replace(tmp, out / original.name)
    print(f"written: {sorted(str(p.relative_to(HERE)) for p in (HERE / 'demos' / 'tamp_configs').glob('*/*.xml'))}")


if __name__ == "__main__":
    main()
