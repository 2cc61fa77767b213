#!/usr/bin/python3
"""The controls of a control file for joint angles (and a base pose): `kautham_console --controls-of`,
whose core computes them (src/kautham_core/controls_of.h); --list is its --list-dofs.

usage: rosrun flextamp controls_of.py PROBLEM.xml [CONTROLS.cntr] --joints NAME=VALUE... [--base X Y YAW [--robot N]] [--dir DIR]...
       rosrun flextamp controls_of.py PROBLEM.xml --list [--dir DIR]...
Exit status: kautham_console's: 0 the controls give every value asked, 1 they cannot (each difference is said), 2 a file or argument error, 64 a usage error."""
import os
import sys

from roslib.packages import find_node

args = [{"--joints": "--controls-of", "--list": "--list-dofs"}.get(a, a) for a in sys.argv[1:]]
console = (find_node("flextamp", "kautham_console") or ["kautham_console"])[0]
os.execvp(console, [console] + args + ([] if {"--controls-of", "--list-dofs"} & set(args) else ["--controls-of"]))
