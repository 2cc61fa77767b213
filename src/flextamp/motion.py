"""The motion planning server seen from the client: persistent proxies to /kautham_node/*, each
failure raised with the reason the server gives (GetLastError)."""
import rospy

from flextamp import srv

SERVICES = {
    "OpenProblem": srv.OpenProblem, "SetRobControlsNoQuery": srv.SetRobControlsNoQuery, "SetQuery": srv.SetQuery,
    "GetPath": srv.GetPath, "CheckCollision": srv.CheckCollision, "SetRobotsConfig": srv.SetRobotsConfig,
    "SetObstaclePos": srv.ObsPos, "GetObstaclePos": srv.ObsPos, "AttachObstacle2RobotLink": srv.AttachObstacle2RobotLink,
    "DetachObstacle": srv.DetachObstacle, "FindIK": srv.FindIK, "GetLastError": srv.GetLastError,
    "GetLastPlanComputationTime": srv.GetLastPlanComputationTime,
}


class MotionError(Exception):
    """A motion request that failed, with the server's reason."""


class MotionServer:
    def __init__(self, namespace="/kautham_node", timeout=30.0):
        self._proxies = {}
        for name, kind in SERVICES.items():
            rospy.wait_for_service(f"{namespace}/{name}", timeout=timeout)
            self._proxies[name] = rospy.ServiceProxy(f"{namespace}/{name}", kind, persistent=True)

    def _call(self, name, **request):
        response = self._proxies[name](**request)
        ok = getattr(response, "response", True)
        if ok is False or (name == "GetPath" and not response.response):
            raise MotionError(self._proxies["GetLastError"]().message or f"{name} failed")
        return response

    def open(self, problem, dirs=()):
        self._call("OpenProblem", problem=problem, dir=list(dirs))

    def use_controls(self, control_file):
        self._call("SetRobControlsNoQuery", controls=control_file)

    def place_robots(self, controls):
        self._call("SetRobotsConfig", controls=controls)

    def collision(self, controls):
        """None when free, else what collides."""
        r = self._call("CheckCollision", config=controls)
        return None if r.collisionFree else r.msg

    def path(self, start, goal):
        """Rows of full configurations from start to goal (controls); raises why there is none."""
        self._call("SetQuery", init=start, goal=goal)
        rows = [list(v.v) for v in self._call("GetPath").response]
        return rows, self._proxies["GetLastPlanComputationTime"]().time

    def set_object_pose(self, name, pose):
        self._call("SetObstaclePos", obsname=name, setPos=pose)

    def object_pose(self, name):
        return list(self._call("GetObstaclePos", obsname=name, setPos=[]).getPos)

    def attach(self, robot, link, name):
        self._call("AttachObstacle2RobotLink", robot=robot, link=link, obs=name)

    def detach(self, name):
        self._call("DetachObstacle", obsname=name)

    def ik(self, robot, pose, seed):
        return list(self._call("FindIK", pos=pose, robIndx=robot, armType=False, maintSameWrist=False, conf=seed).conf)
