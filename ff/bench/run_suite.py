#!/usr/bin/python3
"""Runs the `ff` command over a PDDL benchmark suite and compares with the reference FF-v2.3.

Each instance runs in its own process under a CPU-time limit; every plan found is re-checked
with `ff_validate`. Writes a TSV of results and prints (or writes into a markdown file) the
per-domain table: solved, median and total CPU time, median plan length, next to the reference.

usage: run_suite.py [--suite DIR] [--ff PATH] [--validate PATH] [--limit SECONDS]
                    [--domains a,b] [--quick SECONDS] [--tsv OUT.tsv] [--markdown OUT.md] [--jobs N]
                    [--ff-args "OPTIONS"] [--plans DIR]
"""
import argparse
import csv
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "bench"))
from docs_section import replace_section  # noqa: E402


def default_binary(name):
    for candidate in (HERE.parents[1] / "install/flextamp/lib/flextamp" / name,):
        if candidate.exists():
            return str(candidate)
    return name


def read_reference(suite):
    ref = {}
    path = Path(suite) / "ff-v2.3-reference.tsv"
    if path.exists():
        with open(path) as f:
            for row in csv.DictReader(f, delimiter="\t"):
                ref[(row["domain"], row["instance"])] = row
    return ref


def run_one(ff, validate, domain_file, problem_file, limit, extra, keep_plan=None):
    with tempfile.TemporaryDirectory() as tmp:
        plan_file = os.path.join(tmp, "plan")

        def limits():
            resource.setrlimit(resource.RLIMIT_CPU, (int(limit), int(limit) + 1))
            resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))

        # stderr (progress lines) to a file: whether hill-climbing gave up, also when the CPU limit ends the run.
        with open(os.path.join(tmp, "stderr"), "w+") as stderr, \
                subprocess.Popen([ff, "-o", domain_file, "-f", problem_file, "--plan-file", plan_file] + extra,
                                 stdout=subprocess.PIPE, stderr=stderr, text=True, preexec_fn=limits) as proc:
            stdout = proc.stdout.read()
            _, status, usage = os.wait4(proc.pid, 0)
            proc.returncode = os.waitstatus_to_exitcode(status)
            stderr.seek(0)
            gave_up = "enforced hill-climbing gave up" in stderr.read()
        cpu = usage.ru_utime + usage.ru_stime
        result = {"seconds": round(cpu, 3), "rss_mb": round(usage.ru_maxrss / 1024, 1),
                  "exit": proc.returncode, "plan_length": "", "valid": "", "search": "", "evaluated": "",
                  "ehc_gave_up": "1" if gave_up else "0"}
        m = re.search(r"evaluating (\d+) states \((\w+)\)", stdout)
        if m:
            result["evaluated"], result["search"] = m.group(1), m.group(2)
        if proc.returncode == 0:
            with open(plan_file) as f:
                result["plan_length"] = sum(1 for line in f if line.strip())
            check = subprocess.run([validate, domain_file, problem_file, plan_file], capture_output=True, text=True)
            result["valid"] = "1" if check.returncode == 0 else "0"
            if check.returncode != 0:
                result["why_invalid"] = (check.stdout + check.stderr).strip()
            if keep_plan:
                Path(keep_plan).parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(plan_file, keep_plan)
        result["status"] = {0: "solved", 1: "unsolvable", 2: "error", 3: "timeout", 4: "memory-limit"}.get(
            proc.returncode, "cpu-timeout" if proc.returncode in (-9, -24, 152, 137) else f"exit{proc.returncode}")
        if proc.returncode < 0:
            result["status"] = "cpu-timeout"
        return result


def median(values):
    return statistics.median(values) if values else float("nan")


def table(rows, ref):
    by_domain = {}
    for r in rows:
        by_domain.setdefault(r["domain"], []).append(r)
    lines = ["| domain | instances | solved | ref solved | median s | ref median s | total s | ref total s "
             "| median length | ref median length |", "|" + " --- |" * 10]
    totals = {"n": 0, "solved": 0, "ref": 0}
    both_ours, both_ref, len_ours, len_ref = [], [], [], []
    for domain in sorted(by_domain):
        rs = by_domain[domain]
        ours = [r for r in rs if r["status"] == "solved" and r["valid"] == "1"]
        refs = [ref.get((domain, r["instance"])) for r in rs]
        ref_solved = [x for x in refs if x and x["solved"] == "1"]
        lines.append("| {} | {} | {} | {} | {:.3f} | {:.3f} | {:.2f} | {:.2f} | {} | {} |".format(
            domain, len(rs), len(ours), len(ref_solved),
            median([r["seconds"] for r in ours]), median([float(x["seconds"]) for x in ref_solved]),
            sum(r["seconds"] for r in ours), sum(float(x["seconds"]) for x in ref_solved),
            median([r["plan_length"] for r in ours]), median([int(x["plan_length"]) for x in ref_solved])))
        totals["n"] += len(rs)
        totals["solved"] += len(ours)
        totals["ref"] += len(ref_solved)
        for r in ours:
            x = ref.get((domain, r["instance"]))
            if x and x["solved"] == "1":
                both_ours.append(r["seconds"])
                both_ref.append(float(x["seconds"]))
                len_ours.append(r["plan_length"])
                len_ref.append(int(x["plan_length"]))
    lines.append("| **all** | {} | {} | {} | | | | | | |".format(totals["n"], totals["solved"], totals["ref"]))
    summary = ("On the {} instances both solve: median CPU {:.3f} s (reference {:.3f} s), total {:.2f} s "
               "(reference {:.2f} s), median plan length {} (reference {}).").format(
        len(both_ours), median(both_ours), median(both_ref), sum(both_ours), sum(both_ref),
        median(len_ours), median(len_ref))
    missed = sorted(f"{d}/{i}" for (d, i), x in ref.items() if x["solved"] == "1"
                    and any(r["domain"] == d and r["instance"] == i and r["status"] != "solved" for r in rows))
    return "\n".join(lines), summary, missed


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default=str(HERE.parents[2] / "shared/benchmarks/pddl"))
    parser.add_argument("--ff", default=default_binary("ff"))
    parser.add_argument("--validate", default=default_binary("ff_validate"))
    parser.add_argument("--limit", type=float, default=60)
    parser.add_argument("--domains", default="")
    parser.add_argument("--quick", type=float, default=0,
                        help="only instances the reference solves in under this many seconds")
    parser.add_argument("--tsv", default=str(HERE / "results/suite.tsv"))
    parser.add_argument("--markdown", default="", help="replace the FF section of this markdown file")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--ff-args", default="", help="extra options for ff, e.g. '-s bfs'")
    parser.add_argument("--plans", default="",
                        help="keep every plan as DIR/DOMAIN/INSTANCE.plan (compare two builds with diff -r)")
    parser.add_argument("--from-tsv", default="", help="run nothing: report on the results of an earlier run")
    args = parser.parse_args()
    if args.from_tsv:
        with open(args.from_tsv) as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        for r in rows:
            r["seconds"], r["rss_mb"] = float(r["seconds"]), float(r["rss_mb"])
            r["plan_length"] = int(r["plan_length"]) if r["plan_length"] else ""
        return report(rows, read_reference(args.suite), args.markdown)

    ref = read_reference(args.suite)
    wanted = set(args.domains.split(",")) if args.domains else None
    jobs = []
    for domain_dir in sorted(p for p in Path(args.suite).iterdir() if p.is_dir()):
        if wanted and domain_dir.name not in wanted:
            continue
        for problem in sorted(domain_dir.glob("*.pddl")):
            if "domain" in problem.name:
                continue
            r = ref.get((domain_dir.name, problem.name))
            if args.quick and not (r and r["solved"] == "1" and float(r["seconds"]) < args.quick):
                continue
            jobs.append((domain_dir.name, problem.name, str(domain_dir / "domain.pddl"), str(problem)))

    def work(job):
        domain, instance, domain_file, problem_file = job
        keep = os.path.join(args.plans, domain, instance + ".plan") if args.plans else None
        result = run_one(args.ff, args.validate, domain_file, problem_file, args.limit, args.ff_args.split(), keep)
        result.update(domain=domain, instance=instance)
        print(f"{domain}/{instance}: {result['status']} {result['seconds']} s length {result['plan_length']} "
              f"{'INVALID ' + result.get('why_invalid', '') if result['valid'] == '0' else ''}", flush=True)
        return result

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(work, jobs))

    write_tsv(args.tsv, ["domain", "instance"] + RESULT_FIELDS + ["ehc_gave_up"], rows)
    return report(rows, ref, args.markdown)


# What run_one measures of a run, as the scripts' TSV tables write it.
RESULT_FIELDS = ["status", "seconds", "plan_length", "valid", "search", "evaluated", "rss_mb"]


def publish(text, markdown, section, rows):
    """Prints a script's report and puts it in markdown's generated section (when a file is
    named); the exit status: 1 when some plan was invalid."""
    print("\n" + text)
    if markdown:
        replace_section(markdown, section, text)
    return 1 if any(r["valid"] == "0" for r in rows) else 0


def write_tsv(path, fields, rows):
    """The rows' fields as a tab-separated table at path, written whole (a temporary file, then renamed)."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(path).with_suffix(".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, delimiter="\t", extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def report(rows, ref, markdown):
    text, summary, missed = table(rows, ref)
    out = text + "\n\n" + summary + "\n"
    if missed:
        out += "\nSolved by the reference but not by us: " + ", ".join(missed) + "\n"
    invalid = [f"{r['domain']}/{r['instance']}" for r in rows if r["valid"] == "0"]
    if invalid:
        out += "\nINVALID plans: " + ", ".join(invalid) + "\n"
    out += "\nPeak RSS: {:.1f} MB at most.\n".format(max((r["rss_mb"] for r in rows), default=0))
    return publish(out, markdown, "ff-suite", rows)


if __name__ == "__main__":
    sys.exit(main())
