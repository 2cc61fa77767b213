"""bench_report.py, installed: OMPL's benchmark logs (one kautham_console -b writes, one made by
hand in OMPL's published format) into Planner Arena's database, and the PNG plots; bad logs
refused with the file and the line, and then no database is written."""
import os
import sqlite3
import subprocess
from pathlib import Path

import pytest
from PIL import Image
from roslib.packages import find_node

ROOT = Path(__file__).resolve().parents[3]
REAL = ROOT / "test/data/kautham/real"
PUBLISHED = ROOT / "test/data/bench/ompl_published.log"
REPORT = find_node("flextamp", "bench_report.py")[0]   # the first found: install space before the sources
CONSOLE = find_node("flextamp", "kautham_console")[0]
TABLES = {"experiments", "plannerConfigs", "enums", "runs", "progress"}   # what Planner Arena reads


def report(*args):
    return subprocess.run([REPORT, *map(str, args)], capture_output=True, text=True, timeout=120)


def rows(db, query):
    with sqlite3.connect(db) as c:
        return c.execute(query).fetchall()


def assert_pngs(folder, names):
    for name in names:
        picture = Image.open(folder / name)
        assert picture.format == "PNG", name
        picture.verify()   # a whole, valid file
        assert Image.open(folder / name).size[0] >= 300, name


@pytest.fixture(scope="module")
def console_log(tmp_path_factory):
    """The maze of test_benchmark.cpp: its PRM (as PRM10) and RRT-Connect, 2 runs each."""
    folder = tmp_path_factory.mktemp("console")
    maze = (REAL / "maze_prm.xml").read_text()
    rrtc = maze.replace("<Name>omplPRM</Name>", "<Name>omplRRTConnect</Name>").replace('name="MaxNearestNeighbors">10<', 'name="Range">0.1<')
    assert rrtc != maze
    (folder / "rrtc.xml").write_text(rrtc)
    (folder / "bench.xml").write_text(f"""<?xml version="1.0"?>
<Benchmark Name="maze">
  <Problem File="{REAL / 'maze_prm.xml'}" PlannerAlias="PRM10"/>
  <Problem File="rrtc.xml"/>
  <Parameter Name="maxTime" Value="5"/>
  <Parameter Name="runCount" Value="2"/>
  <Parameter Name="displayProgress" Value="false"/>
  <Parameter Name="saveConsoleOutput" Value="false"/>
</Benchmark>
""")
    run = subprocess.run([CONSOLE, "-b", folder / "bench.xml", "--seed", "1", "--dir", REAL], capture_output=True, text=True,
                         timeout=300, cwd=folder)
    assert run.returncode == 0, run.stdout + run.stderr
    return folder / "maze.log"


def test_console_log_into_planner_arenas_database_and_plots(console_log, tmp_path):
    db, plots = tmp_path / "maze.db", tmp_path / "plots"
    out = report(console_log, "--db", db, "--plots", plots)
    assert out.returncode == 0, out.stderr
    assert f"{console_log}: experiment 'maze', 2 planners, 4 runs" in out.stdout
    assert TABLES <= {name for (name,) in rows(db, "SELECT name FROM sqlite_master WHERE type = 'table'")}
    assert rows(db, "SELECT name, runcount, timelimit, version FROM experiments") == [("maze", 2, 5.0, "OMPL 0.0.0")]  # Debian's OMPL writes no number
    runs = rows(db, "SELECT plannerConfigs.name, solved, time, graph_states, status FROM runs JOIN plannerConfigs "
                    "ON runs.plannerid = plannerConfigs.id ORDER BY runs.id")
    assert [r[0] for r in runs] == ["geometric_PRM10"] * 2 + ["geometric_RRTConnect"] * 2
    assert all(r[1] in (0, 1) and 0 <= r[2] <= 6 and r[3] > 0 for r in runs), runs
    assert [r[1] for r in runs[2:]] == [1, 1], "RRT-Connect solves the maze (test_benchmark.cpp)"
    statuses = dict(rows(db, "SELECT value, description FROM enums WHERE name = 'status'"))
    assert {statuses[r[4]] for r in runs[2:]} == {"Exact solution"}
    assert rows(db, "SELECT count(*) FROM bestPlannerConfigs") == [(2,)]
    assert_pngs(plots, ["maze_time.png", "maze_solved.png", "maze_length.png", "maze_states.png"])


def test_hand_made_log_in_omples_published_format(tmp_path):
    db = tmp_path / "cubicles.db"
    out = report(PUBLISHED, "--db", db, "--plots", tmp_path)
    assert out.returncode == 0, out.stderr
    assert rows(db, "SELECT name, totaltime, timelimit, memorylimit, runcount, version, hostname, seed, num_dofs, clearance, "
                    "cpuinfo FROM experiments") == [("cubicles", 7.5, 10.0, 1000.0, 3, "OMPL 1.5.2", "handmade-host", "42", 6, 0.25,
                                                     "Model name: A hand-made CPU\n")]
    assert rows(db, "SELECT id, name, settings FROM plannerConfigs") == [(1, "geometric_RRTConnect", "range = 0.5\n;"),
                                                                         (2, "geometric_RRTstar", "")]
    assert rows(db, "SELECT plannerid, graph_states, solved, solution_length, status, time, memory FROM runs ORDER BY id") == [
        (1, 120, 1, 4.25, 6, 0.5, 1.5), (1, 80, 1, 3.75, 6, 0.25, 1.25), (1, 400, 0, None, 4, 10.01, 2.0),
        (2, 900, 1, 3.5, 6, 10.01, 3.0), (2, 950, 1, 3.25, 5, 10.01, 3.5), (2, 870, 1, None, 5, 10.01, 3.0)]
    assert rows(db, "SELECT runid, time, iterations, best_cost FROM progress ORDER BY runid, time") == [
        (4, 0.0, 10, None), (4, 5.0, 500, 4.5), (4, 10.0, 900, 3.5), (5, 0.0, 12, None), (5, 5.0, 480, 4.25),
        (5, 10.0, 950, 3.25), (6, 0.0, 9, None), (6, 5.0, 470, None)]
    assert len(rows(db, "SELECT * FROM enums WHERE name = 'status'")) == 10
    assert rows(db, "SELECT description FROM enums WHERE value = 6") == [("Exact solution",)]
    # RRTstar solves every run, RRTConnect two of three: the best configuration first
    assert rows(db, "SELECT plannerid, avg_solved FROM bestPlannerConfigs") == [(2, 1.0), (1, 2 / 3)]
    assert_pngs(tmp_path, ["cubicles_time.png", "cubicles_solved.png", "cubicles_length.png", "cubicles_states.png"])


def test_an_existing_database_is_added_to_only_with_append(tmp_path):
    db = tmp_path / "all.db"
    assert report(PUBLISHED, "--db", db).returncode == 0
    before = db.read_bytes()
    out = report(PUBLISHED, "--db", db)
    assert out.returncode == 5 and f"the database {db} exists: give --append" in out.stderr
    assert db.read_bytes() == before
    assert report(PUBLISHED, "--db", db, "--append").returncode == 0
    assert rows(db, "SELECT id, name FROM experiments") == [(1, "cubicles"), (2, "cubicles")]
    assert rows(db, "SELECT count(*) FROM plannerConfigs") == [(2,)], "the same configurations are shared"
    assert rows(db, "SELECT count(*) FROM runs") == [(12,)]


def bad_log(tmp_path, name, lines):
    path = tmp_path / name
    path.write_text("".join(line + "\n" for line in lines))
    return path


@pytest.mark.parametrize("name, cut, expected", [
    ("truncated.log", lambda lines: lines[:35], ":36: expected run 3 of 3 of geometric_RRTConnect: 6 values, each followed by '; ', "
                                                "the log ends here"),
    ("header.log", lambda lines: ["Experimnt cubicles"] + lines[2:],
     ":1: expected 'Experiment NAME' (the first line of an OMPL benchmark log, after its version), got 'Experimnt cubicles'"),
    ("values.log", lambda lines: [line.replace("80; 1; 3.75; 6;", "80; 1; 3.75;") for line in lines],
     ":35: expected run 2 of 3 of geometric_RRTConnect: 6 values (one per property), got 5"),
    ("boolean.log", lambda lines: [line.replace("80; 1; 3.75", "80; yes; 3.75") for line in lines],
     ":35: expected run 2 of 3 of geometric_RRTConnect, solved: a BOOLEAN value, got 'yes'"),
    ("unclosed.log", lambda lines: lines[:13] + lines[14:], ":59: expected '|>>>' closing the CPU information opened at line 12, "
                                                           "the log ends here"),
    ("enum.log", lambda lines: [line.replace("80; 1; 3.75; 6;", "80; 1; 3.75; 12;") for line in lines],
     ":35: expected run 2 of 3 of geometric_RRTConnect, status: a value of the enum 'status' (0 to 9), got 12"),
])
def test_bad_logs_say_where_and_write_no_database(tmp_path, name, cut, expected):
    lines = PUBLISHED.read_text().splitlines()
    log = bad_log(tmp_path, name, cut(lines))
    db = tmp_path / "out.db"
    out = report(PUBLISHED, log, "--db", db, "--plots", tmp_path / "plots")
    assert out.returncode == 2, out.stdout + out.stderr
    assert f"bench_report: {log}{expected}" in out.stderr
    assert not db.exists() and not (tmp_path / "plots").exists()
    assert not [f for f in os.listdir(tmp_path) if f.startswith(".flextamp-")], "no temporary file left"
