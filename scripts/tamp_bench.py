#!/usr/bin/python3
"""Runs the TAMP client over configurations, seeds and motion planners, on worker sets side by side,
and records every run in the benchmark database (table tampRuns) and a markdown summary.

usage: rosrun flextamp tamp_bench.py CONFIG... [--seeds N] [--planner NAME...] [--workers K | --worker-ns NS...]
                                     --db OUT.db [--append] [--summary FILE.md] [--timeout S] [--run-timeout S]

Each run is `tamp_client.py CONFIG --seed S [--motion-planner NAME]` against one worker set (an
ff_node and a kautham_node in a namespace of their own), one run per worker at a time. --workers K
starts K sets here (and a ROS master if none runs) and stops them at the end; --worker-ns names sets
already running, on this host or others (launch/tamp_workers.launch). The configurations are read
first: one that is wrong is refused with its file and line before any run. A run that ends in a
configuration error (exit status 2, e.g. a planner the server does not know) stops the batch. The
database is written whole once every run is done (an existing one only with --append); the summary
goes to stdout and, with --summary, to a file.

Exit status: 0 every run done (whether each solved is in the database); 2 bad input (what and where
is printed); 4 the worker sets did not come up; 5 an output could not be written.
"""
import argparse
import sys
import tempfile

from flextamp.bench import database, tamp
from flextamp.config import read_config
from flextamp.errors import ConfigError, OutputError, ServerLost
from flextamp.taskfile import check_destination, write_whole


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("configs", nargs="+", metavar="CONFIG")
    parser.add_argument("--seeds", type=int, default=1, help="seeds 0 .. N-1 of each configuration and planner (default 1)")
    parser.add_argument("--planner", nargs="+", default=[], metavar="NAME",
                        help="the motion server's planners to compare (default: each problem's own)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=1, help="worker sets started here (default 1)")
    where.add_argument("--worker-ns", nargs="+", metavar="NS", help="namespaces of worker sets already running")
    parser.add_argument("--db", required=True, help="the SQLite database (Planner Arena's, plus tampBatches and tampRuns)")
    parser.add_argument("--append", action="store_true", help="add to the database when it exists")
    parser.add_argument("--summary", metavar="FILE", help="also write the markdown summary to FILE")
    parser.add_argument("--timeout", type=float, default=60, help="each client's --timeout (s)")
    parser.add_argument("--run-timeout", type=float, default=600, help="a client still running after this is killed (s)")
    parser.add_argument("--wait", type=float, default=60, help="seconds the worker sets may take to come up")
    args = parser.parse_args()
    if args.seeds < 1 or (args.worker_ns is None and args.workers < 1):
        parser.error("--seeds and --workers must be at least 1")
    try:
        for config in args.configs:
            read_config(config)   # a bad configuration is refused with its line before anything starts
        if args.summary:
            check_destination(args.summary, "--summary", "the summary")
        db = database.open_database(args.db, args.append)
        with tempfile.TemporaryDirectory(prefix="tamp_bench-") as scratch:   # task files, reports, node logs
            workers = None
            try:
                if args.worker_ns:
                    namespaces = ["/" + ns.strip("/") for ns in args.worker_ns]
                    for ns in namespaces:
                        tamp.wait_for_worker(ns, args.wait)
                else:
                    workers = tamp.LocalWorkers(args.workers, scratch, args.wait)
                    namespaces = workers.namespaces
                job_list = tamp.jobs(args.configs, args.planner, args.seeds)
                print(f"tamp_bench: {len(job_list)} runs on {', '.join(namespaces)}")
                runs, wall = tamp.run_batch(job_list, namespaces, lambda job, worker: tamp.run_client(
                    job, worker, scratch, args.run_timeout, ["--timeout", str(args.timeout)]))
            finally:
                if workers:
                    workers.stop()
        tamp.add_batch(db, runs, namespaces, args.seeds, args.planner, args.configs, wall)
        database.save(db, args.db)
        text = tamp.summary(runs, namespaces, wall)
        print(text, end="")
        if args.summary:
            write_whole(args.summary, text.encode(), "the summary")
        print(f"database: {args.db}")
    except ConfigError as e:
        print(f"tamp_bench: {e}", file=sys.stderr)
        return 2
    except ServerLost as e:
        print(f"tamp_bench: {e}", file=sys.stderr)
        return 4
    except OutputError as e:
        print(f"tamp_bench: cannot write: {e}", file=sys.stderr)
        return 5
    return 0


if __name__ == "__main__":
    sys.exit(main())
