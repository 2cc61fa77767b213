// Whether a grasp holds what it picks: how far a gripper is from an obstacle, measured before the
// obstacle is attached to the gripper's link (which carries it wherever it was, however far).
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "scene.h"

namespace kautham {

// The box around an obstacle's geometry (as drawn: its visual geometry, the collision geometry where
// it has none) in the obstacle's own frame: its extent.
Eigen::AlignedBox3d obstacle_extent(const Scene& scene, int obstacle);

// How far the gripper of `link` (the link and every link below it: the fingers) is from the
// obstacle's extent, with the robot's links at `link_poses` (RobotModel::forward): 0 when the link's
// origin or some of the gripper's collision geometry lies in it, else the least distance between
// them (from the link's origin when the gripper has no geometry).
double gripper_gap(const Scene& scene, int robot, int link, int obstacle, const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace kautham
