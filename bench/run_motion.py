#!/usr/bin/python3
"""Motion planning benchmark: RRT-Connect on the TIAGo kitchen's arm and base queries and the
free-flyer fixture (50 seeded runs each: median and 90th percentile planning time), collision checks
per second on one core, and IK of the arm's tool at random collision-free poses from the folded arm.
Prints the table; with --markdown FILE replaces its motion section.

usage: bench/run_motion.py [--runs N] [--markdown docs/benchmarks.md]
"""
import argparse
import subprocess
import sys
from pathlib import Path

from docs_section import replace_section

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ["demo/tiago_kitchen/tiago_kitchen_arm_A.xml", "demo/tiago_kitchen/tiago_kitchen_base.xml",
            "test/data/kautham/freeflyer/lshape_through_hole.xml"]
IK_HEADER = ("| problem | IK of | found | median ms | p90 ms |\n| --- | --- | --- | --- | --- |")
HEADER = ("| problem | controls | solved | median plan ms | p90 plan ms | median solve+simplify ms "
          "| collision checks/s | random states free | load ms |\n" + "|" + " --- |" * 9)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--markdown", default="")
    parser.add_argument("--bench", default=str(ROOT / "install/flextamp/lib/flextamp/kautham_bench"))
    args = parser.parse_args()
    rows = []
    for problem in PROBLEMS:
        out = subprocess.run([args.bench, str(ROOT / problem), "--runs", str(args.runs)], capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"kautham_bench failed on {problem}: {out.stderr}")
        rows.append(out.stdout.strip())
    ik = subprocess.run([args.bench, str(ROOT / PROBLEMS[0]), "--runs", str(args.runs), "--ik", "arm_tool_link"],
                        capture_output=True, text=True)
    if ik.returncode != 0:
        sys.exit(f"kautham_bench --ik failed: {ik.stderr}")
    table = (HEADER + "\n" + "\n".join(rows) + "\n\n" + IK_HEADER + "\n" + ik.stdout.strip() + "\n")
    print(table)
    if args.markdown:
        replace_section(args.markdown, "motion", table)


if __name__ == "__main__":
    main()
