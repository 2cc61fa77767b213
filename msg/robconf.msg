geometry_msgs/Pose base
float32[] joints
