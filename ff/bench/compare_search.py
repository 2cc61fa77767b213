#!/usr/bin/python3
"""Compares how `ff` searches with how the reference FF-v2.3 searched, instance by instance.

The reference TSV of the suite records for every instance whether FF-v2.3's enforced hill-climbing
succeeded (search EHC) or it fell back to best-first search (BFS), and how many states it
evaluated. This runs `ff` on each instance (progress lines on) and prints, per domain, how often
both end in hill-climbing, how often only one does, and how often the evaluation counts are equal
(a sign that hill-climbing and the goal agenda behave as FF's); then every instance where FF's
hill-climbing succeeded and ours gave up, with our reason. A run that ends without a plan (the time
limit) counts for neither search.

usage: compare_search.py [--suite DIR] [--ff PATH] [--limit SECONDS] [--jobs N] [--domains a,b]
"""
import argparse
import csv
import re
import subprocess
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent


def run(ff, suite, row, limit):
    domain = Path(suite) / row["domain"]
    try:
        done = subprocess.run([ff, "-o", str(domain / "domain.pddl"), "-f", str(domain / row["instance"]), "-t", str(limit)],
                              capture_output=True, text=True, timeout=limit + 10)
        # A run the time limit ends prints its states too, under the search it was in: no plan, no search.
        out, err = (done.stdout, done.stderr) if done.returncode == 0 else ("", done.stderr)
    except subprocess.TimeoutExpired:
        out, err = "", ""
    searched = re.search(r"evaluating (\d+) states \((\w+)\)", out)
    gave_up = re.search(r"enforced hill-climbing gave up \((.*?)\)", err)
    return {"search": searched.group(2) if searched else "-", "evaluated": searched.group(1) if searched else "",
            "why": gave_up.group(1) if gave_up else ""}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default=str(HERE.parents[2] / "shared" / "benchmarks" / "pddl"))
    parser.add_argument("--ff", default=str(HERE.parents[1] / "install/flextamp/lib/flextamp/ff"))
    parser.add_argument("--limit", type=float, default=10, help="seconds per instance (default 10)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--domains", default="", help="comma-separated domains (default: all)")
    args = parser.parse_args()
    with open(Path(args.suite) / "ff-v2.3-reference.tsv") as f:
        rows = [r for r in csv.DictReader(f, delimiter="\t")
                if not args.domains or r["domain"] in args.domains.split(",")]
    with ThreadPoolExecutor(args.jobs) as pool:
        ours = list(pool.map(lambda r: run(args.ff, args.suite, r, args.limit), rows))
    counts = defaultdict(lambda: defaultdict(int))
    lost = []
    for ref, our in zip(rows, ours):
        c = counts[ref["domain"]]
        c["instances"] += 1
        ref_ehc, our_ehc = ref["search"] == "EHC", our["search"] == "EHC"
        c["both EHC"] += ref_ehc and our_ehc
        c["FF only"] += ref_ehc and not our_ehc
        c["ours only"] += our_ehc and not ref_ehc
        c["same count"] += ref_ehc and our_ehc and ref["evaluated_states"] == our["evaluated"]
        if ref_ehc and not our_ehc:
            lost.append(f"{ref['domain']}/{ref['instance']}: FF {ref['evaluated_states']} states by EHC; "
                        f"ours {our['evaluated'] or '-'} by {our['search']} ({our['why'] or 'no reason printed'})")
    columns = ["instances", "both EHC", "FF only", "ours only", "same count"]
    print("| domain | " + " | ".join(columns) + " |")
    print("| --- " * (len(columns) + 1) + "|")
    total = defaultdict(int)
    for domain in sorted(counts):
        print(f"| {domain} | " + " | ".join(str(counts[domain][k]) for k in columns) + " |")
        for k in columns:
            total[k] += counts[domain][k]
    print("| **all** | " + " | ".join(str(total[k]) for k in columns) + " |")
    print("\nFF's hill-climbing succeeded, ours gave up:")
    for line in lost:
        print("- " + line)


if __name__ == "__main__":
    main()
