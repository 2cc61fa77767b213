#!/usr/bin/python3
"""Replays a task file in time through the motion server, so that RViz animates it: the server
publishes the joint states, the base tf and the scene markers (the carried object where its link
holds it) after every configuration it is given.

usage: rosrun flextamp play_task.py PROBLEM.xml TASK.xml [--rate R] [--loop] [--until N] [--dir DIR]...

Needs a running kautham_node (launch/view_task.launch starts everything). The problem is opened,
the task's initial state placed, then every configuration set in turn, R per second (default 50:
the rows of a planned path are about 1 cm apart); a Transfer attaches its object to its link at
its first configuration and detaches it after its last.
--until N stops after the first N configurations and leaves the scene there (for pictures).
Exit status: 0 played; 1 the server refused a step (the reason is printed); 2 bad arguments.
"""
import argparse
import itertools
import os
import sys

import rospy

from flextamp.errors import ConfigError, MotionError, ServerLost
from flextamp.motion import MotionServer
from flextamp.replay import replay
from flextamp.taskfile import read_task


def play(motion, objects, segments, rate, until=None):
    """Sets every configuration of the task in turn (the first `until`), rate per second; returns how many were set."""
    period, played = rospy.Rate(rate), 0
    for played, _ in enumerate(itertools.islice(replay(motion, objects, segments), until), 1):
        period.sleep()
    return played


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem")
    parser.add_argument("task")
    parser.add_argument("--rate", type=float, default=50.0, help="configurations per second (default 50; the rows of a planned path are about 1 cm apart)")
    parser.add_argument("--loop", action="store_true", help="play again and again")
    parser.add_argument("--until", type=int, metavar="N", help="stop after the first N configurations")
    parser.add_argument("--dir", action="append", default=[], metavar="DIR",
                        help="a folder where the problem's relative and package:// files are searched first (repeatable)")
    parser.add_argument("--server", default="/kautham_node", help="the motion server's namespace")
    args = parser.parse_args(rospy.myargv()[1:])
    if not args.rate > 0 or (args.until is not None and args.until < 0):
        parser.error("--rate must be > 0 and --until >= 0")
    try:
        objects, segments = read_task(args.task)
    except ConfigError as e:  # names the file, the line and what is wrong
        print(f"play_task: {e}", file=sys.stderr)
        return 2
    rospy.init_node("play_task", anonymous=True)
    try:
        motion = MotionServer(args.server)
        problem = os.path.abspath(args.problem)  # the server's working directory is not ours
        dirs = [os.path.abspath(d) for d in args.dir]
        motion.open(problem, dirs)
        while True:
            played = play(motion, objects, segments, args.rate, args.until)
            print(f"play_task: {played} configurations of {args.task}", flush=True)
            if not args.loop or rospy.is_shutdown():
                return 0
            motion.open(problem, dirs)  # back to the problem's own scene: nothing attached
    except rospy.ROSInterruptException:  # shut down while playing
        return 0
    except (MotionError, ServerLost, rospy.ROSException) as e:  # ROSException: no server within 30 s
        print(f"play_task: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
