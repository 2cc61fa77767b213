"""Pick: region -> grasp configuration (Transit), attach the object to <Link>, back (Transfer).

Grasp candidates, in order: the given grasp configurations; else inverse kinematics of object
pose ∘ Grasptransf, where the object pose is <Pose> (in the world frame, as the published
configurations write it) or, without one, where the object is. Each is refused unless it holds the
object (its gripper at the object, and its link at object pose ∘ the grasp's transform where it has
one); the transform the attachment keeps is the one measured at the grasp. An element standing for
any object (object left out, or a variable) grasps by <Grasptransf>, or by grasps from geometry,
where the object is. With neither <Graspconf> nor <Grasptransf>, the grasps are computed from the
object's geometry for the gripper of <Link> (flextamp.grasps), best first.
"""
import math

import numpy as np

from flextamp.actions import StepReport, register
from flextamp.actions.manipulation import Held, Manipulation, base_xy, gripper_targets
from flextamp.errors import ConfigError, MotionError, StepFailure
from flextamp.geometry import matrix, obstacle_shapes, pose7
from flextamp.grasps import candidates as grasp_candidates, gripper_from_element, gripper_from_robot, ranked
from flextamp.poses import angle_between, compose, from_axis_angle_pose, inverse

# A grasp configuration reaches the object when its link is within these of object pose ∘ the
# grasp's transform, where it has one.
POSITION_TOLERANCE = 0.02   # m
ANGLE_TOLERANCE = 0.1       # rad
# Every grasp (given, or found by IK) holds the object: the point between the gripper's fingers (the
# core's gripper gap: fingers_middle in src/kautham_core/grasp.h) is within its extent (the box around
# its geometry) or at most this far from it. The demo's grasps measure 0 (inside); fingers beside a
# can, one touching it, 5 cm; the other can, 22 cm.
HOLD_TOLERANCE = 0.01       # m
# Grasps computed from geometry: the best this many are tried, each IK given this long (s): a grasp
# the arm cannot reach would otherwise cost the server's whole ~ik_time.
MAX_GENERATED = 40
GENERATED_IK_TIME = 0.5


class Pick(Manipulation):
    not_read = {"Support": "a Pick takes the object where it stands; <Support> says what a Place puts it on"}
    _gripper = None
    _transforms = {}   # grasp name -> the link's pose in the object frame, of the grasps tried by transform
    _object_xy = None  # where the object stood when its grasps were tried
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
            index = self.run.motion.link_index(a.robot, a.link, a.region_controls or [])
        except MotionError as e:
            raise ConfigError(f"{self.where} <Link>{a.link}</Link>: {e}")
        if index is None and isinstance(a.link, str):
            raise ConfigError(f"{self.where} <Link>{a.link}</Link>: the motion server has no GetLinkPose to find a link by name: "
                              "give its index")
        if index is not None:
            a.link = index   # what attaching takes
        if "object" in a.open_roles and (a.grasps or a.pose is not None):
            given = "Graspconf" if a.grasps else "Pose"
            raise ConfigError(f"{self.run.config.file}:{a.lines.get(given, a.lines.get('Graspcontrols'))}: <{given}> of {self.where}: "
                              "the element stands for any object, and this holds for one object where it stands: give "
                              "<Grasptransf> (the gripper pose in the object frame, applied where each object is) instead, "
                              "leave the grasps to be computed from geometry, or give an element for the object")
        if not (a.grasps or a.grasp_transforms):
            self.gripper()   # grasps from geometry: a gripper the link can be read as, found before planning

    def gripper(self):
        """The gripper of <Link> (flextamp.grasps): its <Gripper>, else read from the robot's fingers
        where the region configuration puts them."""
        a = self.action
        if self._gripper is None:
            if a.gripper is not None:
                opening, depth, width, frame = a.gripper
                self._gripper = gripper_from_element(opening, depth, width, matrix(frame),
                                                     f"{self.run.config.file}:{a.lines['Gripper']}: <Gripper>")
            else:
                try:
                    shapes, joints = self.run.motion.shapes(a.robot, a.link, a.region_controls or [])
                except MotionError as e:
                    raise ConfigError(f"{self.where}: no <Graspconf> or <Grasptransf>, so its grasps are computed from the "
                                      f"geometry of the object and of the gripper of <Link>{a.link}</Link>: {e}") from None
                self._gripper = gripper_from_robot(shapes, joints, f"{self.where} <Link>{a.link}</Link>")
        return self._gripper

    def generated_transforms(self, object_pose, base=None):
        """(name, the link's pose in the object frame) of the grasps computed from geometry, best
        first for the robot's base at `base` (x y; None: where it stands)."""
        shapes = obstacle_shapes(self.run, self.obj, f"{self.where} <Obj>")
        gripper = self.gripper()
        grasps = ranked(grasp_candidates(shapes, gripper), gripper, matrix(object_pose),
                        np.vstack([s.hull_points() for s in shapes]), base_xy(self.run, self.action.robot) if base is None else base)
        if not grasps:
            raise StepFailure(self.step.index, self.step.text, [("grasps", f"no grasp of '{self.obj}' fits the gripper "
                                                                 f"({gripper.source}, opening {gripper.opening:.3f} m)")])
        to_link = np.linalg.inv(gripper.frame)
        return [(g.name, pose7(g.pose @ to_link)) for g in grasps[:MAX_GENERATED]]

    def object_pose(self):
        """World pose (x y z qx qy qz qw) of the object to grasp."""
        if self.action.pose is not None:
            return self.action.pose
        return from_axis_angle_pose(self.run.motion.object_pose(self.obj))

    def grasp_problem(self, name, controls, object_pose):
        """(why the grasp configuration does not hold the object, or None; the link's pose in the
        object frame measured there, what the attachment keeps, or None without GetLinkPose)."""
        a = self.action
        measured = self.run.motion.gripper(a.robot, a.link, controls, self.obj)
        if measured is None:
            return None, None  # a server without GetLinkPose: not checked (warned once)
        link, gap = measured
        transform = self._transforms.get(name)
        if transform is not None:
            wanted = compose(object_pose, transform)
            off, turn = math.dist(link[:3], wanted[:3]), angle_between(link[3:], wanted[3:])
            if off > POSITION_TOLERANCE or turn > ANGLE_TOLERANCE:
                return (f"the link is {off:.3f} m and {turn:.2f} rad from object pose ∘ Grasptransf '{name}' "
                        f"(tolerance {POSITION_TOLERANCE} m, {ANGLE_TOLERANCE} rad)"), None
        if gap > HOLD_TOLERANCE:
            return (f"the gripper (link {a.link} and the links below it) is {gap:.3f} m from the object '{self.obj}' "
                    f"(its extent; at most {HOLD_TOLERANCE} m to hold it)"), None
        return None, compose(inverse(from_axis_angle_pose(self.run.motion.object_pose(self.obj))), link)

    def candidates(self, held_transforms):
        """(name, controls or None, why not) of every grasp; held_transforms is given the transform
        measured at each grasp that holds the object."""
        a = self.action
        object_pose = self.object_pose()
        self._object_xy = object_pose[:2]
        self._transforms = dict(a.grasp_transforms)
        if a.grasps:
            tried = ((name, controls, None) for name, controls in a.grasps)
        elif a.grasp_transforms:
            tried = self.ik_candidates(a.link, gripper_targets(object_pose, a.grasp_transforms))
        else:
            generated = self.generated_transforms(object_pose)
            self._transforms = dict(generated)
            tried = self.ik_candidates(a.link, gripper_targets(object_pose, generated), GENERATED_IK_TIME)
        for name, controls, why in tried:
            if controls is not None:
                why, held_transforms[name] = self.grasp_problem(name, controls, object_pose)
            yield (name, None, f"does not hold the object: {why}") if why else (name, controls, None)

    def base_targets(self):
        object_pose = self.object_pose()
        given = self.action.grasp_transforms
        return [object_pose[:2]], self.action.link, lambda base: [t for _, t in gripper_targets(
            object_pose, (given or self.generated_transforms(object_pose, base[:2]))[:self.BASE_TARGETS])]

    def sample_key(self):
        return self.action.kind, self.action.robot, self.step_roles().get("region"), self.obj

    def choices(self):
        a, motion = self.action, self.run.motion
        self._region = None   # where the robot stands now: the search may have moved it
        measured = {}                            # grasp -> the link's pose in the object frame there
        for name, t, states in self.feasible(self.candidates(measured), "grasp", "Transit", (self.obj, a.link),
                                             lambda: motion.attach(a.robot, a.link, self.obj),
                                             lambda: motion.detach(self.obj)):
            # the grasp's transform, when it has one and nothing was measured
            reach = math.dist(base_xy(self.run, a.robot), self._object_xy)
            self.run.holding[a.robot] = Held(self.obj, a.link, measured.get(name) or self._transforms.get(name), name, reach)
            yield StepReport(f"grasp '{name}'", t, states)


register("pick", Pick)
