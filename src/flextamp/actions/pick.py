"""Pick: region -> grasp configuration (Transit), attach the object to <Link>, back (Transfer).

Grasp candidates, in order: the given grasp configurations (each refused unless it puts the link
at the object); else inverse kinematics of object pose ∘ Grasptransf, where the object pose is
<Pose> (in the world frame, as the published configurations write it) or, without one, where the
object is.
"""
import math

from flextamp.actions import StepReport, register
from flextamp.actions.manipulation import Held, Manipulation, gripper_targets
from flextamp.errors import ConfigError, MotionError
from flextamp.poses import angle_between, compose, from_axis_angle_pose

# A grasp configuration reaches the object when its link is within these of object pose ∘ the
# grasp's transform; with no transform, within REACH of the object's origin.
POSITION_TOLERANCE = 0.02   # m
ANGLE_TOLERANCE = 0.1       # rad
REACH = 0.4                 # m: the TIAGo's tool link is 0.19-0.26 m from a can's origin when grasping; larger objects need room


class Pick(Manipulation):
    @property
    def obj(self):
        """The Kautham obstacle picked."""
        return self.run.obstacle(self.action.obj, f"{self.where} <Obj>")

    def validate(self):
        super().validate()
        a = self.action
        if a.obj is None or a.link is None:
            raise ConfigError(f"{self.where}: needs <Obj> (the object) and <Link> (the link it attaches to)")
        _ = self.obj  # an unknown obstacle is a configuration error, found before planning
        try:
            self.run.motion.link_pose(a.robot, a.link, a.region_controls)
        except MotionError as e:
            raise ConfigError(f"{self.where} <Link>{a.link}</Link>: {e}")
        if a.grasps or a.grasp_transforms:
            return
        if a.pose is not None:
            raise ConfigError(f"{self.where}: <Pose> is the object's pose; add a <Grasptransf grasp=\"...\"> (the "
                              "gripper pose in the object frame, x y z qx qy qz qw) or <Graspconf> configurations")
        graspit = f" (the grasp planner GraspIt, <graspit name=\"{self.run.config.graspit}\">, is not supported)" \
            if self.run.config.graspit else ""
        raise ConfigError(f"{self.where}: needs <Graspconf> configurations, or <Grasptransf> transforms{graspit}")

    def object_pose(self):
        """World pose (x y z qx qy qz qw) of the object to grasp."""
        if self.action.pose is not None:
            return self.action.pose
        return from_axis_angle_pose(self.run.motion.object_pose(self.obj))

    def reach_problem(self, name, controls, object_pose):
        """Why the grasp configuration does not put the link at the object, or None."""
        a = self.action
        link = self.run.motion.link_pose(a.robot, a.link, controls)
        if link is None:
            return None  # a server without GetLinkPose: not checked (warned once)
        transform = dict(a.grasp_transforms).get(name)
        if transform is not None:
            wanted = compose(object_pose, transform)
            off, turn = math.dist(link[:3], wanted[:3]), angle_between(link[3:], wanted[3:])
            if off > POSITION_TOLERANCE or turn > ANGLE_TOLERANCE:
                return (f"the link is {off:.3f} m and {turn:.2f} rad from object pose ∘ Grasptransf '{name}' "
                        f"(tolerance {POSITION_TOLERANCE} m, {ANGLE_TOLERANCE} rad)")
            return None
        off = math.dist(link[:3], object_pose[:3])
        if off > REACH:
            return f"the link is {off:.3f} m from the object '{self.obj}' (at most {REACH} m to grasp it)"
        return None

    def candidates(self):
        a = self.action
        object_pose = self.object_pose()
        if a.grasps:
            for name, controls in a.grasps:
                why = self.reach_problem(name, controls, object_pose)
                yield (name, None, f"does not reach the object: {why}") if why else (name, controls, None)
        else:
            yield from self.ik_candidates(a.link, gripper_targets(object_pose, a.grasp_transforms))

    def choices(self):
        a, motion = self.action, self.run.motion
        transforms = dict(a.grasp_transforms)   # the grasp's transform, when it has one
        for name, t, states in self.feasible(self.candidates(), "grasp", "Transit", (self.obj, a.link),
                                             lambda: motion.attach(a.robot, a.link, self.obj),
                                             lambda: motion.detach(self.obj)):
            self.run.holding[a.robot] = Held(self.obj, a.link, transforms.get(name), name)
            yield StepReport(f"grasp '{name}'", t, states)


register("pick", Pick)
