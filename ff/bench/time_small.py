#!/usr/bin/python3
"""Times whole `ff` processes on small tasks, several builds side by side in one run.

Start-up, dynamic linking, parsing, grounding set-up and output weigh most on tasks of a few
milliseconds, so each measurement is a whole process (fork, exec, plan, exit). The builds run
interleaved (A B A B ...) so that a change of machine load hits all of them alike. Prints the
median wall-clock and CPU (user + sys) milliseconds per instance and build, and the ratio to the
first build.

usage: time_small.py --ff NAME=PATH [--ff NAME=PATH ...] [--runs N] [--suite DIR]
                     [--instances domain/problem.pddl,...] [--quick SECONDS]
  --quick S: instead of --instances, every instance the reference FF solves in under S seconds
             (median over instances of each instance's median is printed too).
"""
import argparse
import csv
import os
import statistics
import subprocess
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
DEFAULT_INSTANCES = "miconic/s10-0.pddl,gripper/prob01.pddl,logistics00/probLOGISTICS-4-0.pddl,blocks/probBLOCKS-4-0.pddl"


def run_once(ff, domain, problem):
    start = time.perf_counter()
    proc = subprocess.Popen([ff, "-o", domain, "-f", problem], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{ff} failed on {problem}")
    return wall * 1000, (usage.ru_utime + usage.ru_stime) * 1000


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ff", action="append", required=True, help="NAME=PATH of a build of ff")
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--suite", default=str(HERE.parents[2] / "shared/benchmarks/pddl"))
    parser.add_argument("--instances", default=DEFAULT_INSTANCES)
    parser.add_argument("--quick", type=float, default=0)
    args = parser.parse_args()
    builds = [tuple(b.split("=", 1)) for b in args.ff]
    suite = Path(args.suite)
    if args.quick:
        with open(suite / "ff-v2.3-reference.tsv") as f:
            names = [f"{r['domain']}/{r['instance']}" for r in csv.DictReader(f, delimiter="\t")
                     if r["solved"] == "1" and float(r["seconds"]) < args.quick]
    else:
        names = args.instances.split(",")
    rows = []
    for name in names:
        domain_dir, problem = name.split("/")
        domain, problem = str(suite / domain_dir / "domain.pddl"), str(suite / domain_dir / problem)
        wall = {b: [] for b, _ in builds}
        cpu = {b: [] for b, _ in builds}
        for _ in range(args.runs):
            for b, path in builds:
                w, c = run_once(path, domain, problem)
                wall[b].append(w)
                cpu[b].append(c)
        rows.append((name, {b: statistics.median(wall[b]) for b, _ in builds}, {b: statistics.median(cpu[b]) for b, _ in builds}))
        if not args.quick:
            first = builds[0][0]
            print(f"{name}: " + ", ".join(
                f"{b} wall {rows[-1][1][b]:.2f} ms cpu {rows[-1][2][b]:.2f} ms ({rows[-1][1][b] / rows[-1][1][first]:.2f}x)"
                for b, _ in builds), flush=True)
    if args.quick or len(rows) > 1:
        first = builds[0][0]
        for b, _ in builds:
            w = statistics.median(r[1][b] for r in rows)
            c = statistics.median(r[2][b] for r in rows)
            print(f"median over {len(rows)} instances, {b}: wall {w:.2f} ms, cpu {c:.2f} ms "
                  f"({w / statistics.median(r[1][first] for r in rows):.2f}x wall)")


if __name__ == "__main__":
    main()
