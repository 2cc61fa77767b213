"""A small stand-in for the motion server, for the client's pure logic: it records the requests
and answers from tables the test sets."""
import copy

from flextamp.errors import Collision, MotionError


class FakeMotion:
    def __init__(self, obstacles=("counterA", "redcan", "greencan"), controls=None, links=None):
        self.obstacles = list(obstacles)
        self.poses = {name: [0.8, 0.0, 0.9, 0, 0, 1, 0] for name in self.obstacles}
        self.controls = controls or {"base.cntr": 3, "arm.cntr": 2}   # control file -> number of controls
        self.links = links if links is not None else {15: "arm_tool_link"}  # valid link indices
        self.link_at = {}            # controls tuple -> link pose (default: at the first object)
        self.gap_at = {}             # controls tuple -> how far the gripper is from the object (default: 0, in it)
        self.robots = 1
        self.base = [1.0, 0.0, 0.0, 0, 0, 0, 1]   # the robot's base, wherever its controls put it
        self.current = None
        self.calls = []              # (request, arguments)
        self.refusals = {}           # request -> the reason the server gives
        self.collisions = {}         # controls tuple -> (message, obstacle) of CheckCollision
        self.no_path = set()         # (start, goal) tuples GetPath finds no path for
        self.attached = {}           # obstacle -> (robot, link)
        self.placed = None           # the controls last set
        self.checkpoints = []        # copies of the state above, by checkpoint id

    def _count(self, controls):
        if self.current is None or len(controls) != self.controls[self.current]:
            raise MotionError(f"CheckCollision: config has {len(controls)} values; the control set has "
                              f"{self.controls.get(self.current)}")

    def has(self, service):
        return service in ("Checkpoint", "Rollback")

    def _scene(self):
        return {k: getattr(self, k) for k in ("poses", "attached", "current", "placed")}

    def open(self, problem, dirs=()):
        self.calls.append(("open", problem))
        self.checkpoints = []

    def set_planner(self, name):
        if name not in ("omplRRTConnect", "omplPRM"):
            raise MotionError(f"SetPlannerByName: unknown planner '{name}' (known: omplPRM, omplRRTConnect)")
        self.calls.append(("planner", name))

    def checkpoint(self):
        self.checkpoints.append(copy.deepcopy(self._scene()))
        return len(self.checkpoints) - 1

    def rollback(self, checkpoint):
        self.calls.append(("rollback", checkpoint))
        for k, v in copy.deepcopy(self.checkpoints[checkpoint]).items():
            setattr(self, k, v)

    def use_controls(self, control_file):
        if control_file not in self.controls:
            raise MotionError(f"SetRobControlsNoQuery: cannot open control file '{control_file}'")
        self.current = control_file

    def place_robots(self, controls):
        self._count(controls)
        self.placed = tuple(controls)

    def collision(self, controls):
        self._count(controls)
        hit = self.collisions.get(tuple(controls))
        return Collision(*hit) if hit else None

    def path(self, start, goal, control_file=""):
        self.calls.append(("path", tuple(start), tuple(goal)))
        if control_file:
            self.use_controls(control_file)
        self.place_robots(start)
        if (tuple(start), tuple(goal)) in self.no_path:
            raise MotionError("PlanMotion: no path found in 10 s")
        self.place_robots(goal)
        return [list(start), list(goal)], 0.01

    def set_object_pose(self, name, pose):
        if "SetObstaclePos" in self.refusals:
            raise MotionError(self.refusals["SetObstaclePos"])
        if name not in self.obstacles:
            raise MotionError(f"SetObstaclePos: no obstacle '{name}'")
        self.poses[name] = list(pose)

    def object_pose(self, name):
        return self.poses[name]

    def obstacle_names(self):
        return list(self.obstacles)

    def robot_pose(self, robot):
        if robot >= self.robots:
            raise MotionError(f"GetRobotPos: no robot {robot} (the problem has {self.robots})")
        return list(self.base)

    def link_pose(self, robot, link, controls):
        return self.gripper(robot, link, controls)[0]

    def link_index(self, robot, link, controls):
        self.robot_pose(robot)
        index = next((i for i, name in self.links.items() if link in (i, name, str(i))), None)
        if index is None:
            raise MotionError(f"GetLinkPose: robot tiago has no link '{link}' (its links, by index: "
                              + ", ".join(f"{i} {n}" for i, n in sorted(self.links.items())) + ")")
        return index

    def gripper(self, robot, link, controls, obstacle=""):
        self.robot_pose(robot)
        if link not in self.links:
            raise MotionError(f"GetLinkPose: no link '{link}'")
        first = self.poses[self.obstacles[1]]
        return self.link_at.get(tuple(controls), list(first[:3]) + [0, 0, 0, 1]), self.gap_at.get(tuple(controls), 0.0)

    def attach(self, robot, link, name):
        self.calls.append(("attach", robot, link, name))
        self.attached[name] = (robot, link)

    def detach(self, name):
        self.calls.append(("detach", name))
        del self.attached[name]

    def shapes(self, robot, name, controls=()):
        raise MotionError("the motion server has no /kautham_node/GetShapes, which grasps and placements are computed from")

    def ik(self, robot, link, pose, seed, time_limit=0):
        self.calls.append(("ik", link, tuple(round(v, 6) for v in pose)))
        return [0.5] * self.controls[self.current]
