#!/usr/bin/python3
"""Draws a task file: a PNG storyboard and an animated GIF (headless).

usage: rosrun flextamp render_task.py PROBLEM.xml TASK.xml [--png OUT.png] [--gif OUT.gif]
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
    args = parser.parse_args()
    stem = os.path.splitext(args.task)[0]
    snapshot = (find_node("flextamp", "kautham_snapshot") or ["kautham_snapshot"])[0]
    png, gif = render_task(args.problem, args.task, args.png or stem + "_storyboard.png", args.gif or stem + ".gif", snapshot)
    print(f"storyboard: {os.path.abspath(png)}\nanimation: {os.path.abspath(gif)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
