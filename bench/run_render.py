#!/usr/bin/python3
"""Render benchmark (issue 25, item 13): render_task.py's wall time, peak memory and snapshot
size on the heavy-mesh arm's 4-step task (demo/arm_table/tools/make_models.py: visual meshes of
about 120,000 triangles, coarse collision meshes) and on the kitchen demo's first task, this
build's renderer side by side with a baseline one (a kautham_snapshot binary and the
flextamp/render.py it went with, kept aside from an earlier build) in the same run.

usage: bench/run_render.py [--baseline-snapshot BIN --baseline-render render.py] [--markdown docs/benchmarks.md]

Peak memory: the largest resident set of the renderer and every process it waited for
(getrusage of a fresh process's children).
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from docs_section import replace_section

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "install/flextamp/lib/flextamp"
KITCHEN = (ROOT / "demo/tiago_kitchen/tiago_kitchen_base.xml", ROOT / "test/data/task/redcan_a_to_b.xml")
# Runs render_task(problem, task, png, gif, snapshot) of a render.py given by path, in a fresh
# process, and prints the peak RSS (kB) of it and its children.
PROBE = """
import importlib.util, resource, sys
spec = importlib.util.spec_from_file_location("render_under_test", sys.argv[1])
module = importlib.util.module_from_spec(spec)
spec.loader.exec_module(module)
module.render_task(*sys.argv[3:7], snapshot=sys.argv[2])
own, children = (resource.getrusage(w).ru_maxrss for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
print(max(own, children))
"""


def env():
    python = [str(p) for p in (ROOT / "install/flextamp/lib/python3/dist-packages",) if p.exists()]
    return {**os.environ, "PYTHONPATH": os.pathsep.join(python + [os.environ.get("PYTHONPATH", "")])}


def render(render_py, snapshot, problem, task, out):
    began = time.monotonic()
    run = subprocess.run([sys.executable, "-c", PROBE, render_py, snapshot, problem, task, out / "story.png", out / "task.gif"],
                         capture_output=True, text=True, env=env())
    wall = time.monotonic() - began
    if run.returncode != 0:
        sys.exit(f"{render_py}: {run.stderr}")
    return wall, int(run.stdout.split()[-1]) / 1024


def snapshot_size(snapshot, problem, task, out):
    data = out / "frames.json"
    subprocess.run([snapshot, problem, task, data, "--frames", "40"], check=True, capture_output=True)
    return data.stat().st_size / 1e6


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--baseline-snapshot")
    parser.add_argument("--baseline-render")
    parser.add_argument("--markdown")
    args = parser.parse_args()
    variants = [("this build", str(ROOT / "src/flextamp/render.py"), str(LIB / "kautham_snapshot"))]
    if args.baseline_snapshot:
        variants.insert(0, ("baseline", args.baseline_render, args.baseline_snapshot))
    lines = ["| task | renderer | wall s | peak MB | snapshot JSON MB |", "| --- | --- | --- | --- | --- |"]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        made = subprocess.run([sys.executable, ROOT / "demo/arm_table/tools/make_models.py", tmp / "arm"], check=True,
                              capture_output=True, text=True).stdout
        triangles = made.split("visual triangles: ")[1].strip()
        tasks = [(f"heavy-mesh arm, 4 steps ({triangles} visual triangles)", tmp / "arm/heavy_arm_blocks.xml", tmp / "arm/heavy_arm_task.xml"),
                 ("kitchen, instance 1 (3 steps)", *KITCHEN)]
        for label, problem, task in tasks:
            for name, render_py, snapshot in variants:
                out = tmp / "out"
                out.mkdir(exist_ok=True)
                wall, peak = render(render_py, snapshot, problem, task, out)
                size = snapshot_size(snapshot, problem, task, out)
                lines.append(f"| {label} | {name} | {wall:.2f} | {peak:.0f} | {size:.2f} |")
                print(lines[-1], flush=True)
    table = "\n".join(lines) + "\n"
    print(table)
    if args.markdown:
        replace_section(args.markdown, "render", table)


if __name__ == "__main__":
    main()
