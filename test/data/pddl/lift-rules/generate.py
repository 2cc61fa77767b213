#!/usr/bin/python3
"""Writes a lift-rules problem: FLOORS floors, PASSENGERS passengers, random with SEED.

Each passenger has an origin and a destination; a few are VIPs, non-stop, in one of two groups
that must not ride together, need an attendant, or may not be taken to one floor.

usage: generate.py FLOORS PASSENGERS SEED > problem.pddl
"""
import random
import sys


def problem(floors, passengers, seed):
    rng = random.Random(seed)
    names = [f"p{i}" for i in range(passengers)]
    init = ["(lift-at f0)"]
    init += [f"(above f{i} f{j})" for i in range(floors) for j in range(i + 1, floors)]
    for p in names:
        origin, destination = rng.sample(range(floors), 2)
        init += [f"(origin {p} f{origin})", f"(destin {p} f{destination})"]
        kind = rng.random()
        for bound, rule in ((0.06, "vip"), (0.10, "nonstop"), (0.18, "group-a"), (0.26, "group-b"),
                            (0.30, "needs-company"), (0.40, "attendant")):
            if kind < bound:
                init.append(f"({rule} {p})")
                break
        if rng.random() < 0.05:
            barred = rng.choice([f for f in range(floors) if f not in (origin, destination)])
            init.append(f"(no-access {p} f{barred})")
    if any("needs-company" in x for x in init) and not any("attendant" in x for x in init):
        init.append(f"(attendant {names[-1]})")
    goal = " ".join(f"(served {p})" for p in names)
    objects = " ".join(f"f{i}" for i in range(floors)) + " - floor " + " ".join(names) + " - passenger"
    return (f"(define (problem lift-{floors}-{passengers}-{seed}) (:domain lift-rules) (:objects {objects})\n"
            f" (:init {' '.join(init)})\n (:goal (and {goal})))\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.stdout.write(problem(*map(int, sys.argv[1:])))
