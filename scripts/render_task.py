#!/usr/bin/python3
"""Draws a task file: a PNG storyboard and an animated GIF (headless), from the collision geometry
in the colours of the URDF materials, the camera framing the scene.

usage: rosrun flextamp render_task.py PROBLEM.xml TASK.xml [--png OUT.png] [--gif OUT.gif] [--dir DIR]...

Exit status: 0 written; 2 the problem or the task file could not be read (why is printed).
"""
import argparse
import os
import sys

from roslib.packages import find_node

from flextamp.render import render_task


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem")
    parser.add_argument("task")
    parser.add_argument("--png")
    parser.add_argument("--gif")
    parser.add_argument("--dir", action="append", default=[], metavar="DIR",
                        help="a folder where the problem's relative and package:// files are searched first (repeatable)")
    args = parser.parse_args()
    stem = os.path.splitext(args.task)[0]
    snapshot = (find_node("flextamp", "kautham_snapshot") or ["kautham_snapshot"])[0]
    try:
        png, gif = render_task(args.problem, args.task, args.png or stem + "_storyboard.png", args.gif or stem + ".gif", snapshot,
                               dirs=args.dir)
    except RuntimeError as e:   # kautham_snapshot's message: file, line, element
        print(f"render_task: {e}", file=sys.stderr)
        return 2
    print(f"storyboard: {os.path.abspath(png)}\nanimation: {os.path.abspath(gif)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
