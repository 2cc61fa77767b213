"""OMPL's benchmark log (the text `ompl::tools::Benchmark::saveResultsToFile` writes, whose grammar
OMPL publishes in "The benchmark logfile format") read into plain records. Every departure from
that grammar is a LogError naming the file, the line and what was expected there."""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

TYPES = ("BOOLEAN", "INTEGER", "REAL", "ENUM", "STRING")


class LogError(Exception):
    """A log that is not in OMPL's format: file, line and what was expected."""


@dataclass
class Planner:
    name: str
    settings: List[str]                     # the common properties, "name = value" lines
    properties: List[Tuple[str, str]]       # (column name, type) of each run's values
    runs: List[list]                        # one value per property (None: not measured, inf, nan)
    progress_properties: List[Tuple[str, str]] = field(default_factory=list)
    progress: List[List[list]] = field(default_factory=list)   # per run, its samples (values per property)


@dataclass
class Experiment:
    file: str
    name: str
    version: str                            # "OMPL 1.5.2"; "OMPL 0.0.0" when the log has no version line
    properties: Dict[str, Tuple[str, str]]  # column name -> (value, type)
    hostname: str
    date: str
    setup: str
    cpuinfo: Optional[str]
    seed: str
    time_limit: float
    memory_limit: float
    run_count: int                          # -1 when the log does not say
    total_time: float
    enums: Dict[str, List[str]]             # name -> descriptions, by value
    planners: List[Planner]


def column(name):
    """A property's column name, as OMPL's own reader and Planner Arena spell it."""
    return "_".join(name.split())


class _Lines:
    def __init__(self, file, text):
        self.file, self.lines, self.at = file, text.split("\n"), 0
        if self.lines and self.lines[-1] == "":
            self.lines.pop()

    def error(self, expected, got=None, line=None):
        """got: what was found instead (default: the line, quoted)."""
        line = self.at if line is None else line
        if line > len(self.lines):
            got = "the log ends here"
        else:
            got = "got " + (got if got is not None else f"'{self.lines[line - 1][:80]}'")
        return LogError(f"{self.file}:{line}: expected {expected}, {got}")

    def peek(self):
        return self.lines[self.at] if self.at < len(self.lines) else None

    def next(self, expected):
        if self.at >= len(self.lines):
            self.at += 1
            raise self.error(expected)
        self.at += 1
        return self.lines[self.at - 1]

    def count(self, suffix, expected):
        """The number a line 'N<suffix>' starts with."""
        line = self.next(expected)
        head = line[:-len(suffix)] if line.endswith(suffix) else None
        if head is None or not head.strip().isdigit():
            raise self.error(expected)
        return int(head)

    def number(self, suffix, expected):
        line = self.next(expected)
        try:
            if not line.endswith(suffix):
                raise ValueError
            value = float(line[:-len(suffix)])
        except ValueError:
            raise self.error(expected) from None
        return value

    def block(self, expected):
        """A multi-line string between '<<<|' and '|>>>'."""
        if self.next(f"'<<<|' opening {expected}") != "<<<|":
            raise self.error(f"'<<<|' opening {expected}")
        opened, text = self.at, []
        while True:
            if self.at >= len(self.lines):
                raise self.error(f"'|>>>' closing {expected} opened at line {opened}", line=self.at + 1)
            line = self.next("")
            if line == "|>>>":
                return "".join(t + "\n" for t in text)
            text.append(line)


def _value(text, kind, lines, what):
    """A measurement as its type, None where OMPL leaves it unmeasured ("", inf, nan)."""
    text = text.strip()
    if text in ("", "inf", "-inf", "nan", "-nan"):
        return None
    try:
        if kind in ("BOOLEAN", "INTEGER", "ENUM"):
            value = int(text)
            if kind == "BOOLEAN" and value not in (0, 1):
                raise ValueError
            return value
        if kind == "REAL":
            value = float(text)
            return None if math.isnan(value) or math.isinf(value) else value
        return text
    except ValueError:
        raise lines.error(f"{what}: a {kind} value", got=f"'{text[:40]}'") from None


def _properties(lines, count, expected):
    out = []
    for _ in range(count):
        line = lines.next(expected)
        name, _, kind = line.rpartition(" ")
        if not name.strip() or kind not in TYPES:
            raise lines.error(f"{expected} ('NAME TYPE', TYPE one of {', '.join(TYPES)})")
        out.append((column(name), kind))
    return out


def _planner(lines, enums):
    name = lines.next("a planner's name")
    if not name.strip() or name.strip() == ".":
        raise lines.error("a planner's name")
    settings = [lines.next(f"a common property of {name}") for _ in range(lines.count(" common properties", f"'N common properties' of {name}"))]
    properties = _properties(lines, lines.count(" properties for each run", f"'N properties for each run' of {name}"),
                             f"a run property of {name}")
    planner = Planner(name, settings, properties, [])
    runs = lines.count(" runs", f"'N runs' of {name}")
    for r in range(runs):
        where = f"run {r + 1} of {runs} of {name}"
        values = lines.next(f"{where}: {len(properties)} values, each followed by '; '").split("; ")
        if values[-1].strip():
            raise lines.error(f"{where}: {len(properties)} values, each followed by '; '")
        values.pop()
        if len(values) != len(properties):
            raise lines.error(f"{where}: {len(properties)} values (one per property)", got=str(len(values)))
        planner.runs.append([_value(v, kind, lines, f"{where}, {col}") for v, (col, kind) in zip(values, properties)])
        for v, (col, kind) in zip(planner.runs[-1], properties):
            if kind == "ENUM" and v is not None and not 0 <= v < len(enums.get(col, [])):
                raise lines.error(f"{where}, {col}: a value of the enum '{col}' (0 to {len(enums.get(col, [])) - 1})", got=str(v))
    line = lines.next(f"'.' ending {name}'s data, or 'N progress properties for each run'")
    if line.strip() == ".":
        return planner
    lines.at -= 1
    planner.progress_properties = _properties(
        lines, lines.count(" progress properties for each run", f"'.' ending {name}'s data, or 'N progress properties for each run'"),
        f"a progress property of {name}")
    progress_runs = lines.count(" runs", f"'N runs' of {name}'s progress")
    if progress_runs != runs:
        raise lines.error(f"{runs} runs of progress data for {name} (one per run)")
    width = len(planner.progress_properties)
    for r in range(runs):
        where = f"progress of run {r + 1} of {name}"
        samples = []
        for sample in lines.next(f"{where}: samples of {width} values").split(";"):
            if not sample.strip():
                continue
            values = sample.split(",")
            if values[-1].strip() or len(values) - 1 != width:
                raise lines.error(f"{where}: samples of {width} values, each followed by ',' (the samples separated by ';')")
            samples.append([_value(v, kind, lines, f"{where}, {col}") for v, (col, kind) in zip(values, planner.progress_properties)])
        planner.progress.append(samples)
    if lines.next(f"'.' ending {name}'s data").strip() != ".":
        raise lines.error(f"'.' ending {name}'s data")
    return planner


def read_log(file) -> Experiment:
    try:
        with open(file, encoding="utf-8") as f:
            text = f.read()
    except UnicodeDecodeError as e:
        raise LogError(f"{file}: not a text log ({e.reason} at byte {e.start})") from None
    except OSError as e:
        raise LogError(f"{file}: cannot read it ({e.strerror})") from None
    lines = _Lines(file, text)
    first = lines.peek() or ""
    words = first.split()
    # Without a version number (no line, or Debian's OMPL 1.5.2: "OMPL version "), "0.0.0", as OMPL's
    # reader records: Planner Arena needs one.
    version = "OMPL 0.0.0"
    if len(words) >= 2 and words[1] == "version":
        version = f"{words[0]} {words[2] if len(words) > 2 else '0.0.0'}"
        lines.next("")
    line = lines.next("'Experiment NAME' (the first line of an OMPL benchmark log, after its version)")
    if not line.startswith("Experiment "):
        raise lines.error("'Experiment NAME' (the first line of an OMPL benchmark log, after its version)")
    name = line[len("Experiment "):]
    properties = {}
    if (lines.peek() or "").endswith(" experiment properties"):
        for _ in range(lines.count(" experiment properties", "'N experiment properties'")):
            entry = lines.next("an experiment property 'NAME TYPE = VALUE'")
            head, eq, value = entry.partition(" = ")
            prop, _, kind = head.rpartition(" ")
            if not eq or not prop or kind not in TYPES:
                raise lines.error("an experiment property 'NAME TYPE = VALUE'")
            properties[column(prop).replace("-", "_")] = (_value(value, kind, lines, prop), kind)
    line = lines.next("'Running on HOST'")
    if not line.startswith("Running on "):
        raise lines.error("'Running on HOST'")
    hostname = line.split()[-1] if line.split()[2:] else ""
    line = lines.next("'Starting at DATE'")
    if not line.startswith("Starting at "):
        raise lines.error("'Starting at DATE'")
    date = line[len("Starting at "):].strip()
    setup = lines.block("the setup")
    cpuinfo = lines.block("the CPU information") if lines.peek() == "<<<|" else None
    line = lines.next("'N is the random seed'")
    if not line.endswith(" is the random seed") or not line.split()[0].isdigit():
        raise lines.error("'N is the random seed'")
    seed = line.split()[0]
    time_limit = lines.number(" seconds per run", "'T seconds per run'")
    memory_limit = lines.number(" MB per run", "'M MB per run'")
    run_count = lines.count(" runs per planner", "'N runs per planner'") if (lines.peek() or "").endswith(" runs per planner") else -1
    total_time = lines.number(" seconds spent to collect the data", "'T seconds spent to collect the data'")
    enums = {}
    if (lines.peek() or "").endswith((" enum type", " enum types")):
        count = lines.count(" enum types" if lines.peek().endswith("types") else " enum type", "'N enum type'")
        for _ in range(count):
            parts = lines.next("an enum 'NAME|DESCRIPTION|...'").split("|")
            if len(parts) < 2 or not parts[0]:
                raise lines.error("an enum 'NAME|DESCRIPTION|...'")
            enums[parts[0]] = parts[1:]
    planners = [_planner(lines, enums) for _ in range(lines.count(" planners", "'N planners'"))]
    if lines.peek() is not None:
        lines.at += 1
        raise lines.error(f"the end of the log after its {len(planners)} planners")
    return Experiment(file, name, version, properties, hostname, date, setup, cpuinfo, seed, time_limit, memory_limit,
                      run_count, total_time, enums, planners)
