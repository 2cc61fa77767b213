// Poses as Kautham writes them: axis-angle (obstacles, Home, task files) and quaternions (robots,
// GetPath rows), to and from Eigen isometries. One place, used by the core, the node and the tools.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace kautham {

// Kautham's axis-angle rule, the same in flextamp/poses.py (both run test/data/axis_angle.txt): a
// rotation of `angle` radians about the axis's direction; the axis is normalised, its length is
// no factor. An angle of 0 is no rotation whatever the axis; another angle about an axis shorter
// than kMinAxisLength (no direction) is kautham::Error naming `what`.
constexpr double kMinAxisLength = 1e-12;
bool zero_axis(double ax, double ay, double az);
// (axis / |axis| * sin(angle/2), cos(angle/2)).
Eigen::Quaterniond rotation_from_axis_angle(double ax, double ay, double az, double angle, const char* what = "an axis-angle rotation");
// x y z, then an axis and an angle, as above.
Eigen::Isometry3d pose_from_axis_angle(double x, double y, double z, double ax, double ay, double az, double angle);
// 7 values x y z ax ay az angle; throws kautham::Error naming `what` for another count.
Eigen::Isometry3d pose_from_axis_angle(const std::vector<double>& values, const char* what);
// 7 values x y z qx qy qz qw; throws for another count or a zero quaternion.
Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& values, const char* what);
Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation);

std::array<double, 7> axis_angle_of(const Eigen::Isometry3d& pose);   // x y z ax ay az angle
std::array<double, 7> quaternion_of(const Eigen::Isometry3d& pose);   // x y z qx qy qz qw

}  // namespace kautham
