#!/usr/bin/python3
"""TAMP client: plans a task from a TAMP configuration file and writes its task file.

usage: rosrun flextamp tamp_client.py CONFIG.xml [--out TASKFILE.xml] [--seed N] [--actions MODULE]...
                                     [--motion /kautham_node] [--planner /ff_node] [--no-feedback]
                                     [--max-steps N] [--max-replans N] [--time-budget S]

A step that fails sends the search back to earlier steps' other choices, then the task planner is
asked again with what failed (--no-feedback: stop at the first failing step, as in the paper).
Besides the task file, TASKFILE.json reports the plans tried.

Exit status: 0 task file written; 1 a plan step found no feasible motion (each candidate and why
is printed); 2 configuration error (file and line); 3 the task planner found no plan; 4 a server
did not answer.
"""
import argparse
import json
import os
import sys
import time

import rosgraph
import rospy

from flextamp import actions
from flextamp.config import read_config
from flextamp.errors import ConfigError, MotionError, ServerLost, StepFailure, TaskPlanningError
from flextamp.motion import MotionServer
from flextamp.runner import Budget, TampRunner
from flextamp.taskfile import check_destination, write_task, write_whole
from flextamp.taskplanner import TaskPlanner

EXIT = {StepFailure: 1, MotionError: 1, ConfigError: 2, TaskPlanningError: 3, ServerLost: 4}


def run(args):
    for module in args.actions:
        actions.load(module)
    check_destination(args.out)
    check_destination(report_path(args.out))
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
    runner = TampRunner(config, motion, task_planner, seed=args.seed, feedback=args.feedback,
                        budget=Budget(args.max_steps, args.max_replans, args.time_budget))
    try:
        result = runner.run()
        write_task(args.out, config.kautham, result.objects, result.segments)
    finally:
        write_report(report_path(args.out), args, runner, time.monotonic() - start)
    motion_time = sum(r.planning_time for r in result.reports)
    wall = time.monotonic() - start
    print(f"summary: {len(result.plan)} steps, {len(result.segments)} paths, "
          f"{sum(len(s.rows) for s in result.segments)} configurations; task planning {result.task_planning_time:.3f} s, "
          f"motion planning {motion_time:.3f} s, wall {wall:.3f} s (ROS and the rest {wall - motion_time - result.task_planning_time:.3f} s); "
          f"{runner.backtracks} backtracks, {runner.replans} replans, {runner.steps_tried} steps tried")
    print(f"task file: {os.path.abspath(args.out)}")


def report_path(task_file):
    return os.path.splitext(task_file)[0] + ".json"


def write_report(path, args, runner, wall):
    """The plans tried, what each was told and how it ended, and the counts; written whole, also
    when the run failed."""
    report = {"config": os.path.abspath(args.config), "task_file": os.path.abspath(args.out),
              "solved": bool(runner.plans) and runner.plans[-1].outcome == "solved", "feedback": args.feedback,
              "backtracks": runner.backtracks, "replans": runner.replans, "steps_tried": runner.steps_tried,
              "wall_time": round(wall, 3), "plans": [vars(p) for p in runner.plans], "failures": runner.history}
    write_whole(path, (json.dumps(report, indent=1) + "\n").encode())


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
    parser.add_argument("--no-feedback", dest="feedback", action="store_false",
                        help="stop at the first step that fails (the paper's client): no backtracking, no replanning")
    defaults = Budget()
    parser.add_argument("--max-steps", type=int, default=defaults.steps_per_plan,
                        help="steps tried (a choice planned) for one task plan before replanning")
    parser.add_argument("--max-replans", type=int, default=defaults.replans)
    parser.add_argument("--time-budget", type=float, default=defaults.seconds, help="seconds for the whole search")
    args = parser.parse_args(rospy.myargv()[1:])
    args.out = args.out or os.path.splitext(args.config)[0] + "_task.xml"
    try:
        run(args)
    except tuple(EXIT) as e:
        cause = next(c for c in EXIT if isinstance(e, c))
        kind = {ConfigError: "configuration error: ", ServerLost: "server lost: ",
                MotionError: "motion server refused: "}.get(cause, "")
        print(f"tamp_client: {kind}{e}", file=sys.stderr)
        return EXIT[cause]
    return 0


if __name__ == "__main__":
    sys.exit(main())
