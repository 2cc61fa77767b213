"""flextamp.replay, the one replay of a task file (play_task.py, the rostest's check)."""
import itertools

from flextamp.replay import replay
from flextamp.taskfile import Segment


class Recorder:
    """The motion server's scene requests, in order."""
    def __init__(self):
        self.calls = []

    def __getattr__(self, request):
        return lambda *arguments: self.calls.append((request, *arguments))


OBJECTS = [("redcan", [0.8, 0, 0.9, 0, 0, 1, 0])]
SEGMENTS = [Segment("Transit", [[0.0], [0.5]]), Segment("Transfer", [[0.5], [1.0]], "redcan", 0, 14), Segment("Transit", [[1.0]])]


def test_a_transfer_carries_its_object_from_its_first_configuration_to_after_its_last():
    motion = Recorder()
    steps = list(replay(motion, OBJECTS, SEGMENTS))
    assert steps == [(0, 0, [0.0]), (0, 1, [0.5]), (1, 0, [0.5]), (1, 1, [1.0]), (2, 0, [1.0])]
    assert motion.calls == [("set_object_pose", "redcan", OBJECTS[0][1]), ("place_robots", [0.0]), ("place_robots", [0.5]),
                            ("place_robots", [0.5]), ("attach", 0, 14, "redcan"), ("place_robots", [1.0]), ("detach", "redcan"),
                            ("place_robots", [1.0])]


def test_stopping_early_leaves_the_scene_where_it_stopped():
    motion = Recorder()
    assert list(itertools.islice(replay(motion, OBJECTS, SEGMENTS), 0)) == []
    assert motion.calls == [("set_object_pose", "redcan", OBJECTS[0][1])]  # the initial state, at once
    motion = Recorder()
    list(itertools.islice(replay(motion, OBJECTS, SEGMENTS), 4))
    assert motion.calls[-2:] == [("attach", 0, 14, "redcan"), ("place_robots", [1.0])]  # still carried


def test_placing_only_where_the_carried_objects_need_it():
    motion = Recorder()
    assert len(list(replay(motion, OBJECTS, SEGMENTS, place_every=False))) == 5
    assert motion.calls == [("set_object_pose", "redcan", OBJECTS[0][1]), ("place_robots", [0.5]), ("attach", 0, 14, "redcan"),
                            ("place_robots", [1.0]), ("detach", "redcan")]
