// Poses as Kautham writes them: axis-angle (obstacles, Home, task files) and quaternions (robots,
// GetPath rows), to and from Eigen isometries. One place, used by the core, the node and the tools.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace kautham {

// x y z, then an axis and an angle. As in Kautham, the quaternion (axis * sin(angle/2), cos(angle/2))
// is normalised, not the axis: a zero axis is the identity whatever the angle.
Eigen::Isometry3d pose_from_axis_angle(double x, double y, double z, double ax, double ay, double az, double angle);
// 7 values x y z ax ay az angle; throws kautham::Error naming `what` for another count.
Eigen::Isometry3d pose_from_axis_angle(const std::vector<double>& values, const char* what);
// 7 values x y z qx qy qz qw; throws for another count or a zero quaternion.
Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& values, const char* what);
Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation);

std::array<double, 7> axis_angle_of(const Eigen::Isometry3d& pose);   // x y z ax ay az angle
std::array<double, 7> quaternion_of(const Eigen::Isometry3d& pose);   // x y z qx qy qz qw

}  // namespace kautham
