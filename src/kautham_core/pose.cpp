#include "pose.h"

#include <cmath>
#include <sstream>
#include <string>

#include "error.h"

namespace kautham {
namespace {
void expect_seven(const std::vector<double>& values, const char* what, const char* layout) {
  if (values.size() != 7)
    throw Error(std::string(what) + " needs 7 values (" + layout + "), given " + std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v)) throw Error(std::string(what) + " holds a value that is not a finite number");
}
}  // namespace

Eigen::Isometry3d pose_from_quaternion(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(position);
  t.rotate(rotation.normalized());
  return t;
}

bool zero_axis(double ax, double ay, double az) { return !(std::hypot(ax, ay, az) >= kMinAxisLength); }

Eigen::Quaterniond rotation_from_axis_angle(double ax, double ay, double az, double angle, const char* what) {
  if (angle == 0) return Eigen::Quaterniond::Identity();  // whatever the axis: a client's "0 0 0 0" is no rotation
  if (zero_axis(ax, ay, az)) {
    std::ostringstream axis;
    axis << "(" << ax << ", " << ay << ", " << az << ")";
    throw Error(std::string(what) + ": the rotation axis " + axis.str() + " is zero: an axis-angle rotation turns about the axis's direction");
  }
  const Eigen::Vector3d axis = Eigen::Vector3d(ax, ay, az) / std::hypot(ax, ay, az);
  const Eigen::Vector3d v = axis * std::sin(angle / 2);
  return Eigen::Quaterniond(std::cos(angle / 2), v.x(), v.y(), v.z());
}

Eigen::Isometry3d pose_from_axis_angle(double x, double y, double z, double ax, double ay, double az, double angle) {
  return pose_from_quaternion({x, y, z}, rotation_from_axis_angle(ax, ay, az, angle));
}

Eigen::Isometry3d pose_from_axis_angle(const std::vector<double>& v, const char* what) {
  expect_seven(v, what, "x y z ax ay az angle");
  return pose_from_quaternion({v[0], v[1], v[2]}, rotation_from_axis_angle(v[3], v[4], v[5], v[6], what));
}

Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& v, const char* what) {
  expect_seven(v, what, "x y z qx qy qz qw");
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (q.norm() < 1e-9) throw Error(std::string(what) + ": the quaternion is zero");
  return pose_from_quaternion({v[0], v[1], v[2]}, q);
}

std::array<double, 7> axis_angle_of(const Eigen::Isometry3d& pose) {
  const Eigen::AngleAxisd a(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  return {t.x(), t.y(), t.z(), a.axis().x(), a.axis().y(), a.axis().z(), a.angle()};
}

std::array<double, 7> quaternion_of(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

}  // namespace kautham
