#!/usr/bin/python3
"""Compares the searches behind enforced hill-climbing on the instances where it gives up.

Runs the first search (default `ehc`) on every instance of the suite; where its hill-climbing gives
up (its progress says so, also when the CPU limit ends the run), runs the other searches on that
instance right after, so that they are interleaved instance by instance under the same load. Every
plan is re-checked with `ff_validate` (as run_suite.py). Prints, and writes into a markdown file,
per search: solved, total CPU, CPU and median plan length on the instances all solve; then the
instances one by one, with the load average at the start and the end.

usage: compare_fallbacks.py [--searches ehc,ehc-lazy] [--limit SECONDS] [--instances d/p,...] [--suite DIR]
                            [--domains a,b] [--tsv OUT.tsv] [--markdown OUT.md]
"""
import argparse
import os
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1] / "bench"))
from run_suite import RESULT_FIELDS, default_binary, publish, run_one, write_tsv  # noqa: E402


def instances(suite, domains, only):
    for domain_dir in sorted(p for p in Path(suite).iterdir() if p.is_dir()):
        if domains and domain_dir.name not in domains:
            continue
        for problem in sorted(domain_dir.glob("*.pddl")):
            if "domain" in problem.name or (only and f"{domain_dir.name}/{problem.name}" not in only):
                continue
            yield domain_dir.name, problem.name, str(domain_dir / "domain.pddl"), str(problem)


def solved(row):
    return row["status"] == "solved" and row["valid"] == "1"


def report(rows, searches, limit, load_start, load_end):
    by_instance = {}
    for r in rows:
        by_instance.setdefault((r["domain"], r["instance"]), {})[r["search_name"]] = r
    names = sorted(by_instance)
    all_solve = [k for k in names if all(solved(by_instance[k][s]) for s in searches)]
    lines = [f"{len(names)} instances where `-s {searches[0]}`'s hill-climbing gives up, {limit:g} s CPU each, "
             f"the searches interleaved instance by instance; load average (1 min) {load_start:.1f} at the start, "
             f"{load_end:.1f} at the end.", "",
             f"| search | solved (of {len(names)}) | CPU, all {len(names)} | CPU on the {len(all_solve)} all solve "
             "| median length there |", "| --- | --- | --- | --- | --- |"]
    for s in searches:
        mine = [by_instance[k][s] for k in names]
        there = [by_instance[k][s] for k in all_solve]
        lines.append("| `{}` | {} | {:.1f} s | {:.1f} s | {} |".format(
            s, sum(solved(r) for r in mine), sum(r["seconds"] for r in mine), sum(r["seconds"] for r in there),
            statistics.median([r["plan_length"] for r in there]) if there else "-"))
    lines += ["", "| instance | " + " | ".join(f"`{s}` CPU s, length" for s in searches) + " |",
              "| --- |" + " --- |" * len(searches)]
    for k in names:
        cells = []
        for s in searches:
            r = by_instance[k][s]
            cells.append(f"{r['seconds']:.2f}, {r['plan_length']}" if solved(r) else f"{r['seconds']:.2f}, {r['status']}")
        lines.append(f"| {k[0]}/{k[1]} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default=str(HERE.parents[2] / "shared/benchmarks/pddl"))
    parser.add_argument("--ff", default=default_binary("ff"))
    parser.add_argument("--validate", default=default_binary("ff_validate"))
    parser.add_argument("--limit", type=float, default=60, help="CPU seconds per run (default 60)")
    parser.add_argument("--searches", default="ehc,ehc-lazy",
                        help="comma-separated; the first, a search with hill-climbing, picks the instances")
    parser.add_argument("--domains", default="")
    parser.add_argument("--instances", default="",
                        help="comma-separated DOMAIN/INSTANCE.pddl: only these (default: the whole suite)")
    parser.add_argument("--tsv", default=str(HERE / "results/fallbacks.tsv"))
    parser.add_argument("--markdown", default="", help="replace the ff-fallbacks section of this markdown file")
    args = parser.parse_args()
    searches = args.searches.split(",")
    if len(searches) < 2:
        parser.error("--searches needs at least two searches")
    domains = set(args.domains.split(",")) if args.domains else None
    only = set(args.instances.split(",")) if args.instances else None
    load_start = os.getloadavg()[0]
    rows = []
    for domain, instance, domain_file, problem_file in instances(args.suite, domains, only):
        first = run_one(args.ff, args.validate, domain_file, problem_file, args.limit, ["-s", searches[0]])
        if first["ehc_gave_up"] != "1":
            continue
        for s in searches:
            r = first if s == searches[0] else run_one(args.ff, args.validate, domain_file, problem_file, args.limit,
                                                       ["-s", s])
            r.update(domain=domain, instance=instance, search_name=s)
            rows.append(r)
            print(f"{domain}/{instance} -s {s}: {r['status']} {r['seconds']} s length {r['plan_length']}", flush=True)
    text = report(rows, searches, args.limit, load_start, os.getloadavg()[0])
    write_tsv(args.tsv, ["domain", "instance", "search_name"] + RESULT_FIELDS, rows)
    return publish(text, args.markdown, "ff-fallbacks", rows)


if __name__ == "__main__":
    sys.exit(main())
