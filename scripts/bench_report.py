#!/usr/bin/python3
"""Reads OMPL benchmark logs (kautham_console -b writes them) into the SQLite database Planner
Arena opens, and draws the usual plots.

usage: rosrun flextamp bench_report.py LOG... --db OUT.db [--append] [--plots DIR]

Every log is read before anything is written: a log that is not in OMPL's format is refused with
its file and line, and no database is written. OUT.db is written whole; one that exists is refused
unless --append adds the logs to it. --plots DIR: per experiment, DIR/<experiment>_time.png,
_solved.png, _length.png and _states.png (the plots of an earlier report of that name are replaced).

Exit status: 0 written; 2 a log or an output that cannot be used (why is printed); 5 a file could not
be written.
"""
import argparse
import sys

from flextamp.bench import database
from flextamp.bench.ompl_log import LogError, read_log
from flextamp.errors import ConfigError, OutputError


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("logs", nargs="+", metavar="LOG")
    parser.add_argument("--db", required=True, help="the SQLite database to write (Planner Arena's schema)")
    parser.add_argument("--append", action="store_true", help="add to the database when it exists")
    parser.add_argument("--plots", metavar="DIR", help="folder for the PNG plots")
    args = parser.parse_args()
    try:
        experiments = [read_log(log) for log in args.logs]
        db = database.open_database(args.db, args.append)
        for e in experiments:
            database.add_experiment(db, e)
            print(f"{e.file}: experiment '{e.name}', {len(e.planners)} planners, {sum(len(p.runs) for p in e.planners)} runs")
        database.add_views(db)
        database.save(db, args.db)
        print(f"database: {args.db}")
        if args.plots:
            from flextamp.bench.plots import plot_experiments   # matplotlib only when plotting
            for path in plot_experiments(db, args.plots):
                print(f"plot: {path}")
    except (LogError, ConfigError) as e:
        print(f"bench_report: {e}", file=sys.stderr)
        return 2
    except OutputError as e:
        print(f"bench_report: cannot write: {e}", file=sys.stderr)
        return 5
    return 0


if __name__ == "__main__":
    sys.exit(main())
