#!/usr/bin/python3
"""TAMP client: plans a task from a TAMP configuration file and writes its task file.

usage: rosrun flextamp tamp_client.py CONFIG.xml [--out TASKFILE.xml] [--seed N] [--actions MODULE]... [--dir DIR]...
                                     [--motion /kautham_node] [--planner /ff_node] [--motion-planner NAME] [--no-feedback]
                                     [--max-steps N] [--max-replans N] [--time-budget S]
                                     [--write-problem PATH] [--initial-from-tf] [--tf-timeout S]

A step that fails sends the search back to earlier steps' other choices, then the task planner is
asked again with what failed (--no-feedback: stop at the first failing step, as in the paper).
Besides the task file, TASKFILE.json reports the plans tried. --dir DIR (repeatable, as
kautham_console takes it): where the Kautham problem's relative and package:// files (URDFs,
meshes, control files) are searched first, by the motion server and by the client.

Exit status: 0 task file written; 1 a plan step found no feasible motion (each candidate and why
is printed); 2 configuration error (file and line); 3 the task planner found no plan; 4 a server
did not answer within --timeout, died, is held by another client or had its scene changed by
another caller; 5 the task file or the report could not be written (why is printed; a failed run
keeps its own status); 130 and 143 interrupted by SIGINT and SIGTERM.
"""
import argparse
import json
import os
import sys

import rosgraph
import rospy

from flextamp import actions, deadline, perception
from flextamp.config import read_config
from flextamp.errors import (BudgetSpent, ConfigError, MotionError, OutputError, SceneLost, ServerBusy, ServerLost,
                             StepFailure, TaskPlanningError)
from flextamp.motion import MotionServer
from flextamp.runner import Budget, TampRunner
from flextamp.taskfile import check_destination, check_not_an_input, write_task, write_whole
from flextamp.taskplanner import TaskPlanner
from flextamp.timing import Clock

EXIT = {StepFailure: 1, MotionError: 1, BudgetSpent: 1, ConfigError: 2, TaskPlanningError: 3, ServerLost: 4, OutputError: 5}
KIND = {BudgetSpent: "budget spent: ", ConfigError: "configuration error: ", ServerBusy: "server busy: ", SceneLost: "scene lost: ",
        ServerLost: "server lost: ", MotionError: "motion server refused: ", OutputError: "cannot write: "}


def run(args):
    clock = Clock()
    for module in args.actions:
        actions.load(module)
    report = report_path(args.out)
    check_destination(args.out)
    check_destination(report)
    check_not_an_input(report, [args.out], "the task file (the report is written beside it, named after it)")
    config = read_config(args.config, args.dir)
    for w in config.warnings:
        print(f"warning: {w}")
    inputs = [config.file, config.domain, config.problem, config.kautham, *args.actions,
              *(r.control_file for r in config.robots), *(a.control_file for a in config.actions)]
    outputs = [args.out, report]
    if args.write_problem:
        check_destination(args.write_problem, "--write-problem", "the merged problem")
        check_not_an_input(args.write_problem, outputs, "an output of the run", "--write-problem")
        outputs.append(args.write_problem)
    for output in outputs:
        check_not_an_input(output, inputs, "an input of the run", "--write-problem" if output == args.write_problem else "--out")
    if not rosgraph.is_master_online():  # init_node would wait for it forever
        raise ServerLost(f"no ROS master at {rosgraph.get_master_uri()}")
    rospy.init_node("tamp_client", anonymous=True, disable_signals=True)  # our handlers end the run at once
    perception.take_initial_poses(config, args.initial_from_tf, args.tf_timeout)  # before the servers: "at start"
    try:
        task_planner = TaskPlanner(args.planner, timeout=args.timeout)
        motion = MotionServer(args.motion, timeout=args.timeout)
    except rospy.ROSException as e:
        raise ServerLost(f"{e} (are ff_node and kautham_node running?)")
    # Task planning leaves the motion server idle for up to --timeout: the lease outlasts it.
    motion.take_scene(idle_time=2 * args.timeout + 10, wait=args.timeout)
    runner = TampRunner(config, motion, task_planner, seed=args.seed, feedback=args.feedback,
                        budget=Budget(args.max_steps, args.max_replans, args.time_budget), motion_planner=args.motion_planner,
                        write_problem=args.write_problem)
    failure, written, split = None, False, None
    try:
        result = runner.run()
        motion.give_back_scene()  # never a task file from a scene another caller changed
        write_task(args.out, config.kautham, result.objects, result.segments)
        written = True
    except BaseException as e:
        failure = e
        raise
    finally:
        if not written:
            give_back_quietly(motion)
        split = clock.split(motion.calls, task_planner.calls)
        try:
            write_report(report, args, runner, split, written, failure)
        except OutputError as e:
            if failure is None:
                raise
            print(f"tamp_client: also, {e}", file=sys.stderr)  # the run's own failure keeps its status
    print(f"summary: {len(result.plan)} steps, {len(result.segments)} paths, "
          f"{sum(len(s.rows) for s in result.segments)} configurations; {split.line()}; "
          f"{runner.backtracks} backtracks, {runner.replans} replans, {runner.steps_tried} steps tried, "
          f"{sum(motion.calls.requests.values())} motion server requests")
    print(f"task file: {os.path.abspath(args.out)}")


def give_back_quietly(motion):
    """After a failed or interrupted run: the lease is given back, waiting a second at most; that
    the server is gone or the scene was lost adds nothing to the failure being reported."""
    try:
        motion.give_back_scene(seconds=1)
    except ServerLost:
        pass


def report_path(task_file):
    return os.path.splitext(task_file)[0] + ".json"


def write_report(path, args, runner, split, written, failure):
    """The plans tried, what each was told and how it ended, the counts, the times and the paths
    (those of the prefix kept when it failed); written whole, also when the run failed. `solved`
    means the task file was written."""
    report = {"config": os.path.abspath(args.config), "task_file": os.path.abspath(args.out),
              "solved": written, "feedback": args.feedback, "seed": args.seed, "motion_planner": args.motion_planner,
              "error": None if failure is None else f"{type(failure).__name__}: {failure}",
              "backtracks": runner.backtracks, "replans": runner.replans, "steps_tried": runner.steps_tried,
              "wall_time": round(split.wall, 3), "times": split.report(),
              "paths": [{"kind": s.kind, "configurations": len(s.rows), "length": round(s.length(), 6)} for s in runner.segments],
              "motion_requests": dict(sorted(runner.motion.calls.requests.items())),
              "plans": [vars(p) for p in runner.plans], "failures": runner.history}
    write_whole(path, (json.dumps(report, indent=1) + "\n").encode(), "the report")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config")
    parser.add_argument("--out", help="task file (default: <config>_task.xml next to the configuration)")
    parser.add_argument("--write-problem", metavar="PATH",
                        help="write the PDDL problem merged with the initial facts <Facts> computes from the scene")
    parser.add_argument("--initial-from-tf", action="store_true",
                        help="every <Initial> object's pose from tf at start: its frame=\"..\", else a frame named after its "
                             "kthname (else its name), in <Initial world_frame=\"..\"> (default world); without it, only "
                             "objects given a frame and no pose")
    parser.add_argument("--tf-timeout", type=float, default=5, metavar="S",
                        help="seconds to wait for the objects' tf frames (default 5); a frame missing then is exit 2")
    parser.add_argument("--seed", type=int, default=0, help="seed of the pose-region sampling")
    parser.add_argument("--timeout", type=float, default=60,
                        help="seconds to wait for the servers, for each answer, and for a task plan (exit 4 past it)")
    parser.add_argument("--dir", action="append", default=[], metavar="DIR",
                        help="a folder where the Kautham problem's relative and package:// files are searched first "
                             "(repeatable, as kautham_console's --dir): given to the motion server, used for the control files")
    parser.add_argument("--motion", default="/kautham_node", help="namespace of the motion server's services")
    parser.add_argument("--planner", default="/ff_node", help="namespace of the task planner's PlanPDDL")
    parser.add_argument("--motion-planner", metavar="NAME",
                        help="the motion server's planner for every motion (SetPlannerByName, e.g. omplPRM; default: the problem's)")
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
    deadline.raise_on_interrupts()
    args.out = args.out or os.path.splitext(args.config)[0] + "_task.xml"
    for option, value in (("--timeout", args.timeout), ("--tf-timeout", args.tf_timeout)):
        if not value > 0:
            parser.error(f"{option} must be a number of seconds > 0")
    try:
        run(args)
    except deadline.Interrupted as e:
        print(f"tamp_client: interrupted by {e}: no task file written", file=sys.stderr)
        return 128 + e.signum
    except tuple(EXIT) as e:
        kind = next((k for c, k in KIND.items() if isinstance(e, c)), "")  # the most specific first
        print(f"tamp_client: {kind}{e}", file=sys.stderr)
        return next(status for c, status in EXIT.items() if isinstance(e, c))
    finally:
        rospy.signal_shutdown("tamp_client done")
    return 0


if __name__ == "__main__":
    sys.exit(main())
