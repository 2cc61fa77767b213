"""Place: region -> placement configuration (Transfer), detach, back (Transit).

Placement candidates, in order: the given configurations (those made for the grasp in use when
there are any); else inverse kinematics of placement pose ∘ the grasp's transform, the placement
pose being <Pose>, else poses sampled in <Poseregion>, both in the world frame (as the published
configurations write them).
"""
from flextamp.actions import StepReport, register
from flextamp.actions.manipulation import Manipulation, gripper_targets
from flextamp.errors import ConfigError, StepFailure

POSE_REGION_SAMPLES = 20


class Place(Manipulation):
    def validate(self):
        super().validate()
        a = self.action
        if not (a.grasps or a.pose or a.pose_region):
            raise ConfigError(f"{self.where}: needs <Graspconf> configurations, a <Pose> or a <Poseregion>")

    def poses(self):
        a = self.action
        if a.pose:
            return [("pose", a.pose)]
        xmin, xmax, ymin, ymax, z = a.pose_region[:5]
        return [(f"sample {k + 1}", [self.run.random.uniform(xmin, xmax), self.run.random.uniform(ymin, ymax), z] + a.pose_region[5:])
                for k in range(POSE_REGION_SAMPLES)]

    def candidates(self, held):
        a = self.action
        if a.grasps:
            # Placements made for the grasp in use (same name) when there are any: another grasp
            # holds the object elsewhere in the hand, and would release it in the air.
            matching = [(n, g, None) for n, g in a.grasps if n == held.grasp]
            return matching or [(n, g, None) for n, g in a.grasps]
        transforms = [(held.grasp, held.transform)] if held.transform else a.grasp_transforms
        if not transforms:
            raise ConfigError(f"{self.where}: a placement by <Pose> or <Poseregion> needs the grasp transform: "
                              "give <Grasptransf> in the Pick or the Place")
        targets = [(f"{pose_name} with grasp {name}", target)
                   for pose_name, pose in self.poses()
                   for name, target in gripper_targets(pose, transforms)]
        return self.ik_candidates(held.link, targets)

    def choices(self):
        a, motion = self.action, self.run.motion
        held = self.run.holding.get(a.robot)
        if held is None:
            raise StepFailure(self.step.index, self.step.text, [("precondition", f"robot {a.robot} holds nothing")])
        for name, t, states in self.feasible(self.candidates(held), "placement", "Transfer", (held.obj, held.link),
                                             lambda: motion.detach(held.obj),
                                             lambda: motion.attach(a.robot, held.link, held.obj)):
            del self.run.holding[a.robot]
            yield StepReport(f"placement '{name}'", t, states)


register("place", Place)
