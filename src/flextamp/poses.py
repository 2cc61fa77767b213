"""Poses as 7 numbers: x y z qx qy qz qw (robots, IK targets) or x y z ax ay az angle (obstacles)."""
import math

import numpy as np


MIN_AXIS_LENGTH = 1e-12


def quaternion_from_axis_angle(ax, ay, az, angle):
    """Kautham's axis-angle rule, the same in the motion core (pose.h; both run
    test/data/axis_angle.txt): a rotation of angle radians about the axis's direction, the axis
    normalised (its length is no factor): (axis / |axis| * sin(angle/2), cos(angle/2)). An angle of
    0 is no rotation whatever the axis; another angle about an axis shorter than MIN_AXIS_LENGTH
    (no direction) is a ValueError."""
    if angle == 0:
        return np.array([0.0, 0.0, 0.0, 1.0])
    n = math.hypot(ax, ay, az)
    if not n >= MIN_AXIS_LENGTH:
        raise ValueError(f"the rotation axis ({ax:g}, {ay:g}, {az:g}) is zero: an axis-angle rotation turns about the axis's direction")
    s = math.sin(angle / 2) / n
    return np.array([ax * s, ay * s, az * s, math.cos(angle / 2)])


def axis_angle_from_quaternion(qx, qy, qz, qw):
    """The axis-angle ax ay az angle (unit axis, angle in [0, pi]) of a quaternion x y z w, which
    need not be of unit length (tf's are not quite): the inverse of quaternion_from_axis_angle.
    No rotation is 0 0 1 0, as the demo's configurations write it."""
    q = np.array([qx, qy, qz, qw], dtype=float)
    q = q / np.linalg.norm(q) * (1.0 if qw >= 0 else -1.0)   # q and -q: the same rotation, the shorter way
    s = float(np.linalg.norm(q[:3]))
    if s < MIN_AXIS_LENGTH:
        return [0.0, 0.0, 1.0, 0.0]
    return list(q[:3] / s) + [2 * math.atan2(s, q[3])]


def quaternion_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def rotate(q, v):
    qv = np.array([v[0], v[1], v[2], 0.0])
    conj = np.array([-q[0], -q[1], -q[2], q[3]])
    return quaternion_multiply(quaternion_multiply(q, qv), conj)[:3]


def compose(a, b):
    """a ∘ b for poses x y z qx qy qz qw."""
    qa, qb = np.array(a[3:]), np.array(b[3:])
    position = np.array(a[:3]) + rotate(qa, b[:3])
    q = quaternion_multiply(qa, qb)
    return list(position) + list(q / np.linalg.norm(q))


def from_axis_angle_pose(p):
    return list(p[:3]) + list(quaternion_from_axis_angle(*p[3:7]))


def angle_between(qa, qb):
    """Rotation angle (rad) between two unit quaternions x y z w."""
    dot = abs(float(np.dot(np.array(qa) / np.linalg.norm(qa), np.array(qb) / np.linalg.norm(qb))))
    return 2 * math.acos(min(1.0, dot))


def inverse(p):
    """The inverse of a pose x y z qx qy qz qw."""
    conj = np.array([-p[3], -p[4], -p[5], p[6]])
    return list(-rotate(conj, p[:3])) + list(conj)
