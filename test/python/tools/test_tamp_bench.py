"""tamp_bench.py, installed: a batch of the kitchen's first instance on two worker sets it starts
itself (with a ROS master of its own), every run a row of tampRuns with its times, counts and
paths, and the markdown summary; bad input refused before any run, or by the first run, with no
database written. And launch/tamp_workers.launch, as far as one host can check it: the nodes and
commands roslaunch would start."""
import os
import socket
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
import roslaunch.config
from roslib.packages import find_node

ROOT = Path(__file__).resolve().parents[3]
CONFIG = ROOT / "demo/tiago_kitchen/configs/1_redcan_a_to_b.xml"
BENCH = find_node("flextamp", "tamp_bench.py")[0]   # the first found: install space before the sources


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def bench(*args, timeout=600):
    """With a master URI nobody serves: tamp_bench starts its own master and worker sets."""
    env = {**os.environ, "ROS_MASTER_URI": f"http://localhost:{free_port()}", "ROS_HOSTNAME": "localhost"}
    return subprocess.run([BENCH, *map(str, args)], capture_output=True, text=True, timeout=timeout, env=env)


def rows(db, query):
    with sqlite3.connect(db) as c:
        return c.execute(query).fetchall()


def test_two_workers_record_every_run_beside_planner_arenas_tables(tmp_path):
    db, summary = tmp_path / "tamp.db", tmp_path / "summary.md"
    made = subprocess.run([find_node("flextamp", "bench_report.py")[0], ROOT / "test/data/bench/ompl_published.log", "--db", db],
                          capture_output=True, text=True, timeout=60)
    assert made.returncode == 0, made.stderr
    out = bench(CONFIG, "--seeds", 2, "--planner", "omplRRTConnect", "--workers", 2, "--db", db, "--summary", summary, "--append")
    assert out.returncode == 0, out.stdout + out.stderr
    assert rows(db, "SELECT name FROM experiments") == [("cubicles",)] and rows(db, "SELECT count(*) FROM runs") == [(6,)]
    assert rows(db, "SELECT id, runs, workers, seeds, planners FROM tampBatches") == [
        (1, 2, "/tamp_bench_w0 /tamp_bench_w1", 2, "omplRRTConnect")]
    runs = rows(db, "SELECT seed, planner, worker, solved, exit_status, error, task_time, motion_time, ik_time, other_time, "
                    "wall_time, backtracks, replans, paths, path_length, configurations, motion_requests FROM tampRuns ORDER BY seed")
    assert [r[:2] for r in runs] == [(0, "omplRRTConnect"), (1, "omplRRTConnect")]
    assert {r[2] for r in runs} == {"/tamp_bench_w0", "/tamp_bench_w1"}, "one run on each worker set"
    for (seed, _, _, solved, status, error, task, motion, ik, other, wall, backtracks, replans, paths, length, confs,
         requests) in runs:
        assert (solved, status, error) == (1, 0, None)
        assert task > 0 and motion > 0 and ik >= 0 and other >= 0
        assert abs(task + motion + ik + other - wall) < 0.01
        assert (backtracks, replans) == (0, 0)
        assert paths >= 3 and length > 0 and confs > paths and requests > 10   # instance 1: pick, move, place
    text = summary.read_text()
    assert text.startswith("# TAMP batch: 2 runs on 2 workers in ")
    assert "| 1_redcan_a_to_b.xml | omplRRTConnect | 2/2 |" in text
    assert text in out.stdout


def test_a_planner_the_server_does_not_know_stops_the_batch_and_writes_nothing(tmp_path):
    db = tmp_path / "tamp.db"
    out = bench(CONFIG, "--seeds", 3, "--planner", "RRT", "--db", db)
    assert out.returncode == 2, out.stdout + out.stderr
    assert "tamp_bench: 1_redcan_a_to_b.xml (planner RRT, seed 0): " in out.stderr
    assert "tamp_client: configuration error: --motion-planner RRT: SetPlannerByName: unknown planner 'RRT' (known: " in out.stderr
    assert "the batch stopped" in out.stderr
    assert not db.exists()


def test_bad_input_is_refused_before_any_run(tmp_path):
    db = tmp_path / "tamp.db"
    bad = tmp_path / "bad.xml"
    bad.write_text(CONFIG.read_text().replace("<Problemfiles>", "<Problemfile>", 1).replace("</Problemfiles>", "</Problemfile>", 1))
    out = bench(bad, "--db", db, timeout=60)
    assert out.returncode == 2 and f"tamp_bench: {bad}:" in out.stderr, out.stderr
    out = bench(tmp_path / "none.xml", "--db", db, timeout=60)
    assert out.returncode == 2 and "none.xml" in out.stderr, out.stderr
    db.write_bytes(b"")
    out = bench(CONFIG, "--db", db, timeout=60)
    assert out.returncode == 5 and "exists: give --append" in out.stderr, out.stderr
    assert "tamp_bench_w0" not in out.stdout, "no worker started"


def test_the_multi_machine_launch_file_puts_each_worker_set_on_its_host(monkeypatch):
    """Read as roslaunch reads it (its machines not contacted); the env-loader run here as ssh would run it there."""
    launch = ROOT / "launch/tamp_workers.launch"
    nodes = subprocess.run(["roslaunch", "--nodes", launch, "workers:=3"], capture_output=True, text=True, timeout=60)
    assert nodes.returncode == 0, nodes.stderr
    assert nodes.stdout.split() == [f"/w{k}/{n}" for k in range(3) for n in ("ff_node", "kautham_node")]
    monkeypatch.setattr(sys, "argv", ["roslaunch", "workers:=3", "host2:=pc2.example"])
    config = roslaunch.config.load_config_default([str(launch)], None, assign_machines=False)
    hosts = {(n.namespace, n.name): config.machines[n.machine_name].address for n in config.nodes}
    assert hosts == {(f"/w{k}/", n): "pc2.example" if k == 2 else "localhost" for k in range(3) for n in ("ff_node", "kautham_node")}
    loader = config.machines["m2"].env_loader
    assert config.params["/w2/kautham_node/seed"].value == 1
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")}   # a login's environment, no ROS in it
    found = subprocess.run([loader, "rospack", "find", "flextamp"], capture_output=True, text=True, env=env, timeout=60)
    assert found.returncode == 0 and (Path(found.stdout.strip()) / "package.xml").is_file(), found.stdout + found.stderr
