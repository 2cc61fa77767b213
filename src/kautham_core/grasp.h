// Whether a grasp holds what it picks: how far a gripper is from an obstacle, measured before the
// obstacle is attached to the gripper's link (which carries it wherever it was, however far).
#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "scene.h"

namespace kautham {

// The box around an obstacle's geometry (as drawn: its visual geometry, the collision geometry where
// it has none) in the obstacle's own frame: its extent.
Eigen::AlignedBox3d obstacle_extent(const Scene& scene, int obstacle);

// The point between a parallel gripper's fingers (the links below `link` moved by prismatic joints,
// at least two): the mean of the centres of their shapes' boxes (a finger without shapes: its
// frame), with the robot's links at `link_poses`. None for any other gripper.
std::optional<Eigen::Vector3d> fingers_middle(const RobotModel& model, int link, const std::vector<Eigen::Isometry3d>& link_poses);

// How far the gripper of `link` (the link and every link below it: the fingers) is from the
// obstacle's extent, with the robot's links at `link_poses` (RobotModel::forward). A parallel
// gripper: from the point between its fingers (fingers_middle), 0 when the object is between them
// (fingers beside it, touching its box, do not hold it). Any other: 0 when the link's origin or some
// of the gripper's collision geometry lies in the extent, else the least distance between them
// (from the link's origin when the gripper has no geometry).
double gripper_gap(const Scene& scene, int robot, int link, int obstacle, const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace kautham
