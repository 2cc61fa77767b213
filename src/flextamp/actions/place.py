"""Place: region -> placement configuration (Transfer), detach, back (Transit).

Placement candidates, in order: the given configurations (those made for the grasp in use when
there are any); else inverse kinematics of placement pose ∘ the grasp's transform, the placement
pose being <Pose>, else poses sampled in <Poseregion>, both in the world frame (as the published
configurations write them), else stable poses on a support surface (<Support>, or the step's
region's <Facts> box: flextamp.placements).
"""
import itertools

import numpy as np

from flextamp import bases
from flextamp.actions import StepReport, register
from flextamp.actions.manipulation import Manipulation, base_xy, gripper_targets
from flextamp.errors import ConfigError, StepFailure
from flextamp.geometry import inside_polygon, matrix, obstacle_shapes, transform, world_pose
from flextamp.placements import footprint, placements, resting_orientations, support_spec, top_face
from flextamp.poses import from_axis_angle_pose

POSE_REGION_SAMPLES = 20
GENERATED_IK_TIME = 0.5   # s: of each IK of a placement on a support (many are tried)
STANDS_ON = 0.02          # m: an obstacle whose lowest point is this near the support's face stands on it


class Place(Manipulation):
    not_read = {"Gripper": "a Place holds the object as the Pick took it; <Gripper> belongs to the Pick"}
    def validate(self):
        super().validate()
        a = self.action
        if not (a.grasps or a.pose or a.pose_region):
            support_spec(a, self.regions(), self.step_roles().get("region"), self.where)   # what it is put on, found before planning

    def regions(self):
        facts = self.run.config.facts
        return facts.regions if facts else {}

    def argument(self, value):
        """A <Support> attribute's value: a variable of the element's attributes is the step's argument there."""
        if not value.startswith("?"):
            return value.upper()
        role = next((r for r, v in self.action.attributes.items() if v == value.upper()), None)
        if role is None:
            raise ConfigError(f"{self.where} <Support>: {value} is not one of the element's attributes' variables")
        return self.step_roles()[role]

    def support(self):
        """(the surface, the box positions keep to or None, what stands on it: (x y, radius) each)."""
        a, run = self.action, self.run
        spec = support_spec(a, self.regions(), self.step_roles().get("region"), self.where)
        where = f"{run.config.file}:{a.lines.get('Support', a.line)}: <Support> of {self.where}"
        box = None
        if "object" in spec:
            name = self.argument(spec["object"])
            state = next((o for o in run.config.objects if o.name.upper() == name), None)
            bodies = [run.obstacle(state.kautham if state else name, where)]
        elif "obstacle" in spec:
            bodies = [run.obstacle(spec["obstacle"], where)]
        else:
            bodies = [n for n in run.motion.obstacle_names() if n not in {run.obstacle(o.kautham, where) for o in run.config.objects}]
        if "region" in spec:
            region = self.argument(spec["region"])
            box = self.regions().get(region)
            if box is None:
                raise ConfigError(f"{where}: region {region} has no <Region> box in <Facts>")
        faces = [top_face(obstacle_shapes(run, body, where), world_pose(run, body), body) for body in bodies]
        # A region alone: the face under the centre of its box.
        centre = [[(box[0] + box[1]) / 2, (box[2] + box[3]) / 2]] if box and len(bodies) > 1 else None
        faces = [f for f in faces if f is not None and (centre is None or inside_polygon(f.polygon, centre)[0])]
        if not faces:
            raise StepFailure(self.step.index, self.step.text, [("support", f"{where}: no flat top face to put the object on")])
        surface = max(faces, key=lambda f: f.z)
        standing = []   # what already stands on the surface: the object is not put there
        for name in run.motion.obstacle_names():
            if name in bodies or name == run.holding[a.robot].obj:
                continue
            shapes, pose = obstacle_shapes(run, name, where), world_pose(run, name)
            lowest = transform(pose, np.vstack([s.hull_points() for s in shapes]))[:, 2].min()
            if abs(lowest - surface.z) < STANDS_ON:
                standing.append(footprint(shapes, pose))
        return surface, box, standing

    _drawn = None   # the pose region's samples the Move before this step chose its base for

    def poses(self):
        """(name, pose) of <Pose>, or samples of <Poseregion>: those the Move before drew for its
        base's check, once, then new ones each time the step is planned again."""
        a = self.action
        if a.pose:
            return [("pose", a.pose)]
        if self._drawn is not None:
            drawn, self._drawn = self._drawn, None
            return drawn
        xmin, xmax, ymin, ymax, z = a.pose_region[:5]
        return [(f"sample {k + 1}", [self.run.random.uniform(xmin, xmax), self.run.random.uniform(ymin, ymax), z] + a.pose_region[5:])
                for k in range(POSE_REGION_SAMPLES)]

    def generated(self, held, base=None, support=None):
        """Stable poses on the support, in the order they are tried for the robot's base at `base`
        (x y; None: where it stands), found as they are asked for; support: self.support(), when known."""
        run = self.run
        surface, box, standing = support or self.support()
        shapes = obstacle_shapes(run, held.obj, self.where)
        state = next((o for o in run.config.objects if run.obstacle(o.kautham, self.where) == held.obj), None)
        upright = matrix(from_axis_angle_pose(state.pose))[:3, :3] if state else np.eye(3)
        poses = placements(shapes, surface, resting_orientations(shapes, upright), base_xy(run, self.action.robot) if base is None else base,
                           matrix(held.transform), standing, np.random.default_rng(run.random.randrange(2 ** 32)), box, held.reach)
        first = next(poses, None)
        if first is None:
            raise StepFailure(self.step.index, self.step.text, [("support", f"no room for '{held.obj}' on {surface.what}")])
        return itertools.chain([first], poses)

    def candidates(self, held):
        a = self.action
        if a.grasps:
            # Placements made for the grasp in use (same name) when there are any: another grasp
            # holds the object elsewhere in the hand, and would release it in the air.
            matching = [(n, g, None) for n, g in a.grasps if n == held.grasp]
            return matching or [(n, g, None) for n, g in a.grasps]
        transforms = self.transforms(held)
        if not transforms:
            raise ConfigError(f"{self.where}: a placement by <Pose>, <Poseregion> or <Support> needs the grasp transform: "
                              "give <Grasptransf> in the Pick or the Place")
        generated = not (a.pose or a.pose_region)
        targets = ((f"{pose_name} with grasp {name}", target)
                   for pose_name, pose in (self.generated(held) if generated else self.poses())
                   for name, target in gripper_targets(pose, transforms))
        return self.ik_candidates(held.link, targets, GENERATED_IK_TIME if generated else 0)

    def transforms(self, held):
        """(grasp name, the link's pose in the object frame) the placements compose with: the held
        grasp's, measured at the pick, else the element's <Grasptransf>."""
        return [(held.grasp, held.transform)] if held.transform else self.action.grasp_transforms

    def held(self):
        held = self.run.holding.get(self.action.robot)
        if held is None:
            raise StepFailure(self.step.index, self.step.text, [("precondition", f"robot {self.action.robot} holds nothing")])
        return held

    def base_targets(self):
        held, a = self.held(), self.action
        transforms = self.transforms(held)
        if a.pose or a.pose_region:
            self._drawn = self.poses()
            given = [p for _, p in self._drawn]
            xy = [a.pose[:2]] if a.pose else bases.box_targets(a.pose_region[:4])
            poses = lambda base: given   # noqa: E731 - the same wherever the base stands
        else:
            support = self.support()
            surface, box, _ = support
            xy = bases.box_targets(box) if box is not None else [tuple(surface.polygon.mean(axis=0))]
            poses = lambda base: [p for _, p in itertools.islice(self.generated(held, base[:2], support), self.BASE_TARGETS)]  # noqa: E731
        return xy, held.link, lambda base: [t for p in poses(base)[:self.BASE_TARGETS] for _, t in gripper_targets(p, transforms)]

    def sample_key(self):
        return self.action.kind, self.action.robot, self.step_roles().get("region"), self.held().obj

    def choices(self):
        a, motion = self.action, self.run.motion
        self._region = None   # where the robot stands now: the search may have moved it
        held = self.held()
        for name, t, states in self.feasible(self.candidates(held), "placement", "Transfer", (held.obj, held.link),
                                             lambda: motion.detach(held.obj),
                                             lambda: motion.attach(a.robot, held.link, held.obj)):
            del self.run.holding[a.robot]
            yield StepReport(f"placement '{name}'", t, states)


register("place", Place)
