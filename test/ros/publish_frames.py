#!/usr/bin/python3
"""A stand-in for an object-detection node in the rostests: publishes the transforms its arguments
give, each PARENT CHILD x y z qx qy qz qw, on /tf at 10 Hz stamped with the current time, as
detection nodes publish what they see (tf2_ros's static_transform_publisher is not packaged on
Debian; this is also the dynamic case).

usage: rosrun flextamp publish_frames.py (PARENT CHILD x y z qx qy qz qw)..."""
import sys

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped


def transforms(args):
    out = []
    for i in range(0, len(args), 9):
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = args[i:i + 2]
        p, q = t.transform.translation, t.transform.rotation
        p.x, p.y, p.z, q.x, q.y, q.z, q.w = map(float, args[i + 2:i + 9])
        out.append(t)
    return out


def main():
    args = rospy.myargv()[1:]
    if not args or len(args) % 9:
        sys.exit(__doc__.rsplit("\n", 1)[1])
    rospy.init_node("publish_frames")
    sent, broadcaster, rate = transforms(args), tf2_ros.TransformBroadcaster(), rospy.Rate(10)
    try:
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            for t in sent:
                t.header.stamp = now
            broadcaster.sendTransform(sent)
            rate.sleep()
    except rospy.ROSInterruptException:
        pass


if __name__ == "__main__":
    main()
