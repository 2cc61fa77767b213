#!/usr/bin/python3
"""The kitchen's configurations that leave choices to the client against the hand-written ones of
the same task, side by side (issue 21): --compare geometry, instance 9 (grasps and placements
from geometry) against instance 4 (hand-written grasp transforms and a pose region); --compare
bases, instance 10 (both cans, nothing written but one element per action: bases sampled too)
against instance 3 (both cans, every configuration written). Each run alternately, R rounds,
through the client against one ff_node and one kautham_node that the caller started (the master at
$ROS_MASTER_URI). Prints a markdown table of the client's wall time (its summary line) per
instance: median, min, max, and the ratio of the medians.

    source install/setup.bash; rosrun flextamp ff_node & rosrun flextamp kautham_node _seed:=1 _ik_time:=3 &
    /usr/bin/python3 bench/run_grasps.py --rounds 5 [--compare geometry|bases]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIGS = os.path.join(ROOT, "demo", "tiago_kitchen", "configs")
PAIRS = {"geometry": (("hand-written (instance 4)", "4_redcan_by_ik.xml"), ("from geometry (instance 9)", "9_redcan_from_geometry.xml")),
         "bases": (("every configuration written (instance 3)", "3_both_cans.xml"),
                   ("nothing written (instance 10)", "10_both_cans_nothing_written.xml"))}


def wall_time(config, out):
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "tamp_client.py"), config, "--out", out],
                       capture_output=True, text=True, timeout=300)
    m = re.search(r"wall ([0-9.]+) s", r.stdout)
    if r.returncode != 0 or not m:
        sys.exit(f"{config}: exit {r.returncode}\n{r.stdout}{r.stderr}")
    choices = re.findall(r": (grasp '[^']+'|placement '[^']+'|base \([^)]+\))", r.stdout)
    return float(m.group(1)), choices


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--compare", choices=sorted(PAIRS), default="geometry")
    args = parser.parse_args()
    pair = PAIRS[args.compare]
    times = {name: [] for name, _ in pair}
    chosen = {}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.rounds):
            for name, file in pair:
                t, choices = wall_time(os.path.join(CONFIGS, file), os.path.join(tmp, "task.xml"))
                times[name].append(t)
                chosen[name] = choices
    print("| configuration | median wall (s) | min | max | chosen |")
    print("| --- | --- | --- | --- | --- |")
    for name, _ in pair:
        t = times[name]
        print(f"| {name} | {statistics.median(t):.2f} | {min(t):.2f} | {max(t):.2f} | {', '.join(chosen[name])} |")
    ratio = statistics.median(times[pair[1][0]]) / statistics.median(times[pair[0][0]])
    print(f"\nratio of the medians: {ratio:.2f} ({args.rounds} rounds, alternating)")


if __name__ == "__main__":
    main()
