"""Issue 25, item 12: the summary's split of the wall time (flextamp.timing), on a run of known
parts: requests that wait (sleep) for their answers, the client computing, and the client waiting
on nothing measured."""
import re
import time

from flextamp.timing import Calls, Clock


def busy(seconds):
    """Spends `seconds` of this thread's CPU time; returns the wall time that took (more on a
    loaded machine: the time waited for a CPU is the rest's)."""
    began, end = time.monotonic(), time.thread_time() + seconds
    while time.thread_time() < end:
        pass
    return time.monotonic() - began


def test_each_part_is_where_the_time_went_and_the_parts_add_up_to_the_wall_time():
    clock, motion, planner = Clock(), Calls(), Calls()
    for service, seconds in (("GetPath", 0.12), ("SetQuery", 0.03), ("FindLinkIK", 0.08), ("GetPath", 0.05)):
        with motion.timed(service):
            time.sleep(seconds)
    with planner.timed("PlanPDDL"):
        time.sleep(0.06)
    computing = busy(0.1)   # the client's own work
    time.sleep(0.07)        # waiting on something no request accounts for
    split = clock.split(motion, planner)

    assert motion.requests == {"GetPath": 2, "SetQuery": 1, "FindLinkIK": 1}
    expected = {"GetPath": 0.17, "SetQuery": 0.03}
    assert split.motion.keys() == expected.keys(), "IK is a part of its own"
    for service, seconds in expected.items():
        assert abs(split.motion[service] - seconds) < 0.02, (service, split)
    assert abs(split.ik - 0.08) < 0.02 and abs(split.task_planner - 0.06) < 0.02, split
    assert abs(split.client - 0.1) < 0.03, split
    assert abs(split.rest - (0.07 + computing - 0.1)) < 0.03, split
    assert abs(sum(split.motion.values()) + split.ik + split.task_planner + split.client + split.rest - split.wall) < 1e-9

    line = split.line()
    m = re.fullmatch(r"wall ([\d.]+) s = motion server ([\d.]+) s \(GetPath ([\d.]+), SetQuery ([\d.]+)\) \+ IK ([\d.]+) s "
                     r"\+ task planner ([\d.]+) s \+ client ([\d.]+) s \+ the rest ([\d.]+) s", line)
    assert m, line
    wall, motion_total, get_path, set_query, ik, task, client, rest = map(float, m.groups())
    assert abs(motion_total + ik + task + client + rest - wall) < 1e-9, "as printed, the parts add up"
    assert abs(get_path + set_query - motion_total) <= 0.001 + 1e-9   # each rounded to 1 ms

    times = split.report()
    assert abs(times["task_planning"] + times["motion_planning"] + times["ik"] + times["other"] - split.wall) < 1e-3
    assert times["motion_server"] == {"GetPath": round(split.motion["GetPath"], 4), "SetQuery": round(split.motion["SetQuery"], 4)}
    assert abs(times["motion_planning"] - split.motion["GetPath"]) < 1e-4   # GetPath plans; SetQuery is "other"


def test_cpu_spent_inside_a_request_is_not_the_clients():
    clock, motion = Clock(), Calls()
    with motion.timed("CheckCollision"):
        serialising = busy(0.08)     # rospy writing a large request, in the calling thread
    split = clock.split(motion, Calls())
    assert abs(split.motion["CheckCollision"] - serialising) < 0.01
    assert split.client < 0.02, split
