#!/usr/bin/python3
"""TAMP client: plans a task from a TAMP configuration file and writes its task file.

usage: rosrun flextamp tamp_client.py CONFIG.xml [--out TASKFILE.xml] [--seed N]

Exit status: 0 task file written; 1 a plan step found no feasible motion (each candidate and why
is printed); 2 configuration error (file and line); 3 the task planner found no plan; 4 a server
did not answer.
"""
import argparse
import os
import sys
import time

import rospy

from flextamp.config import ConfigError, read_config
from flextamp.motion import MotionError, MotionServer
from flextamp.runner import StepFailure, TampRunner, TaskPlanningError
from flextamp.srv import Plan
from flextamp.taskfile import write_task


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config")
    parser.add_argument("--out", help="task file (default: <config>_task.xml next to the configuration)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the pose-region sampling")
    parser.add_argument("--timeout", type=float, default=30, help="seconds to wait for the servers")
    args = parser.parse_args(rospy.myargv()[1:])
    out = args.out or os.path.splitext(args.config)[0] + "_task.xml"
    try:
        config = read_config(args.config)
    except ConfigError as e:
        print(f"tamp_client: configuration error: {e}", file=sys.stderr)
        return 2
    rospy.init_node("tamp_client", anonymous=True)
    try:
        rospy.wait_for_service("/FFPlan", timeout=args.timeout)
        ff = rospy.ServiceProxy("/FFPlan", Plan, persistent=True)
        motion = MotionServer(timeout=args.timeout)
    except rospy.ROSException as e:
        print(f"tamp_client: {e} (are ff_node and kautham_node running?)", file=sys.stderr)
        return 4

    def task_planner(problem, domain):
        response = ff(problem=problem, domain=domain)
        return list(response.plan) if response.response else None

    start = time.monotonic()
    runner = TampRunner(config, motion, task_planner, seed=args.seed)
    try:
        result = runner.run()
    except ConfigError as e:
        print(f"tamp_client: configuration error: {e}", file=sys.stderr)
        return 2
    except TaskPlanningError as e:
        print(f"tamp_client: {e}", file=sys.stderr)
        return 3
    except StepFailure as e:
        print(f"tamp_client: {e}", file=sys.stderr)
        return 1
    except (MotionError, rospy.ServiceException) as e:
        print(f"tamp_client: motion server error: {e}", file=sys.stderr)
        return 1
    objects = [(o.kautham_name, o.pose) for o in config.objects]
    write_task(out, config.kautham, objects, result.segments)
    motion_time = sum(r.planning_time for r in result.reports)
    wall = time.monotonic() - start
    print(f"summary: {len(result.plan)} steps, {len(result.segments)} paths, "
          f"{sum(len(s.rows) for s in result.segments)} configurations; task planning {result.task_planning_time:.3f} s, "
          f"motion planning {motion_time:.3f} s, wall {wall:.3f} s (ROS and the rest {wall - motion_time - result.task_planning_time:.3f} s)")
    print(f"task file: {os.path.abspath(out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
