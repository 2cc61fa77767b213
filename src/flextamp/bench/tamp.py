"""Batches of TAMP runs: every configuration x motion planner x seed, one tamp_client.py process
per run, spread over worker sets (an ff_node and a kautham_node in a namespace of their own), one
run per worker at a time. What each run's report says (flextamp's JSON report) becomes a row of
the table tampRuns, beside tampBatches, in the database bench_report.py writes (Planner Arena's
tables stay as they are); and a markdown summary."""
import itertools
import json
import os
import queue
import socket
import statistics
import subprocess
import threading
import time
from dataclasses import dataclass
from typing import List, Optional

import rosgraph
from roslib.packages import find_node

from flextamp.errors import ConfigError, ServerLost
from flextamp.bench.database import quoted

CONFIGURATION_ERROR = 2   # tamp_client.py's exit status: the same for every seed, so the batch stops

TABLES = """
CREATE TABLE IF NOT EXISTS tampBatches
  (id INTEGER PRIMARY KEY AUTOINCREMENT, date DATETIME, hostname VARCHAR(1024), workers TEXT, seeds INTEGER,
   planners TEXT, configs TEXT, runs INTEGER, wall_time REAL, throughput REAL);
CREATE TABLE IF NOT EXISTS tampRuns
  (id INTEGER PRIMARY KEY AUTOINCREMENT, batchid INTEGER, config TEXT, seed INTEGER, planner VARCHAR(128), worker VARCHAR(256),
   solved BOOLEAN, exit_status INTEGER, error TEXT, process_time REAL, wall_time REAL, task_time REAL, motion_time REAL,
   ik_time REAL, other_time REAL, backtracks INTEGER, replans INTEGER, steps_tried INTEGER, paths INTEGER,
   path_length REAL, path_lengths TEXT, configurations INTEGER, motion_requests INTEGER,
   FOREIGN KEY (batchid) REFERENCES tampBatches(id) ON DELETE CASCADE);
"""


@dataclass
class Job:
    config: str
    planner: str      # the motion server's planner ("": the problem's own)
    seed: int


@dataclass
class Run:
    job: Job
    worker: str
    exit_status: Optional[int]           # None: killed at the run timeout
    process_time: float                  # the client process, start to exit
    report: Optional[dict] = None        # the client's JSON report (none when it stopped before planning)
    error: str = ""

    def row(self):
        """The tampRuns columns."""
        r = self.report or {}
        times = r.get("times", {})
        paths = r.get("paths", [])
        return {"config": self.job.config, "seed": self.job.seed, "planner": self.job.planner, "worker": self.worker,
                "solved": int(bool(r.get("solved"))), "exit_status": self.exit_status, "error": self.error or r.get("error"),
                "process_time": round(self.process_time, 3), "wall_time": r.get("wall_time"),
                "task_time": times.get("task_planning"), "motion_time": times.get("motion_planning"), "ik_time": times.get("ik"),
                "other_time": times.get("other"), "backtracks": r.get("backtracks"), "replans": r.get("replans"),
                "steps_tried": r.get("steps_tried"), "paths": len(paths) if r else None,
                "path_length": round(sum(p["length"] for p in paths), 6) if r else None,
                "path_lengths": json.dumps([p["length"] for p in paths]) if r else None,
                "configurations": sum(p["configurations"] for p in paths) if r else None,
                "motion_requests": sum(r["motion_requests"].values()) if r.get("motion_requests") else None}


def jobs(configs, planners, seeds) -> List[Job]:
    return [Job(os.path.abspath(c), p, s) for c, p, s in itertools.product(configs, planners or [""], range(seeds))]


class LocalWorkers:
    """K worker sets started here (and a ROS master when none is running), stopped at the end:
    /tamp_bench_w<k>/ff_node and /tamp_bench_w<k>/kautham_node, the node parameters of the demo's rostest."""

    def __init__(self, count, log_dir, wait=60.0):
        self.processes, self.namespaces = [], []
        try:
            if not rosgraph.is_master_online():
                port = _free_port()
                os.environ["ROS_MASTER_URI"] = f"http://localhost:{port}"   # for the nodes and the clients started here
                self._start(["roscore", "-p", str(port)], log_dir, "roscore")
                _wait_until(rosgraph.is_master_online, wait, f"the ROS master on port {port} did not start")
            for k in range(count):
                ns = f"/tamp_bench_w{k}"
                self._start([_node("ff_node"), f"__ns:={ns}"], log_dir, f"w{k}_ff_node")
                self._start([_node("kautham_node"), f"__ns:={ns}", "_seed:=1", "_ik_time:=3"], log_dir, f"w{k}_kautham_node")
                self.namespaces.append(ns)
            for ns in self.namespaces:
                wait_for_worker(ns, wait)
        except BaseException:
            self.stop()
            raise

    def _start(self, command, log_dir, name):
        with open(os.path.join(log_dir, name + ".log"), "wb") as out:
            self.processes.append(subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT))

    def stop(self):
        for p in reversed(self.processes):   # the nodes before the master
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.processes = []


def _node(name):
    found = find_node("flextamp", name)
    if not found:
        raise ConfigError(f"no flextamp executable {name} (is the package built and install/setup.bash sourced?)")
    return found[0]


def _free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def _wait_until(ready, seconds, why):
    give_up = time.monotonic() + seconds
    while not ready():
        if time.monotonic() > give_up:
            raise ServerLost(why)
        time.sleep(0.2)


def wait_for_worker(ns, seconds):
    """Both servers of a worker set answer the master's lookup (their last services advertised)."""
    if not rosgraph.is_master_online():
        raise ServerLost(f"no ROS master at {rosgraph.get_master_uri()} (the worker sets' master)")
    master = rosgraph.Master("/tamp_bench")

    def up():
        try:
            for service in ("ff_node/PlanPDDL", "kautham_node/PlanMotion", "kautham_node/LeaseScene"):
                master.lookupService(f"{ns}/{service}")
            return True
        except (rosgraph.MasterError, OSError):
            return False
    _wait_until(up, seconds, f"the worker set {ns} did not come up within {seconds:g} s (no {ns}/ff_node or {ns}/kautham_node services)")


def run_client(job: Job, worker: str, out_dir, run_timeout=600.0, options=()) -> Run:
    """One tamp_client.py run against the worker set's namespace; its task file and report in out_dir."""
    name = f"{os.path.splitext(os.path.basename(job.config))[0]}_{job.planner or 'own'}_{job.seed}_{worker.strip('/').replace('/', '_')}"
    out = os.path.join(out_dir, name + ".xml")
    command = [_node("tamp_client.py"), job.config, "--out", out, "--seed", str(job.seed),
               "--motion", f"{worker}/kautham_node", "--planner", f"{worker}/ff_node", *options]
    if job.planner:
        command += ["--motion-planner", job.planner]
    began = time.monotonic()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=run_timeout)
        status, stderr = done.returncode, done.stderr
    except subprocess.TimeoutExpired:
        status, stderr = None, f"killed after {run_timeout:g} s (--run-timeout)"
    run = Run(job, worker, status, time.monotonic() - began)
    report = os.path.splitext(out)[0] + ".json"
    if os.path.exists(report):
        with open(report) as f:
            run.report = json.load(f)
    if status != 0:
        run.error = (stderr.strip().splitlines() or [f"exit status {status}"])[-1]
    return run


def run_batch(job_list, workers, run_one, log=print):
    """Every job, each on the first free worker (one run per worker at a time); the runs in job
    order and the batch's wall time. A configuration error (exit status 2) stops the batch: the
    runs not begun are not started, and ConfigError says which run and why."""
    todo = queue.Queue()
    for i, job in enumerate(job_list):
        todo.put((i, job))
    runs = [None] * len(job_list)
    stop = threading.Event()
    failure = []
    lock = threading.Lock()

    def work(worker):
        while not stop.is_set():
            try:
                i, job = todo.get_nowait()
            except queue.Empty:
                return
            run = run_one(job, worker)
            runs[i] = run
            with lock:
                state = "solved" if run.report and run.report.get("solved") else f"exit {run.exit_status}: {run.error}"
                log(f"[{sum(r is not None for r in runs)}/{len(job_list)}] {os.path.basename(job.config)} "
                    f"{job.planner or '(its planner)'} seed {job.seed} on {worker}: {state} ({run.process_time:.2f} s)")
            if run.exit_status == CONFIGURATION_ERROR:
                failure.append(run)
                stop.set()
    began = time.monotonic()
    threads = [threading.Thread(target=work, args=(w,), daemon=True) for w in workers]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.monotonic() - began
    if failure:
        r = failure[0]
        raise ConfigError(f"{os.path.basename(r.job.config)} (planner {r.job.planner or 'its own'}, seed {r.job.seed}): "
                          f"{r.error} (the batch stopped: a configuration error is the same for every run)")
    return runs, wall


def add_batch(db, runs, workers, seeds, planners, configs, wall):
    db.executescript(TABLES)
    cursor = db.execute("INSERT INTO tampBatches (date, hostname, workers, seeds, planners, configs, runs, wall_time, throughput) "
                        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                        (time.strftime("%Y-%m-%d %H:%M:%S"), socket.gethostname(), " ".join(workers), seeds,
                         " ".join(planners) or "", json.dumps([os.path.abspath(c) for c in configs]), len(runs), round(wall, 3),
                         round(len(runs) / wall * 60, 3) if wall > 0 else None))
    batch = cursor.lastrowid
    for run in runs:
        row = {"batchid": batch, **run.row()}
        db.execute(f"INSERT INTO tampRuns ({', '.join(map(quoted, row))}) VALUES ({', '.join('?' * len(row))})", list(row.values()))
    return batch


def _mean(values, digits=3):
    values = [v for v in values if v is not None]
    return f"{statistics.mean(values):.{digits}f}" if values else "-"


def summary(runs, workers, wall):
    """Markdown: the batch in one line, then per configuration and planner the solved runs and the
    means over the runs that have a report."""
    lines = [f"# TAMP batch: {len(runs)} runs on {len(workers)} worker{'s' if len(workers) > 1 else ''} in {wall:.1f} s "
             f"({len(runs) / wall * 60 if wall > 0 else 0:.1f} runs per minute)", "",
             "| configuration | planner | solved | wall (s) | task (s) | motion (s) | IK (s) | other (s) | backtracks | replans "
             "| configurations | path length |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    groups = {}
    for run in runs:
        groups.setdefault((os.path.basename(run.job.config), run.job.planner or "(its own)"), []).append(run.row())
    for (config, planner), rows in groups.items():
        def col(name, digits=3):
            return _mean([r[name] for r in rows], digits)
        lines.append(f"| {config} | {planner} | {sum(r['solved'] for r in rows)}/{len(rows)} | {col('wall_time')} | {col('task_time')} "
                     f"| {col('motion_time')} | {col('ik_time')} | {col('other_time')} | {col('backtracks', 1)} | {col('replans', 1)} "
                     f"| {col('configurations', 0)} | {col('path_length', 2)} |")
    failed = [r for r in runs if r.exit_status != 0]
    if failed:
        lines += ["", "Runs that failed:"] + [f"- {os.path.basename(r.job.config)} {r.job.planner or '(its own)'} seed {r.job.seed} "
                                              f"on {r.worker}: exit {r.exit_status}: {r.error}" for r in failed]
    return "\n".join(lines) + "\n"

