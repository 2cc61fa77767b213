#!/usr/bin/python3
"""Runs two builds of `ff` over the suite side by side, interleaved instance by instance.

For every instance of the suite, the baseline build runs, then the other one, each in its own
process under the CPU limit (as run_suite.py, every plan re-checked with `ff_validate`), so both
see the same load. Prints, and writes into a markdown file: per build, instances solved, how many
by enforced hill-climbing, CPU and states evaluated on the instances both solve; then every
instance where the two differ in being solved or in the search that found the plan, and the
instances whose CPU differs by more than a factor of 2 and 0.5 s.

usage: compare_builds.py --baseline PATH --ff PATH [--limit SECONDS] [--domains a,b] [--suite DIR]
                         [--tsv OUT.tsv] [--markdown OUT.md] [--title TEXT]
"""
import argparse
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "bench"))
from compare_fallbacks import instances, solved  # noqa: E402
from run_suite import RESULT_FIELDS, default_binary, publish, run_one, write_tsv  # noqa: E402

BUILDS = ("baseline", "build")


def report(pairs, limit, title, load_start, load_end):
    both = [p for p in pairs if solved(p["baseline"]) and solved(p["build"])]
    lines = [f"{title}: {len(pairs)} instances, {limit:g} s CPU each, the two builds interleaved instance by "
             f"instance; load average (1 min) {load_start:.1f} at the start, {load_end:.1f} at the end.", "",
             f"| build | solved | by hill-climbing | CPU on the {len(both)} both solve | states evaluated there |",
             "| --- | --- | --- | --- | --- |"]
    for b in BUILDS:
        lines.append("| {} | {} | {} | {:.1f} s | {:,} |".format(
            b, sum(solved(p[b]) for p in pairs), sum(solved(p[b]) and p[b]["search"] == "EHC" for p in pairs),
            sum(p[b]["seconds"] for p in both), sum(int(p[b]["evaluated"]) for p in both)))
    changed = [p for p in pairs if solved(p["baseline"]) != solved(p["build"])
               or (solved(p["baseline"]) and p["baseline"]["search"] != p["build"]["search"])
               or (both and p in both and max(p["baseline"]["seconds"], p["build"]["seconds"]) > 0.5
                   and max(p["baseline"]["seconds"], p["build"]["seconds"])
                   > 2 * min(p["baseline"]["seconds"], p["build"]["seconds"]))]

    def cell(r):
        if not solved(r):
            return f"{r['status']}, {r['seconds']:.2f} s"
        return f"{r['search']}, {r['seconds']:.2f} s, {int(r['evaluated']):,} states, length {r['plan_length']}"

    if changed:
        lines += ["", "| instance | baseline | build |", "| --- | --- | --- |"]
        lines += [f"| {p['domain']}/{p['instance']} | {cell(p['baseline'])} | {cell(p['build'])} |" for p in changed]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default=str(HERE.parents[2] / "shared/benchmarks/pddl"))
    parser.add_argument("--baseline", required=True, help="the ff binary to compare against")
    parser.add_argument("--ff", default=default_binary("ff"))
    parser.add_argument("--validate", default=default_binary("ff_validate"))
    parser.add_argument("--limit", type=float, default=60, help="CPU seconds per run (default 60)")
    parser.add_argument("--domains", default="")
    parser.add_argument("--title", default="Two builds side by side")
    parser.add_argument("--tsv", default=str(HERE / "results/builds.tsv"))
    parser.add_argument("--markdown", default="", help="replace the ff-builds section of this markdown file")
    args = parser.parse_args()
    domains = set(args.domains.split(",")) if args.domains else None
    load_start = os.getloadavg()[0]
    pairs, rows = [], []
    for domain, instance, domain_file, problem_file in instances(args.suite, domains, None):
        pair = {"domain": domain, "instance": instance}
        for b, binary in zip(BUILDS, (args.baseline, args.ff)):
            r = run_one(binary, args.validate, domain_file, problem_file, args.limit, [])
            r.update(domain=domain, instance=instance, build=b)
            pair[b] = r
            rows.append(r)
        pairs.append(pair)
        print(f"{domain}/{instance}: " + "; ".join(
            f"{b} {pair[b]['status']} {pair[b]['search']} {pair[b]['seconds']} s {pair[b]['evaluated']} states"
            for b in BUILDS), flush=True)
    text = report(pairs, args.limit, args.title, load_start, os.getloadavg()[0])
    write_tsv(args.tsv, ["domain", "instance", "build"] + RESULT_FIELDS, rows)
    return publish(text, args.markdown, "ff-builds", rows)


if __name__ == "__main__":
    sys.exit(main())
