"""The usual benchmark plots from the database, one PNG each per experiment: time and path length
and graph states as box plots per planner, the solved fraction as bars. matplotlib's Agg backend
(no display); each file written whole."""
import io
import os
import re

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from flextamp.bench.database import columns, quoted
from flextamp.errors import OutputError
from flextamp.taskfile import write_whole

# measure -> (the runs' columns it is read from, first present wins; axis label; kind)
MEASURES = {
    "time": (("time",), "planning time (s)", "box"),
    "solved": (("solved",), "solved (% of runs)", "fraction"),
    "length": (("simplified_solution_length", "solution_length"), "path length", "box"),
    "states": (("graph_states",), "graph states", "box"),
}


def planner_label(name):
    return re.sub(r"^(geometric|control)_", "", name)


def _figure(title, labels, data, ylabel, kind):
    figure = Figure(figsize=(max(4.0, 1.2 * len(labels) + 2), 4.0), dpi=100)
    FigureCanvasAgg(figure)
    ax = figure.add_subplot()
    positions = range(1, len(labels) + 1)
    if kind == "fraction":
        ax.bar(positions, [100.0 * sum(v) / len(v) if v else 0 for v in data], width=0.5)
        ax.set_ylim(0, 105)
    else:
        ax.boxplot([v if v else [float("nan")] for v in data], positions=list(positions), sym="k+", whis=1.5)
    ax.set_xticks(list(positions))
    ax.set_xticklabels(labels, rotation=20)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.yaxis.grid(True, color="lightgrey")
    for x, v in zip(positions, data):
        if not v:
            ax.annotate("no data", (x, 0), xycoords=("data", "axes fraction"), xytext=(0, 4), textcoords="offset points",
                        ha="center", fontsize="small")
    figure.tight_layout()
    out = io.BytesIO()
    figure.savefig(out, format="png")
    return out.getvalue()


def plot_experiments(db, folder):
    """Writes FOLDER/<experiment>_<measure>.png (with the experiment's id when two share a name);
    returns the files written. A measure no run of an experiment has is not drawn."""
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        raise OutputError(f"--plots {folder}: {e.strerror}") from None
    present = set(columns(db, "runs"))
    experiments = db.execute("SELECT id, name FROM experiments ORDER BY id").fetchall()
    names = [n for _, n in experiments]
    written = []
    for experiment, name in experiments:
        planners = db.execute("SELECT DISTINCT plannerConfigs.id, plannerConfigs.name FROM runs JOIN plannerConfigs "
                              "ON runs.plannerid = plannerConfigs.id WHERE runs.experimentid = ? ORDER BY plannerConfigs.id",
                              (experiment,)).fetchall()
        if not planners:
            continue
        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", name) or "experiment"
        if names.count(name) > 1:
            stem += f"_{experiment}"
        for measure, (candidates, ylabel, kind) in MEASURES.items():
            col = next((c for c in candidates if c in present), None)
            if col is None:
                continue
            data = [[row[0] for row in db.execute(f"SELECT {quoted(col)} FROM runs WHERE experimentid = ? AND plannerid = ? "
                                                  f"AND {quoted(col)} IS NOT NULL", (experiment, planner))]
                    for planner, _ in planners]
            if not any(data):
                continue
            path = os.path.join(folder, f"{stem}_{measure}.png")
            png = _figure(f"{name}: {measure}", [planner_label(p) for _, p in planners], data, ylabel, kind)
            write_whole(path, png, "the plot")
            written.append(path)
    return written
