#include "row_codec.h"

#include "error.h"
#include "pose.h"

namespace kautham {

void RowCodec::add_robot(const std::string& name, const RobotModel& model) {
  robot_names_.push_back(name);
  joint_counts_.push_back(model.links.size() - 1);
  for (const char* base : {"x", "y", "z", "qx", "qy", "qz", "qw"}) names_.push_back(name + "/" + base);
  for (size_t l = 1; l < model.links.size(); ++l) names_.push_back(name + "/" + model.links[l].name);
}

std::vector<double> RowCodec::row(const std::vector<RobotState>& states) const {
  std::vector<double> values;
  values.reserve(names_.size());
  for (const RobotState& s : states) {
    const Eigen::Quaterniond& q = s.orientation;
    const Eigen::Vector3d t = s.root.translation();
    values.insert(values.end(), {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()});
    values.insert(values.end(), s.joints.begin(), s.joints.end());
  }
  return values;
}

std::vector<RobotState> RowCodec::states(const std::vector<double>& row) const {
  if (row.size() != names_.size())
    throw Error("a configuration row has " + std::to_string(names_.size()) + " values (one per row name), given " + std::to_string(row.size()));
  std::vector<RobotState> states(robot_names_.size());
  size_t k = 0;
  for (size_t i = 0; i < robot_names_.size(); ++i) {
    const Eigen::Quaterniond q(row[k + 6], row[k + 3], row[k + 4], row[k + 5]);
    if (q.norm() < 1e-9) throw Error("the quaternion of robot " + robot_names_[i] + " in the row is zero");
    states[i].orientation = q.normalized();
    states[i].root = pose_from_quaternion(Eigen::Vector3d(row[k], row[k + 1], row[k + 2]), q);
    k += 7;
    states[i].joints.assign(row.begin() + k, row.begin() + k + joint_counts_[i]);
    k += joint_counts_[i];
  }
  return states;
}

}  // namespace kautham
