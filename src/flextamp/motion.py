"""The motion planning server seen from the client: persistent proxies to /kautham_node/*, each
failure raised with the reason the server gives (GetLastError), a lost server as ServerLost. Each
call has a deadline (the client's --timeout). The client holds the node's scene for the run
(LeaseScene), so that another client on the node is refused rather than moving its objects.

FindLinkIK, GetLinkPose, Checkpoint, Rollback and PlanMotion are ours, beside Kautham's services:
against a server without them (Kautham's own) IK falls back to FindIK (the server's link), grasps
are not checked for reach, steps cannot be undone (the run has no backtracking or replanning), each
with one warning, and a motion takes Kautham's six requests instead of one.
"""
import time

import rospy

from flextamp import deadline, srv
from flextamp.timing import Calls
from flextamp.geometry import from_response
from flextamp.errors import Collision, MotionError, SceneLost, ServerBusy, ServerLost

LEASE_REFUSAL = "scene lease: "   # how the node's LeaseScene refusals begin, after "SERVICE: "


def _lease_refusal(name, message):
    """What a refusal for the lease says, or None when the message is no such refusal."""
    head = f"{name}: {LEASE_REFUSAL}"
    return message[len(head):] if message.startswith(head) else None


SERVICES = {
    "OpenProblem": srv.OpenProblem, "SetRobControlsNoQuery": srv.SetRobControlsNoQuery, "SetQuery": srv.SetQuery,
    "GetPath": srv.GetPath, "CheckCollision": srv.CheckCollision, "SetRobotsConfig": srv.SetRobotsConfig,
    "SetObstaclePos": srv.ObsPos, "GetObstaclePos": srv.ObsPos, "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink,
    "DetachObstacle": srv.DetachObstacle, "FindIK": srv.FindIK, "GetLastError": srv.GetLastError,
    "GetLastPlanComputationTime": srv.GetLastPlanComputationTime, "GetObstaclesNames": srv.GetObstaclesNames,
    "GetRobotPos": srv.RobPos, "SetPlannerByName": srv.SetPlannerByName,
}


OPTIONAL = {"FindLinkIK": srv.FindLinkIK, "GetLinkPose": srv.GetLinkPose, "LeaseScene": srv.LeaseScene,
            "Checkpoint": srv.Checkpoint, "Rollback": srv.Rollback, "PlanMotion": srv.PlanMotion, "GetShapes": srv.GetShapes,
            "ControlsOf": srv.ControlsOf}


class MotionServer:
    def __init__(self, namespace="/kautham_node", timeout=30.0, warn=print):
        self._namespace, self._warn, self._warned, self._timeout = namespace, warn, set(), timeout
        self._lost = False
        self._proxies = {}
        self.calls = Calls()   # per service: requests made, seconds waited for the answers (the report, the summary)
        for name, kind in SERVICES.items():
            rospy.wait_for_service(f"{namespace}/{name}", timeout=timeout)
            self._proxies[name] = rospy.ServiceProxy(f"{namespace}/{name}", kind, persistent=True)
        for name, kind in OPTIONAL.items():
            try:
                rospy.wait_for_service(f"{namespace}/{name}", timeout=0.5)
                self._proxies[name] = rospy.ServiceProxy(f"{namespace}/{name}", kind, persistent=True)
            except rospy.ROSException:
                pass

    def has(self, name):
        return name in self._proxies

    def _warn_once(self, text):
        if text not in self._warned:
            self._warned.add(text)
            self._warn(f"warning: {text}")

    def _answer(self, service, seconds=None, /, **request):
        """The response, within the deadline (default: the timeout); a server that does not answer is ServerLost."""
        seconds = seconds or self._timeout
        try:
            with self.calls.timed(service):
                return deadline.call(self._proxies[service], seconds, **request)
        except deadline.DeadlinePassed:
            self._lost = True
            raise ServerLost(f"the motion server did not answer {self._namespace}/{service} within {seconds:g} s (--timeout)") from None
        except rospy.ServiceException as e:  # the node answers every request: this is a lost connection
            self._lost = True
            raise ServerLost(f"the motion server stopped answering ({self._namespace}/{service}: {e})") from None

    def _call(self, service, /, **request):  # positional: a request may have a field 'name'
        response = self._answer(service, **request)
        ok = getattr(response, "response", True)
        if ok is False or (service == "GetPath" and not response.response) or (service == "Checkpoint" and ok < 0):
            reason = getattr(response, "message", "") or self._answer("GetLastError").message
            refusal = _lease_refusal(service, reason)
            if refusal is not None:
                raise SceneLost(f"{self._namespace}/{service}: {refusal}")
            raise MotionError(reason or f"{service} failed")
        return response

    def take_scene(self, idle_time, wait, log=print):
        """Holds the node's scene for this client (LeaseScene; it lapses after idle_time seconds
        without a request), waiting up to `wait` seconds while another client holds it."""
        if not self.has("LeaseScene"):
            self._warn_once(f"the motion server has no {self._namespace}/LeaseScene: another client on it would go unnoticed")
            return
        give_up = time.monotonic() + wait
        waiting = False
        while True:
            r = self._answer("LeaseScene", release=False, idle_time=idle_time)
            if r.response:
                return
            if time.monotonic() + 0.5 > give_up:
                raise ServerBusy(f"{self._namespace}: {_lease_refusal('LeaseScene', r.message) or r.message}")
            if not waiting:
                log(f"waiting up to {wait:g} s for the motion server: {_lease_refusal('LeaseScene', r.message) or r.message}")
                waiting = True
            time.sleep(0.5)

    def give_back_scene(self, seconds=None):
        """Ends the lease; SceneLost when another caller changed the scene during the run."""
        if not self.has("LeaseScene") or self._lost:
            return
        r = self._answer("LeaseScene", seconds, release=True, idle_time=0)
        if not r.response:
            raise SceneLost(f"{self._namespace}: {_lease_refusal('LeaseScene', r.message) or r.message}")

    def open(self, problem, dirs=()):
        self._call("OpenProblem", problem=problem, dir=list(dirs))

    def set_planner(self, name):
        """Another of the server's planners (SetPlannerByName) for the motions that follow; the
        problem's planner parameters stay."""
        self._call("SetPlannerByName", name=name)

    def checkpoint(self):
        """An id for the scene as it is now (Checkpoint): rollback(id) puts it back."""
        return self._call("Checkpoint").response

    def rollback(self, checkpoint):
        self._call("Rollback", id=checkpoint)

    def use_controls(self, control_file):
        self._call("SetRobControlsNoQuery", controls=control_file)

    def place_robots(self, controls):
        self._call("SetRobotsConfig", controls=controls)

    def collision(self, controls):
        """None when free, else the Collision."""
        r = self._call("CheckCollision", config=controls)
        return None if r.collisionFree else Collision(r.msg, r.collidedObs)

    def path(self, start, goal, control_file=""):
        """Rows of full configurations from start to goal (controls of the control file; "": the
        control set in use) and the planning time; the robots are left at goal. Raises why there
        is no path."""
        if self.has("PlanMotion"):
            r = self._call("PlanMotion", controls=control_file, init=start, goal=goal)
            return [list(r.rows[k:k + r.columns]) for k in range(0, len(r.rows), r.columns)], r.planning_time
        if control_file:
            self.use_controls(control_file)
        self.place_robots(start)
        self._call("SetQuery", init=start, goal=goal)
        rows = [list(v.v) for v in self._call("GetPath").response]
        seconds = self._call("GetLastPlanComputationTime").time
        self.place_robots(goal)
        return rows, seconds

    def set_object_pose(self, name, pose):
        self._call("SetObstaclePos", obsname=name, setPos=pose)

    def object_pose(self, name):
        """x y z ax ay az angle."""
        return list(self._call("GetObstaclePos", obsname=name, setPos=[]).getPos)

    def obstacle_names(self):
        return list(self._call("GetObstaclesNames").obsnames)

    def robot_pose(self, robot):
        """World pose x y z qx qy qz qw of the robot's base (root link)."""
        return list(self._call("GetRobotPos", index=robot, setPos=[]).getPos)

    def link_pose(self, robot, link, controls):
        """World pose x y z qx qy qz qw of a link at a configuration; None without GetLinkPose."""
        measured = self.gripper(robot, link, controls)
        return measured and measured[0]

    def link_index(self, robot, link, controls):
        """The index of a link given by name or index (checked at the configuration); None without GetLinkPose."""
        if not self.has("GetLinkPose"):
            return None
        return self._call("GetLinkPose", robot=robot, link=str(link), config=controls).index

    def gripper(self, robot, link, controls, obstacle=""):
        """(world pose x y z qx qy qz qw of a link at a configuration, how far its gripper, the link
        and the links below it, is from the obstacle's extent: 0 when in it); None without GetLinkPose."""
        if not self.has("GetLinkPose"):
            self._warn_once(f"the motion server has no {self._namespace}/GetLinkPose: links and grasps are not checked")
            return None
        r = self._call("GetLinkPose", robot=robot, link=str(link), config=controls, obstacle=obstacle)
        return list(r.pose), r.gap

    def shapes(self, robot, name, controls=()):
        """(geometry.Shape list, joints) of the obstacle `name` in its frame (robot -1), or of a
        robot's link and the links below it in the link's frame at a configuration; each joint a
        dict: link, type, axis, lower, upper, value. Raises MotionError without GetShapes."""
        if not self.has("GetShapes"):
            raise MotionError(f"the motion server has no {self._namespace}/GetShapes, which grasps and placements are computed from")
        r = self._call("GetShapes", robot=robot, name=str(name), config=list(controls))
        joints = [{"link": link, "type": kind, "axis": r.joint_axes[3 * k:3 * k + 3], "lower": r.joint_limits[2 * k],
                   "upper": r.joint_limits[2 * k + 1], "value": r.joint_values[k]}
                  for k, (link, kind) in enumerate(zip(r.joint_links, r.joint_types))]
        return from_response(r), joints

    def controls_of(self, robot=0, joints=None, base=None):
        """(controls of the active control set for the robots' current configuration with the
        joints (name -> radians or metres) and the robot's base (x, y, yaw) changed, when given;
        what those controls do not give as asked, one line each). Raises MotionError without ControlsOf."""
        if not self.has("ControlsOf"):
            raise MotionError(f"the motion server has no {self._namespace}/ControlsOf, which a configuration left out "
                              "(<Regioncontrols>, a Move's <Conf>) is computed by")
        joints = dict(joints or {})
        x, y, yaw = base if base is not None else (0.0, 0.0, 0.0)
        r = self._call("ControlsOf", robot=robot, joints=list(joints), values=list(joints.values()), move_base=base is not None,
                       x=x, y=y, yaw=yaw)
        return list(r.controls), list(r.differences)

    def attach(self, robot, link, name):
        self._call("AttachObstacle2RobotLink", robot=robot, link=link, obs=name)

    def detach(self, name):
        self._call("DetachObstacle", obsname=name)

    def ik(self, robot, link, pose, seed, time_limit=0):
        """Controls placing the link at the world pose, collision-free; raises why not. time_limit:
        seconds (0: the server's ~ik_time; FindIK has none)."""
        if self.has("FindLinkIK"):
            return list(self._call("FindLinkIK", pos=pose, robIndx=robot, link=str(link), conf=seed, time_limit=time_limit).conf)
        self._warn_once(f"the motion server has no {self._namespace}/FindLinkIK: FindIK places the link of its choice")
        return list(self._call("FindIK", pos=pose, robIndx=robot, armType=False, maintSameWrist=False, conf=seed).conf)
