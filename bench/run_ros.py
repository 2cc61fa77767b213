#!/usr/bin/python3
"""ROS benchmark: the motion server's service round trips next to the same work in-process, and
each kitchen instance's wall time split as the client's summary splits it (the motion server's
answers, IK, the task planner, the client's own work, the rest), with the backtracks and replans
it took. Starts its own master, ff_node and kautham_node on port 11511.
Prints the tables; with --markdown FILE replaces the ROS section there.

usage: bench/run_ros.py [--calls N] [--markdown docs/benchmarks.md]
"""
import argparse
import glob
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

from docs_section import replace_section

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "install/flextamp/lib/flextamp"
ARM = ROOT / "demo/tiago_kitchen/tiago_kitchen_arm_A.xml"


def percentile(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(p * (len(values) - 1) + 0.5))]


def start_servers(env):
    procs = [subprocess.Popen(["roscore", "-p", "11511"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    for _ in range(100):
        if subprocess.run(["rosnode", "list"], env=env, capture_output=True).returncode == 0:
            break
        time.sleep(0.2)
    procs.append(subprocess.Popen([str(LIB / "ff_node")], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    procs.append(subprocess.Popen([str(LIB / "kautham_node"), "_ik_link:=arm_tool_link", "_ik_time:=3", "_seed:=1"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    return procs


def service_figures(calls):
    import rospy
    from flextamp import srv
    rospy.init_node("bench_ros", anonymous=True)
    for name in ("OpenProblem", "CheckCollision", "SetQuery", "GetPath", "GetLastPlanComputationTime"):
        rospy.wait_for_service("/kautham_node/" + name, timeout=30)
    proxy = lambda n, k: rospy.ServiceProxy("/kautham_node/" + n, k, persistent=True)
    assert proxy("OpenProblem", srv.OpenProblem)(problem=str(ARM), dir=[]).response
    text = ARM.read_text()
    init = [float(x) for x in text.split("<Init>")[1].split("</Init>")[0].split()]
    goal = [float(x) for x in text.split("<Goal>")[1].split("</Goal>")[0].split()]
    check = proxy("CheckCollision", srv.CheckCollision)
    times = []
    for _ in range(calls):
        t = time.perf_counter()
        check(config=init)
        times.append(time.perf_counter() - t)
    set_query, get_path = proxy("SetQuery", srv.SetQuery), proxy("GetPath", srv.GetPath)
    last = proxy("GetLastPlanComputationTime", srv.GetLastPlanComputationTime)
    round_trips, planning = [], []
    for _ in range(20):
        t = time.perf_counter()
        set_query(init=init, goal=goal)
        rows = get_path().response
        round_trips.append(time.perf_counter() - t)
        planning.append(last().time)
    return times, round_trips, planning, len(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--markdown", default="")
    args = parser.parse_args()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:11511", ROS_HOSTNAME="localhost")
    os.environ.update(ROS_MASTER_URI="http://localhost:11511", ROS_HOSTNAME="localhost")
    procs = start_servers(env)
    try:
        checks, trips, planning, rows = service_figures(args.calls)
        bench = subprocess.run([str(LIB / "kautham_bench"), str(ARM), "--runs", "5"], capture_output=True, text=True).stdout
        rate = float(bench.split("|")[10])  # kautham_bench's "collision checks/s" column
        lines = ["| measure | median | p99 / p90 | in-process |", "| --- | --- | --- | --- |",
                 f"| CheckCollision round trip ({args.calls} calls, persistent rospy proxy) | {1e3 * statistics.median(checks):.3f} ms "
                 f"| p99 {1e3 * percentile(checks, 0.99):.3f} ms | {1e3 / rate:.4f} ms per check |",
                 f"| SetQuery + GetPath, arm query (20 runs, {rows} rows) | {1e3 * statistics.median(trips):.1f} ms "
                 f"| p90 {1e3 * percentile(trips, 0.9):.1f} ms | planning {1e3 * statistics.median(planning):.1f} ms (median) |"]
        lines += ["", "| instance | steps | backtracks | replans | motion server s | IK s | task planner s | client s | the rest s | wall s |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for config in sorted(glob.glob(str(ROOT / "demo/tiago_kitchen/configs/*.xml"))):
            out = subprocess.run([str(LIB / "tamp_client.py"), config, "--out", "/tmp/bench_task.xml"], env=env,
                                 capture_output=True, text=True)
            m = re.search(r"summary: (\d+) steps.*; wall ([\d.]+) s = motion server ([\d.]+) s .*\+ IK ([\d.]+) s \+ task planner ([\d.]+) s "
                          r"\+ client ([\d.]+) s \+ the rest ([\d.]+) s; (\d+) backtracks, (\d+) replans", out.stdout)
            if not m:
                sys.exit(f"{config}: {out.stdout}{out.stderr}")
            steps, wall, motion, ik, task, client, rest, backtracks, replans = m.groups()
            lines.append(f"| {os.path.basename(config)} | {steps} | {backtracks} | {replans} | {motion} | {ik} | {task} | {client} | {rest} | {wall} |")
    finally:
        for p in reversed(procs):
            p.terminate()
    table = "\n".join(lines) + "\n"
    print(table)
    if args.markdown:
        replace_section(args.markdown, "ros", table)


if __name__ == "__main__":
    main()
