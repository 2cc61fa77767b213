"""The initial state from a perception stack: object poses taken from tf at start (issue 21, item 6).

An <Initial> object whose element holds no numbers but a `frame="..."` takes its pose from tf;
with --initial-from-tf every object does, each by its `frame`, else by a frame named after its
Kautham name (kthname), else after its name (the numbers written are then not used: they serve
runs without a perception stack). The pose is the frame's in the configuration's world frame
(`<Initial world_frame="...">`, default "world": the frame kautham_node publishes the scene and
the robots' bases in), the latest tf holds, as object-detection nodes publish it (on /tf or
/tf_static, directly or through a camera's frames). Every frame is waited for at once, up to one
timeout; the frames that did not arrive by then are one configuration error naming each frame,
its object, its element and line, and the frames tf knows. The poses are then the configuration's
(ObjectState.pose), so they go to the motion server, the region and <Facts> checks and the task
file's initial state as written poses do.
"""
import time
from typing import List, Optional, Tuple

import rospy
import tf2_ros

from flextamp.errors import ConfigError
from flextamp.poses import axis_angle_from_quaternion

POLL = 0.02   # s between looks at the buffer while frames are missing


def tf_frame(obj, all_objects) -> Optional[Tuple[str, str]]:
    """(frame, how the configuration names it) of an object whose pose comes from tf, else None."""
    if obj.pose is not None and not all_objects:
        return None
    if obj.frame:
        return obj.frame, f'frame="{obj.frame}"'
    if not obj.kautham.isdigit():   # kthindex="3" names no frame
        return obj.kautham, f"--initial-from-tf: frame '{obj.kautham}', named after its Kautham name"
    return obj.name, f"--initial-from-tf: frame '{obj.name}', named after its name"


def take_initial_poses(config, all_objects=False, timeout=5.0, buffer=None, log=print):
    """Sets the pose of every object of config whose pose comes from tf (tf_frame) from tf, waiting
    up to timeout seconds for all of them; buffer: a tf2 buffer (default: one filled by a
    tf2_ros.TransformListener for the wait, which needs rospy's node). Returns the objects set."""
    wanted = [(o, *f) for o in config.objects for f in [tf_frame(o, all_objects)] if f]
    if not wanted:
        return []
    listener = None
    if buffer is None:
        buffer = tf2_ros.Buffer(debug=False)   # debug: a ~tf2_frames service, of no use to a client
        listener = tf2_ros.TransformListener(buffer)
    try:
        missing = _wait(buffer, config.world_frame, wanted, timeout)
    finally:
        if listener is not None:
            listener.unregister()   # the rest of the run reads no tf
    if missing:
        raise ConfigError(_missing_message(config, missing, timeout, buffer))
    for o, frame, _ in wanted:
        t = buffer.lookup_transform_core(config.world_frame, frame, rospy.Time(0)).transform
        p, q = t.translation, t.rotation
        o.pose = [p.x, p.y, p.z] + axis_angle_from_quaternion(q.x, q.y, q.z, q.w)
        log(f'initial state from tf: <Object name="{o.name}"> at ({p.x:.4g}, {p.y:.4g}, {p.z:.4g}) '
            f"in '{config.world_frame}', frame '{frame}'")
    return [o for o, _, _ in wanted]


def _wait(buffer, world, wanted, timeout) -> List[tuple]:
    """The (object, frame, how, tf2's reason) of those not in tf within timeout seconds."""
    deadline = time.monotonic() + timeout
    pending = list(wanted)
    while True:
        checked = [(w, buffer.can_transform_core(world, w[1], rospy.Time(0))) for w in pending]
        pending = [w for w, (found, _) in checked if not found]
        if not pending or time.monotonic() >= deadline:
            return [(*w, why) for w, (found, why) in checked if not found]
        time.sleep(POLL)


def _missing_message(config, missing, timeout, buffer):
    lines = [f'{config.file}:{o.line}: <Object name="{o.name}"> ({how}): frame \'{frame}\' did not arrive '
             f"within {timeout:g} s: no transform to '{config.world_frame}' (tf2: {why.strip()})"
             for o, frame, how, why in missing]
    known = sorted(buffer._getFrameStrings())
    lines.append("known frames: " + ", ".join(known) if known else
                 "tf knows no frame at all (does anything publish on /tf or /tf_static?)")
    return f"the initial state from tf ({len(missing)} of the objects' frames missing):\n  " + "\n  ".join(lines)
