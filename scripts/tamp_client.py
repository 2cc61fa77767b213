#!/usr/bin/python3
"""TAMP client: plans a task from a TAMP configuration file and writes its task file.

usage: rosrun flextamp tamp_client.py CONFIG.xml [--out TASKFILE.xml] [--seed N] [--actions MODULE]...
                                     [--motion /kautham_node] [--planner /ff_node]

Exit status: 0 task file written; 1 a plan step found no feasible motion (each candidate and why
is printed); 2 configuration error (file and line); 3 the task planner found no plan; 4 a server
did not answer.
"""
import argparse
import os
import sys
import time

import rosgraph
import rospy

from flextamp import actions
from flextamp.config import read_config
from flextamp.errors import ConfigError, MotionError, ServerLost, StepFailure, TaskPlanningError
from flextamp.motion import MotionServer
from flextamp.runner import TampRunner
from flextamp.taskfile import check_destination, write_task
from flextamp.taskplanner import TaskPlanner

EXIT = {StepFailure: 1, MotionError: 1, ConfigError: 2, TaskPlanningError: 3, ServerLost: 4}


def run(args):
    for module in args.actions:
        actions.load(module)
    check_destination(args.out)
    config = read_config(args.config)
    for w in config.warnings:
        print(f"warning: {w}")
    if not rosgraph.is_master_online():  # init_node would wait for it forever
        raise ServerLost(f"no ROS master at {rosgraph.get_master_uri()}")
    rospy.init_node("tamp_client", anonymous=True)
    try:
        task_planner = TaskPlanner(args.planner, timeout=args.timeout)
        motion = MotionServer(args.motion, timeout=args.timeout)
    except rospy.ROSException as e:
        raise ServerLost(f"{e} (are ff_node and kautham_node running?)")
    start = time.monotonic()
    result = TampRunner(config, motion, task_planner, seed=args.seed).run()
    write_task(args.out, config.kautham, result.objects, result.segments)
    motion_time = sum(r.planning_time for r in result.reports)
    wall = time.monotonic() - start
    print(f"summary: {len(result.plan)} steps, {len(result.segments)} paths, "
          f"{sum(len(s.rows) for s in result.segments)} configurations; task planning {result.task_planning_time:.3f} s, "
          f"motion planning {motion_time:.3f} s, wall {wall:.3f} s (ROS and the rest {wall - motion_time - result.task_planning_time:.3f} s)")
    print(f"task file: {os.path.abspath(args.out)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config")
    parser.add_argument("--out", help="task file (default: <config>_task.xml next to the configuration)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the pose-region sampling")
    parser.add_argument("--timeout", type=float, default=30, help="seconds to wait for the servers")
    parser.add_argument("--motion", default="/kautham_node", help="namespace of the motion server's services")
    parser.add_argument("--planner", default="/ff_node", help="namespace of the task planner's PlanPDDL")
    parser.add_argument("--actions", action="append", default=[], metavar="MODULE",
                        help="a Python module or .py file registering action handlers (repeatable)")
    args = parser.parse_args(rospy.myargv()[1:])
    args.out = args.out or os.path.splitext(args.config)[0] + "_task.xml"
    try:
        run(args)
    except tuple(EXIT) as e:
        kind = {ConfigError: "configuration error: ", ServerLost: "server lost: ",
                MotionError: "motion server refused: "}.get(type(e), "")
        print(f"tamp_client: {kind}{e}", file=sys.stderr)
        return EXIT[type(e)]
    return 0


if __name__ == "__main__":
    sys.exit(main())
