// Generic numerical inverse kinematics in the active control space: damped least squares on the
// pose of one link, with random restarts, controls kept in [0,1] (so joint limits and couplings
// hold), and a collision-free result, within a time budget. The restarts draw from OMPL's RNG, so
// Session::set_seed (the node's ~seed) makes them repeat.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "scene.h"

namespace kautham {

struct IKRequest {
  int robot = 0;
  int link = -1;                         // the link whose pose is wanted
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  std::vector<double> seed;              // controls to start from; empty: the middle of the space
  double time_budget = 1.0;              // seconds
  double position_tolerance = 1e-3;      // metres
  double orientation_tolerance = 1e-2;   // radians
};

struct IKResult {
  bool found = false;
  std::vector<double> controls;
  std::string message;                   // why not, or what was found
  int attempts = 0;
};

IKResult solve_ik(const Scene& scene, const IKRequest& request);

// Pose of a robot link at the given controls.
Eigen::Isometry3d link_pose(const Scene& scene, int robot, int link, const double* controls);

}  // namespace kautham
