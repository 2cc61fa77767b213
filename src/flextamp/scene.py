"""The motion server's scene as the client changed it, so that backtracking can undo steps.

`Scene` wraps a motion server (flextamp.motion.MotionServer or a test's stand-in) and forwards
every request; it remembers the control file in use, the configuration last set, and each
attachment with the configuration and object pose it was made at. `snapshot()` records that and
the pose of every obstacle that is not attached; `restore()` puts the server back: everything
detached, the free obstacles where they were, each attachment made again where it was made (so
the object keeps its place in the hand), then the robot back to the configuration of the snapshot.
"""
from dataclasses import dataclass
from typing import Dict, Optional, Tuple


@dataclass(frozen=True)
class Attachment:
    robot: int
    link: int
    control_file: str
    controls: Tuple[float, ...]      # the robot's configuration when it was attached
    pose: Tuple[float, ...]          # the object's pose then (x y z ax ay az angle)


@dataclass(frozen=True)
class Snapshot:
    control_file: Optional[str]
    placed: Optional[Tuple[str, Tuple[float, ...]]]   # (control file, controls) last set
    free_poses: Tuple[Tuple[str, Tuple[float, ...]], ...]
    attached: Tuple[Tuple[str, Attachment], ...]


class Scene:
    def __init__(self, motion):
        self._motion = motion
        self.control_file: Optional[str] = None
        self.placed: Optional[Tuple[str, Tuple[float, ...]]] = None
        self.attached: Dict[str, Attachment] = {}

    def __getattr__(self, name):
        return getattr(self._motion, name)

    def open(self, problem, dirs=()):
        self._motion.open(problem, dirs)
        self.control_file, self.placed, self.attached = None, None, {}

    def use_controls(self, control_file):
        self._motion.use_controls(control_file)
        self.control_file = control_file

    def place_robots(self, controls):
        self._motion.place_robots(controls)
        self.placed = (self.control_file, tuple(controls))

    def attach(self, robot, link, name):
        pose = tuple(self._motion.object_pose(name))
        self._motion.attach(robot, link, name)
        controls = self.placed[1] if self.placed else ()
        self.attached[name] = Attachment(robot, link, self.control_file, controls, pose)

    def detach(self, name):
        self._motion.detach(name)
        self.attached.pop(name, None)

    def snapshot(self) -> Snapshot:
        free = tuple((n, tuple(self._motion.object_pose(n))) for n in self._motion.obstacle_names() if n not in self.attached)
        return Snapshot(self.control_file, self.placed, free, tuple(self.attached.items()))

    def restore(self, s: Snapshot):
        for name in list(self.attached):
            self.detach(name)
        for name, pose in s.free_poses:
            self._motion.set_object_pose(name, list(pose))
        for name, a in s.attached:
            self._motion.set_object_pose(name, list(a.pose))
            self.use_controls(a.control_file)
            if a.controls:
                self.place_robots(list(a.controls))
            self.attach(a.robot, a.link, name)
        if s.placed is not None:
            self.use_controls(s.placed[0])
            self.place_robots(list(s.placed[1]))
        if s.control_file is not None:
            self.use_controls(s.control_file)
