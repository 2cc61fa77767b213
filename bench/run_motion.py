#!/usr/bin/python3
"""Motion planning benchmark, our motion check against a Kautham-like baseline in the same run.

For every problem: RRT-Connect (or the file's planner) over seeded runs with our motion check
(conservative advancement, `swept`) and with Kautham's (`kautham`: OMPL's DiscreteMotionValidator,
exact FCL checks Range / 5 apart), one after the other: success, median and 90th percentile
planning time (a failed run counts with its time limit), solve+simplify; the motion check alone on
2,000 straight motions of one Range from random free states (motions/s, and states/s: the states
one resolution apart that those motions hold); exact collision checks/s of random states. Then the
ratios ours / baseline; for the problems of test/data/kautham/real, their meshes' trees built with our fit
and with FCL's (build time, distance queries). With --markdown FILE it replaces that file's motion section.

usage: bench/run_motion.py [--runs N] [--markdown docs/benchmarks.md] [PROBLEM.xml ...]
"""
import argparse
import subprocess
import sys
from pathlib import Path

from docs_section import replace_section

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ["demo/tiago_kitchen/tiago_kitchen_arm_A.xml", "demo/tiago_kitchen/tiago_kitchen_base.xml",
            "test/data/kautham/freeflyer/lshape_through_hole.xml"] + \
    sorted(str(p.relative_to(ROOT)) for p in (ROOT / "test/data/kautham/real").glob("*.xml"))
CHECKS = ["swept", "kautham"]
HEADER = ("| problem | check | controls | solved | median plan ms | p90 plan ms | median solve+simplify ms "
          "| motions/s | states/s | collision checks/s | random states free | load ms |\n" + "|" + " --- |" * 12)
RATIO_HEADER = ("| problem | solved (ours / Kautham-like) | median plan time, ours / baseline "
                "| motion check states/s, ours / baseline |\n| --- | --- | --- | --- |")
MESH_HEADER = ("| problem | meshes | triangles | tree build ms, ours | FCL's fit | ratio | distance queries "
               "| mean us, ours | FCL's fit | ratio |\n" + "|" + " --- |" * 10)
IK_HEADER = ("| problem | IK of | found | median ms | p90 ms |\n| --- | --- | --- | --- | --- |")


def run(bench, args):
    out = subprocess.run([bench] + args, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"kautham_bench {' '.join(args)} failed: {out.stderr}")
    return out.stdout.strip()


def cells(row):
    return [c.strip() for c in row.strip("|").split("|")]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--markdown", default="")
    parser.add_argument("--bench", default=str(ROOT / "install/flextamp/lib/flextamp/kautham_bench"))
    parser.add_argument("problems", nargs="*", default=PROBLEMS)
    args = parser.parse_args()
    rows, ratios = [], []
    for problem in args.problems:
        by_check = {}
        for check in CHECKS:
            row = run(args.bench, [str(ROOT / problem), "--runs", str(args.runs), "--check", check])
            print(row, flush=True)
            rows.append(row)
            by_check[check] = cells(row)
        ours, base = by_check["swept"], by_check["kautham"]
        plan = float(ours[4]) / float(base[4]) if float(base[4]) > 0 else float("nan")
        states = float(ours[8]) / float(base[8]) if float(base[8]) > 0 else float("nan")
        ratios.append(f"| {ours[0]} | {ours[3]} / {base[3]} | {plan:.3g} | {states:.3g} |")
    meshes = [run(args.bench, [str(ROOT / problem), "--runs", "3", "--meshes"]) for problem in args.problems if "/real/" in problem]
    ik = run(args.bench, [str(ROOT / PROBLEMS[0]), "--runs", str(args.runs), "--ik", "arm_tool_link"])
    table = (HEADER + "\n" + "\n".join(rows) + "\n\n" + RATIO_HEADER + "\n" + "\n".join(ratios) + "\n\n" +
             (MESH_HEADER + "\n" + "\n".join(meshes) + "\n\n" if meshes else "") + IK_HEADER + "\n" + ik + "\n")
    print(table)
    if args.markdown:
        replace_section(args.markdown, "motion", table)


if __name__ == "__main__":
    main()
