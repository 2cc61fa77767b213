"""Where the client's wall time went, for its summary line and its report.

Every request to a server is timed by that server's `Calls`: the wall time waited for the answer,
and the CPU time the calling thread spent meanwhile (rospy writing the request and reading the
answer: part of the round trip, not of the client's own work). The client's own time is the main
thread's CPU time outside those requests (reading the configuration, binding, sampling, writing the
files). The rest of the wall time went to nothing measured: waiting for the master and the services
to appear, for a busy scene, for the disk, or for a CPU (the machine's cores are shared). So the
parts add up to the wall time by construction, and the rest is never negative: the main thread
cannot spend more CPU time outside the requests than wall time passes there."""
import collections
import contextlib
import time
from dataclasses import dataclass
from typing import Dict

IK_SERVICES = ("FindLinkIK", "FindIK")


class Calls:
    """Per service of one server: the requests made, the seconds waited for their answers, and the
    calling thread's CPU seconds during them."""

    def __init__(self):
        self.requests = collections.Counter()
        self.seconds = collections.Counter()
        self.cpu = collections.Counter()

    @contextlib.contextmanager
    def timed(self, service):
        self.requests[service] += 1
        wall, cpu = time.monotonic(), time.thread_time()
        try:
            yield
        finally:
            self.seconds[service] += time.monotonic() - wall
            self.cpu[service] += time.thread_time() - cpu


@dataclass
class Split:
    wall: float
    motion: Dict[str, float]     # the motion server's services (IK apart), seconds waited for each
    ik: float                    # FindLinkIK and FindIK
    task_planner: float          # PlanPDDL and DescribeDomain
    client: float
    rest: float

    def report(self):
        """The report's `times`: task_planning, motion_planning (PlanMotion, GetPath), ik and other
        (everything else) partition the wall time, as the batch database's columns do; motion_server
        (per service), client and rest split `other` further."""
        rounded = lambda v: round(v, 4)
        motion_planning = sum(self.motion.get(s, 0.0) for s in ("PlanMotion", "GetPath"))
        other = self.wall - self.task_planner - motion_planning - self.ik
        return {"task_planning": rounded(self.task_planner), "motion_planning": rounded(motion_planning), "ik": rounded(self.ik),
                "other": rounded(other), "motion_server": {s: rounded(v) for s, v in sorted(self.motion.items())},
                "client": rounded(self.client), "rest": rounded(self.rest)}

    def line(self):
        """`wall W s = motion server M s (GetPath a, SetQuery b, ...) + IK + task planner + client +
        the rest`, each in milliseconds' precision; the rest is what the printed parts leave of the
        printed wall time, so that the figures as printed add up."""
        ms = lambda v: round(v, 3)
        services = sorted(((ms(v), s) for s, v in self.motion.items() if ms(v) > 0), reverse=True)
        parts = [ms(sum(self.motion.values())), ms(self.ik), ms(self.task_planner), ms(self.client)]
        rest = ms(ms(self.wall) - sum(parts))
        detail = f" ({', '.join(f'{s} {v:.3f}' for v, s in services)})" if services else ""
        return (f"wall {ms(self.wall):.3f} s = motion server {parts[0]:.3f} s{detail} + IK {parts[1]:.3f} s"
                f" + task planner {parts[2]:.3f} s + client {parts[3]:.3f} s + the rest {max(rest, 0.0):.3f} s")


class Clock:
    """The wall time and the main thread's CPU time since the run began."""

    def __init__(self):
        self._wall, self._cpu = time.monotonic(), time.thread_time()

    def split(self, motion: Calls, task_planner: Calls) -> Split:
        wall = time.monotonic() - self._wall
        cpu = time.thread_time() - self._cpu
        calls = (motion, task_planner)
        client = max(cpu - sum(sum(c.cpu.values()) for c in calls), 0.0)
        waited = sum(sum(c.seconds.values()) for c in calls)
        services = {s: v for s, v in motion.seconds.items() if s not in IK_SERVICES}
        return Split(wall, services, sum(motion.seconds[s] for s in IK_SERVICES), sum(task_planner.seconds.values()),
                     client, max(wall - waited - client, 0.0))
