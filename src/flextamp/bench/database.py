"""The SQLite database Planner Arena reads (OMPL's "benchmark database schema": experiments,
plannerConfigs, enums, runs, progress, and the views of the best configurations), built in memory
and written whole: a new file, or with `append` a copy of an existing one with the new rows; a
database that exists is never replaced otherwise."""
import os
import sqlite3

from flextamp.bench.ompl_log import Experiment
from flextamp.errors import OutputError
from flextamp.taskfile import check_destination, write_whole

SCHEMA = """
CREATE TABLE IF NOT EXISTS experiments
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL, memorylimit REAL,
   runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE IF NOT EXISTS plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE IF NOT EXISTS enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
   FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
   FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
  (runid INTEGER, time REAL, PRIMARY KEY (runid, time), FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
"""

# The best configuration of each planner (most solved, then fastest), per experiment and overall.
VIEWS = """
DROP VIEW IF EXISTS bestPlannerConfigsPerExperiment;
DROP VIEW IF EXISTS bestPlannerConfigs;
CREATE VIEW bestPlannerConfigsPerExperiment AS
  SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time FROM
    (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved, AVG(total_time) AS avg_total_time FROM ({runs})
     GROUP BY plannerid, experimentid)
  GROUP BY plannerName, experimentid ORDER BY avg_solved DESC, avg_total_time ASC;
CREATE VIEW bestPlannerConfigs AS
  SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time FROM
    (SELECT plannerid, plannerName, AVG(solved) AS avg_solved, AVG(total_time) AS avg_total_time FROM ({runs})
     GROUP BY plannerid)
  GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC;
"""


def quoted(name):
    return '"' + name.replace('"', '""') + '"'


def columns(db, table):
    return [row[1] for row in db.execute(f"PRAGMA table_info({quoted(table)})")]


def open_database(path, append):
    """An in-memory database with Planner Arena's tables: empty, or (append) the file's contents."""
    check_destination(path, "--db", "the database")
    db = sqlite3.connect(":memory:")
    if os.path.lexists(path):
        if not append:
            raise OutputError(f"the database {path} exists: give --append to add to it (it is never replaced)")
        try:
            with open(path, "rb") as f:
                db.deserialize(f.read())
            db.execute("SELECT count(*) FROM sqlite_master").fetchone()
        except (OSError, sqlite3.DatabaseError) as e:
            raise OutputError(f"the database {path}: cannot read it as SQLite ({e})") from None
    db.executescript(SCHEMA)
    db.execute("PRAGMA foreign_keys = ON")
    return db


def _add_columns(db, table, typed):
    present = set(columns(db, table))
    for name, kind in typed:
        if name not in present:
            db.execute(f"ALTER TABLE {table} ADD {quoted(name)} {kind}")
            present.add(name)


def add_experiment(db, e: Experiment):
    """The experiment's rows, as OMPL's reader enters them (a planner configuration of the same name
    and settings is shared across experiments)."""
    for name, descriptions in e.enums.items():
        if db.execute("SELECT 1 FROM enums WHERE name = ?", (name,)).fetchone() is None:
            db.executemany("INSERT INTO enums VALUES (?, ?, ?)", [(name, i, d) for i, d in enumerate(descriptions)])
    _add_columns(db, "experiments", [(k, kind) for k, (_, kind) in sorted(e.properties.items())])
    fields = {"name": e.name, "totaltime": e.total_time, "timelimit": e.time_limit, "memorylimit": e.memory_limit,
              "runcount": e.run_count, "version": e.version, "hostname": e.hostname, "cpuinfo": e.cpuinfo, "date": e.date,
              "seed": e.seed, "setup": e.setup, **{k: v for k, (v, _) in e.properties.items()}}
    experiment = _insert(db, "experiments", fields)
    for p in e.planners:
        settings = "".join(s + "\n;" for s in p.settings)   # OMPL's reader: each line with its newline, then ';'
        row = db.execute("SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?", (p.name, settings)).fetchone()
        planner = row[0] if row else _insert(db, "plannerConfigs", {"name": p.name, "settings": settings})
        _add_columns(db, "runs", p.properties)
        _add_columns(db, "progress", p.progress_properties)
        names = [name for name, _ in p.properties]
        for r, values in enumerate(p.runs):
            run = _insert(db, "runs", {"experimentid": experiment, "plannerid": planner, **dict(zip(names, values))})
            if p.progress_properties:
                progress_names = [name for name, _ in p.progress_properties]
                for sample in p.progress[r]:
                    # one sample per time: OMPL samples too often for its clock at times (its reader skips the repeats)
                    _insert(db, "progress", {"runid": run, **dict(zip(progress_names, sample))}, "OR IGNORE")
    return experiment


def _insert(db, table, fields, conflict=""):
    names = list(fields)
    cursor = db.execute(f"INSERT {conflict} INTO {table} ({', '.join(map(quoted, names))}) VALUES ({', '.join('?' * len(names))})",
                        [fields[n] for n in names])
    return cursor.lastrowid


def add_views(db):
    runs_columns = columns(db, "runs")
    total = "time + simplification_time" if "simplification_time" in runs_columns else "time"
    if "time" not in runs_columns or "solved" not in runs_columns:
        return   # no OMPL runs: nothing to rank
    runs = (f"SELECT plannerid, plannerConfigs.name AS plannerName, experimentid, solved, {total} AS total_time "
            "FROM plannerConfigs INNER JOIN experiments INNER JOIN runs "
            "ON plannerConfigs.id = runs.plannerid AND experiments.id = runs.experimentid")
    db.executescript(VIEWS.format(runs=runs))


def save(db, path):
    """The whole database into its file at once (a temporary file renamed)."""
    db.commit()
    write_whole(path, db.serialize(), "the database")
