#include "parametrisation.h"

#include <algorithm>
#include <cmath>

namespace kautham {

void Parametrisation::add_robot(const std::string& name, const Eigen::Isometry3d& home, const Limit limits[3], const RobotModel& model) {
  RobotDofs r;
  r.name = name;
  r.home = home;
  std::copy(limits, limits + 3, r.limits);
  update_base_range(r);
  r.first_parameter = static_cast<int>(parameter_names_.size());
  std::vector<double> offsets(default_offsets_.data(), default_offsets_.data() + default_offsets_.size());
  for (const char* base : {"X", "Y", "Z", "X1", "X2", "X3"}) {
    parameter_names_.push_back(name + "/" + base);
    // Orientation offsets default to 0: the base keeps its Home orientation.
    offsets.push_back(base[1] ? 0.0 : 0.5);
  }
  for (size_t l = 1; l < model.links.size(); ++l) {
    parameter_names_.push_back(name + "/" + model.links[l].name);
    offsets.push_back(0.5);
    r.joints.push_back({model.links[l].type, model.links[l].lower, model.links[l].upper});
  }
  default_offsets_ = Eigen::Map<Eigen::VectorXd>(offsets.data(), static_cast<int>(offsets.size()));
  robots_.push_back(std::move(r));
}

void Parametrisation::update_base_range(RobotDofs& r) const {
  for (int a = 0; a < 3; ++a) {
    r.base_min[a] = r.limits[a].min;
    r.base_max[a] = r.limits[a].max;
  }
}

void Parametrisation::set_home(int robot, const Eigen::Isometry3d& home) {
  robots_[robot].home = home;
  update_base_range(robots_[robot]);
}

ControlSet Parametrisation::read_controls(const std::string& path) const {
  return ControlSet::read(path, parameter_names_, default_offsets_);
}

ControlSet Parametrisation::default_controls() const {
  std::vector<int> controlled;
  for (const RobotDofs& r : robots_) {
    for (int a = 0; a < 3; ++a)
      if (r.base_max[a] != r.base_min[a]) controlled.push_back(r.first_parameter + a);
    for (size_t j = 0; j < r.joints.size(); ++j)
      if (r.joints[j].type != JointType::Fixed) controlled.push_back(r.first_parameter + kBaseParameters + static_cast<int>(j));
  }
  return ControlSet::one_per_parameter(parameter_names_, controlled, default_offsets_);
}

void Parametrisation::states(const double* controls, std::vector<RobotState>& out) const {
  states_from_parameters(controls_.parameters(controls), out);
}

void Parametrisation::states_from_parameters(const Eigen::VectorXd& p, std::vector<RobotState>& out) const {
  out.resize(robots_.size());
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotDofs& r = robots_[i];
    const int k = r.first_parameter;
    const Eigen::Vector3d position = r.base_min + p.segment<3>(k).cwiseProduct(r.base_max - r.base_min);
    const double p1 = p[k + 3], p2 = p[k + 4], p3 = p[k + 5];
    const Eigen::Quaterniond q = Eigen::Quaterniond(std::sqrt(1 - p1) * std::cos(M_PI * p3), std::sqrt(p1) * std::sin(2 * M_PI * p2),
                                                    std::sqrt(p1) * std::cos(2 * M_PI * p2), std::sqrt(1 - p1) * std::sin(M_PI * p3))
                                     .normalized();
    RobotState& s = out[i];
    s.root = r.home;
    s.root.translate(position);
    s.root.rotate(q);
    s.orientation = Eigen::Quaterniond(r.home.linear()) * q;
    s.joints.resize(r.joints.size());
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const RobotDofs::Joint& joint = r.joints[j];
      s.joints[j] = joint.type == JointType::Fixed ? 0.0 : joint.lower + p[k + kBaseParameters + j] * (joint.upper - joint.lower);
    }
  }
}

Eigen::VectorXd Parametrisation::parameters(const std::vector<RobotState>& states) const {
  Eigen::VectorXd p = default_offsets_;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotDofs& r = robots_[i];
    const int k = r.first_parameter;
    const Eigen::Isometry3d local = r.home.inverse() * states[i].root;
    for (int a = 0; a < 3; ++a) {
      const double range = r.base_max[a] - r.base_min[a];
      p[k + a] = range != 0 ? std::clamp((local.translation()[a] - r.base_min[a]) / range, 0.0, 1.0) : 0.5;
    }
    Eigen::Quaterniond q(local.linear());
    if (q.z() < 0 || (q.z() == 0 && q.w() < 0)) q.coeffs() = -q.coeffs();
    const double p1 = std::clamp(q.x() * q.x() + q.y() * q.y(), 0.0, 1.0);
    const double two_pi = 2 * M_PI;
    p[k + 3] = p1;
    p[k + 4] = p1 > 1e-12 ? std::fmod(std::atan2(q.x(), q.y()) + two_pi, two_pi) / two_pi : 0.0;
    p[k + 5] = std::atan2(q.z(), q.w()) / M_PI;
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const double range = r.joints[j].upper - r.joints[j].lower;
      p[k + kBaseParameters + j] = range > 0 ? std::clamp((states[i].joints[j] - r.joints[j].lower) / range, 0.0, 1.0) : 0.5;
    }
  }
  return p;
}

std::vector<double> Parametrisation::controls_for(const std::vector<RobotState>& states) const {
  const Eigen::VectorXd c = controls_.controls_for(parameters(states));
  return std::vector<double>(c.data(), c.data() + c.size());
}

}  // namespace kautham
