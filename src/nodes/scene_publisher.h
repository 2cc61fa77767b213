// The open problem as RViz shows it: the obstacles as a latched MarkerArray (~scene), and per
// robot its URDF as robot_description, its joints as sensor_msgs/JointState and its base as a tf
// from `world` to the URDF root (robot_state_publisher does the links). ROS-side translation only:
// every pose, size and colour comes from the session. Meshes reach RViz as STL copies of the
// triangles the core checks (~mesh_cache_dir).
#pragma once
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <shared_mutex>
#include <string>
#include <vector>

#include "session.h"

namespace flextamp_nodes {

// VisualizeScene's rvizfile: a configuration there is used as it is; else ours (rviz/flextamp.rviz)
// is written there. Returns the file, for `rviz -d`; throws kautham::Error when it cannot be written.
std::string rviz_config(const std::string& file);

class ScenePublisher {
 public:
  // Topics and parameters under private_nh (~scene) and per robot (see robot_namespace);
  // joint states and base tf are also republished at ~publish_rate Hz, for viewers that join late,
  // by a timer that reads the session under a shared lock of session_mutex (the node's). The other
  // calls are made by a holder of that lock.
  ScenePublisher(ros::NodeHandle& private_nh, const kautham::Session& session, std::shared_mutex& session_mutex);

  // After a problem opened: the robots' descriptions.
  void opened();
  // After any change of the scene or of the configuration (and after CloseProblem: clears the
  // markers). A failure is logged: what the session did stands.
  void publish() noexcept;

  // "" for a single robot (so /robot_description, /joint_states), else the robot's name.
  std::string robot_namespace(int robot) const;

 private:
  void publish_scene();
  void publish_robots();

  const kautham::Session& session_;
  std::string mesh_cache_dir_;  // ~mesh_cache_dir: the STL copies RViz loads (see viewer_mesh)
  ros::Publisher scene_;
  std::vector<ros::Publisher> joint_states_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Timer timer_;
};

}  // namespace flextamp_nodes
