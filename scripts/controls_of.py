#!/usr/bin/python3
"""The controls of a Kautham control file for joint angles: what to write in a TAMP
configuration's <Regioncontrols>, <Graspconf> or <Conf>, and in a problem's <Init> and <Goal>.

usage: rosrun flextamp controls_of.py PROBLEM.xml [CONTROLS.cntr] --joints NAME=VALUE... [--base X Y YAW] [--dir DIR]...
       rosrun flextamp controls_of.py PROBLEM.xml --list [--dir DIR]...

NAME is a URDF joint name (ROBOT/NAME where several robots have it), VALUE radians or metres;
--base is the robot's root in the world (x, y, and yaw about z, at its Home's height), needed when
the control file moves the base. CONTROLS defaults to the problem's <Controls robot=>. Every
joint the control file moves must be given. Prints the controls, one line, in the file's order
(their names on stderr). --list prints each robot's DOFs as a control file names them, with the
link index (a configuration's <Link>), the joint and its limits.
Exit status: 0 the controls give every value asked; 1 they cannot (a value outside the joint's
limits, coupled joints given different values: each difference is printed, and the nearest
controls); 2 a file or argument error.
"""
import argparse
import os
import sys

from flextamp.config import parse_xml
from flextamp.controls import BASE, controls_of, read_problem, resolve
from flextamp.errors import ConfigError


def joint_value(text):
    name, _, value = text.partition("=")
    try:
        return name, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected NAME=VALUE (radians or metres)") from None


def problem_controls(problem, dirs):
    """The control file the problem names in <Controls robot=>, found as the core finds it."""
    e = parse_xml(problem).getroot().find("Controls")
    if e is None or not e.get("robot"):
        raise ConfigError(f"{problem}: no <Controls robot=...>: name the control file")
    folder = os.path.dirname(os.path.abspath(problem))
    return resolve(e.get("robot"), dirs + [folder, os.path.normpath(os.path.join(folder, "..", "..", "models"))],
                   f"{problem}:{e.sourceline}: <Controls>")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem")
    parser.add_argument("controls", nargs="?", help="the control file (default: the problem's <Controls robot=>)")
    parser.add_argument("--joints", nargs="+", type=joint_value, default=[], metavar="NAME=VALUE")
    parser.add_argument("--base", nargs=3, type=float, metavar=("X", "Y", "YAW"))
    parser.add_argument("--list", action="store_true", help="print the robots' DOFs, link indices, joints and limits")
    parser.add_argument("--robot", type=int, default=0, help="the robot --base places (its index in the problem)")
    parser.add_argument("--dir", action="append", default=[], metavar="DIR",
                        help="a folder where the problem's files are searched first (repeatable, as kautham_console's)")
    args = parser.parse_args()
    dirs = [os.path.abspath(d) for d in args.dir]
    try:
        if args.list:
            for robot in read_problem(args.problem, dirs):
                print(f"robot {robot.name} ({robot.urdf}): DOF, link index, joint, limits")
                print("".join(f"  {robot.name}/{b}  (base)\n" for b in BASE), end="")
                for index, j in enumerate(robot.joints, 1):
                    print(f"  {robot.name}/{j.link}  link {index}  {j.name}  " + ("fixed" if j.fixed else f"[{j.lower:g}, {j.upper:g}]"))
            return 0
        control_file = args.controls or problem_controls(args.problem, dirs)
        answer = controls_of(args.problem, control_file, dict(args.joints), args.base, args.robot, dirs)
    except ConfigError as e:
        print(f"controls_of: {e}", file=sys.stderr)
        return 2
    print(f"controls of {control_file}: {' '.join(answer.names)}", file=sys.stderr)
    print(" ".join(f"{c:.6g}" for c in answer.controls))
    for d in answer.differences:
        print(f"controls_of: {d}", file=sys.stderr)
    return 1 if answer.differences else 0


if __name__ == "__main__":
    sys.exit(main())
