#!/usr/bin/python3
"""How promptly `ff` stops at its limits: wall-clock seconds from start to exit on tasks that would
run for hours, past the limit given (the figures the gtests of the limits no longer assert on time).

Tasks (the gtests' own, ff/test/test_planner.cpp): a search over 2^40 toggle states (-t 0.3), one
action of 60 parameters over 8 objects, 8^60 bindings to ground (-t 1), a forall goal of 60^5 atoms
(-m 64, then -t 1). Each is run --runs times; the median and the worst are printed.

usage: ff/bench/limits.py [--ff PATH] [--runs N]
"""
import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
EXIT_NAMES = {0: "solved", 1: "unsolvable", 3: "time limit", 4: "memory limit"}


def toggles(n):
    objects = "".join(f" b{i}" for i in range(n))
    goals = "".join(f" (on b{i})" for i in range(n))
    domain = """(define (domain toggles) (:predicates (on ?b) (off ?b))
  (:action set :parameters (?b) :precondition (not (on ?b)) :effect (and (on ?b) (not (off ?b))))
  (:action reset :parameters (?b) :precondition (on ?b) :effect (and (off ?b) (not (on ?b)))))"""
    return domain, f"(define (problem t) (:domain toggles) (:objects{objects}) (:init) (:goal (and (off b0){goals})))"


def wide_action():
    params = "".join(f" ?v{i}" for i in range(60))
    pre = "".join(f" (o ?v{i})" for i in range(60))
    domain = f"(define (domain wide) (:predicates (o ?x) (g)) (:action a :parameters ({params}) :precondition (and{pre}) :effect (g)))"
    objects = " ".join(f"o{i}" for i in range(1, 9))
    init = " ".join(f"(o o{i})" for i in range(1, 9))
    return domain, f"(define (problem w) (:domain wide) (:objects {objects}) (:init {init}) (:goal (g)))"


def wide_goal():
    domain = ("(define (domain fan) (:requirements :adl) (:predicates (r ?a ?b ?c ?d ?e))"
              " (:action set :parameters (?a ?b ?c ?d ?e) :precondition () :effect (r ?a ?b ?c ?d ?e)))")
    objects = "".join(f" x{i}" for i in range(60))
    return domain, f"(define (problem f) (:domain fan) (:objects{objects}) (:init) (:goal (forall (?a ?b ?c ?d ?e) (r ?a ?b ?c ?d ?e))))"


CASES = [("search, 2^40 states", toggles(40), ["-t", "0.3"]),
         ("grounding, 8^60 bindings", wide_action(), ["-t", "1"]),
         ("grounding, 60^5 goal atoms", wide_goal(), ["-m", "64", "-t", "30"]),
         ("grounding, 60^5 goal atoms", wide_goal(), ["-m", "0", "-t", "1"])]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ff", default=str(HERE.parents[1] / "install/flextamp/lib/flextamp/ff"))
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    print("| task | limits | stopped by | median s | worst s |\n| --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, (domain, problem), limits) in enumerate(CASES):
            domain_file, problem_file = Path(tmp) / f"d{k}.pddl", Path(tmp) / f"p{k}.pddl"
            domain_file.write_text(domain)
            problem_file.write_text(problem)
            seconds, statuses = [], set()
            for _ in range(args.runs):
                start = time.perf_counter()
                status = subprocess.run([args.ff, "-o", str(domain_file), "-f", str(problem_file), "-q"] + limits,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
                seconds.append(time.perf_counter() - start)
                statuses.add(EXIT_NAMES.get(status, f"exit {status}"))
            print(f"| {name} | {' '.join(limits)} | {', '.join(sorted(statuses))} | {statistics.median(seconds):.2f} | "
                  f"{max(seconds):.2f} |", flush=True)


if __name__ == "__main__":
    main()
