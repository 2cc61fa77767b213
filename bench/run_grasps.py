#!/usr/bin/python3
"""Instance 9 (grasps and placements from geometry) against instance 4 (the same task with
hand-written grasp transforms and a pose region), side by side: each run alternately, R rounds,
through the client against one ff_node and one kautham_node that the caller started (the master at
$ROS_MASTER_URI). Prints a markdown table of the client's wall time (its summary line) per
instance: median, min, max, and the ratio of the medians.

    source install/setup.bash; rosrun flextamp ff_node & rosrun flextamp kautham_node _seed:=1 _ik_time:=3 &
    /usr/bin/python3 bench/run_grasps.py --rounds 5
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
PAIR = (("hand-written (instance 4)", "4_redcan_by_ik.xml"), ("from geometry (instance 9)", "9_redcan_from_geometry.xml"))


def wall_time(config, out):
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "tamp_client.py"), config, "--out", out],
                       capture_output=True, text=True, timeout=300)
    m = re.search(r"wall ([0-9.]+) s", r.stdout)
    if r.returncode != 0 or not m:
        sys.exit(f"{config}: exit {r.returncode}\n{r.stdout}{r.stderr}")
    choices = re.findall(r": (grasp '[^']+'|placement '[^']+')", r.stdout)
    return float(m.group(1)), choices


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    times = {name: [] for name, _ in PAIR}
    chosen = {}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.rounds):
            for name, file in PAIR:
                t, choices = wall_time(os.path.join(CONFIGS, file), os.path.join(tmp, "task.xml"))
                times[name].append(t)
                chosen[name] = choices
    print("| configuration | median wall (s) | min | max | chosen |")
    print("| --- | --- | --- | --- | --- |")
    for name, _ in PAIR:
        t = times[name]
        print(f"| {name} | {statistics.median(t):.2f} | {min(t):.2f} | {max(t):.2f} | {', '.join(chosen[name])} |")
    ratio = statistics.median(times[PAIR[1][0]]) / statistics.median(times[PAIR[0][0]])
    print(f"\nratio of the medians: {ratio:.2f} ({args.rounds} rounds, alternating)")


if __name__ == "__main__":
    main()
