"""The client's task-file reader against the golden file that the motion core's reader must read
the same way (src/kautham_core/test/test_task_file.cpp)."""
from pathlib import Path

from flextamp.taskfile import read_task

DATA = Path(__file__).resolve().parents[2] / "data" / "task"


def listing(objects, segments):
    def numbers(values):
        return "".join(f" {v:g}" for v in values)
    lines = [f"object {name}{numbers(pose)}" for name, pose in objects]
    for s in segments:
        lines.append(f"segment {s.kind} object={s.obj or ''} robot={s.robot} link={s.link} rows={len(s.rows)}")
        lines += [f"row{numbers(row)}" for row in s.rows]
    return "\n".join(lines) + "\n"


def test_reads_the_golden_file_as_the_motion_core_does():
    assert listing(*read_task(str(DATA / "golden_task.xml"))) == (DATA / "golden_task.expected").read_text()
