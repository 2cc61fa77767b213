#include "parametrisation.h"

#include <algorithm>
#include <cmath>

#include "error.h"

namespace kautham {

void Parametrisation::add_robot(const std::string& name, const Eigen::Isometry3d& home, const Limit limits[3], const RobotModel& model) {
  RobotDofs r;
  r.name = name;
  r.home = home;
  std::copy(limits, limits + 3, r.limits);
  update_base_range(r);
  r.first_parameter = static_cast<int>(parameter_names_.size());
  for (const char* base : {"X", "Y", "Z", "X1", "X2", "X3"}) parameter_names_.push_back(name + "/" + base);
  for (size_t l = 1; l < model.links.size(); ++l) {
    parameter_names_.push_back(name + "/" + model.links[l].name);
    r.joints.push_back({model.links[l].type, model.links[l].lower, model.links[l].upper, model.links[l].mimic, model.links[l].joint});
  }
  robots_.push_back(std::move(r));
}

const Eigen::VectorXd& Parametrisation::default_offsets() const {
  if (default_offsets_.size() != static_cast<Eigen::Index>(parameter_names_.size()))
    default_offsets_ = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(parameter_names_.size()), 0.5);  // X1 X2 X3 included
  return default_offsets_;
}

// The world-frame Limits corners in the Home frame; an axis whose bounds coincide there (or that
// has no Limits) stays at Home.
void Parametrisation::update_base_range(RobotDofs& r) const {
  Eigen::Vector3d low, high;
  for (int a = 0; a < 3; ++a) {
    low[a] = r.limits[a].given ? r.limits[a].min : r.home.translation()[a];
    high[a] = r.limits[a].given ? r.limits[a].max : r.home.translation()[a];
  }
  r.base_min = r.home.inverse() * low;
  r.base_max = r.home.inverse() * high;
  for (int a = 0; a < 3; ++a)
    if (std::abs(r.base_max[a] - r.base_min[a]) < 1e-12) r.base_min[a] = r.base_max[a] = 0;
}

bool Parametrisation::base_moves(int robot) const {
  for (int k = 0; k < kBaseParameters; ++k)
    if (controls_.names(robots_[robot].first_parameter + k)) return true;
  return false;
}

void Parametrisation::set_home(int robot, const Eigen::Isometry3d& home) {
  robots_[robot].home = home;
  update_base_range(robots_[robot]);
}

ControlSet Parametrisation::read_controls(const std::string& path) const {
  return ControlSet::read(path, parameter_names_, default_offsets());
}

// One control per moving DOF: every base axis with a range, and every joint that is not fixed.
// The base orientation is not controlled and keeps Home's (offsets X1 X2 X3 of 0).
ControlSet Parametrisation::parse_controls(const std::string& xml) const {
  return ControlSet::parse(xml, parameter_names_, default_offsets());
}

ControlSet Parametrisation::default_controls() const {
  Eigen::VectorXd offsets = default_offsets();
  for (const RobotDofs& r : robots_) offsets.segment<3>(r.first_parameter + 3).setZero();
  std::vector<int> controlled;
  for (const RobotDofs& r : robots_) {
    for (int a = 0; a < 3; ++a)
      if (r.base_max[a] != r.base_min[a]) controlled.push_back(r.first_parameter + a);
    for (size_t j = 0; j < r.joints.size(); ++j)
      if (r.joints[j].type != JointType::Fixed && r.joints[j].mimic.leader < 0) controlled.push_back(r.first_parameter + kBaseParameters + static_cast<int>(j));
  }
  return ControlSet::one_per_parameter(parameter_names_, controlled, offsets);
}

ControlSet Parametrisation::no_controls() const { return ControlSet::one_per_parameter(parameter_names_, {}, default_offsets()); }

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
    const bool moves = base_moves(static_cast<int>(i));
    s.root = r.home;
    if (moves) {
      s.root.translate(position);
      s.root.rotate(q);
    }
    s.orientation = moves ? Eigen::Quaterniond(r.home.linear()) * q : Eigen::Quaterniond(r.home.linear());
    s.joints.resize(r.joints.size());
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const RobotDofs::Joint& joint = r.joints[j];
      s.joints[j] = joint.type == JointType::Fixed ? 0.0 : joint.lower + p[k + kBaseParameters + j] * (joint.upper - joint.lower);
    }
  }
  follow_mimics(out);
}

void Parametrisation::follow_mimics(std::vector<RobotState>& states) const {
  for (size_t i = 0; i < robots_.size(); ++i)
    for (size_t j = 0; j < robots_[i].joints.size(); ++j) {
      const RobotDofs::Joint& joint = robots_[i].joints[j];
      if (joint.mimic.leader >= 0)  // leaders never mimic: one pass
        states[i].joints[j] = std::clamp(joint.mimic.multiplier * states[i].joints[joint.mimic.leader] + joint.mimic.offset, joint.lower, joint.upper);
    }
}

double Parametrisation::joint_change_bound(int robot, int j, const Eigen::VectorXd& dp) const {
  const RobotDofs& r = robots_[robot];
  const RobotDofs::Joint& joint = r.joints[j];
  const int moved = joint.mimic.leader >= 0 ? joint.mimic.leader : j;
  const RobotDofs::Joint& source = r.joints[moved];
  const double factor = joint.mimic.leader >= 0 ? std::abs(joint.mimic.multiplier) : 1.0;
  return factor * dp[r.first_parameter + kBaseParameters + moved] * (source.upper - source.lower);
}

std::vector<std::string> Parametrisation::mimic_conflicts(const ControlSet& controls) const {
  // A joint's value is affine in the controls (before clamping): q = lo + (hi - lo) (o + M (c - 0.5)).
  // The file agrees with a mimic when the follower's affine map is the mimic of the leader's.
  const Eigen::MatrixXd& map = controls.matrix();
  const Eigen::VectorXd& offsets = controls.offsets();
  std::vector<std::string> out;
  for (const RobotDofs& r : robots_)
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const RobotDofs::Joint& follower = r.joints[j];
      const int f = r.first_parameter + kBaseParameters + static_cast<int>(j);
      if (follower.mimic.leader < 0 || !controls.names(f)) continue;
      const RobotDofs::Joint& leader = r.joints[follower.mimic.leader];
      const int l = r.first_parameter + kBaseParameters + follower.mimic.leader;
      const double f_range = follower.upper - follower.lower, l_range = leader.upper - leader.lower;
      const Eigen::VectorXd by_file = f_range * map.row(f).transpose();
      const Eigen::VectorXd by_mimic = follower.mimic.multiplier * l_range * map.row(l).transpose();
      const double at_middle_file = follower.lower + f_range * offsets[f];
      const double at_middle_mimic = follower.mimic.multiplier * (leader.lower + l_range * offsets[l]) + follower.mimic.offset;
      const double tolerance = 1e-6 * (1 + std::abs(follower.lower) + std::abs(follower.upper));
      std::string says;
      for (int c = 0; c < map.cols() && says.empty(); ++c)
        if (std::abs(by_file[c] - by_mimic[c]) > tolerance)
          says = "control '" + controls.names()[c] + "' moves it by " + std::to_string(by_file[c]) + " over its range, the mimic by " +
                 std::to_string(by_mimic[c]);
      if (says.empty() && std::abs(at_middle_file - at_middle_mimic) > tolerance)
        says = "with every control at 0.5 it is at " + std::to_string(at_middle_file) + ", the mimic puts it at " + std::to_string(at_middle_mimic);
      if (!says.empty())
        out.push_back(controls.file() + ": DOF '" + parameter_names_[f] +
                      "' is driven against its URDF <mimic> (" + std::to_string(follower.mimic.multiplier) + " x '" + follower.mimic.leader_joint +
                      "' + " + std::to_string(follower.mimic.offset) + "): " + says + "; the mimic is used");
    }
  return out;
}

Eigen::VectorXd Parametrisation::parameters(const std::vector<RobotState>& states) const {
  Eigen::VectorXd p = default_offsets();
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

void Parametrisation::check_within_limits(const std::vector<RobotState>& states) const {
  // Rows come as float32: a margin for their rounding.
  auto outside = [](double v, double low, double high) {
    const double margin = 1e-4 + 1e-6 * std::abs(v);
    return !(v >= low - margin && v <= high + margin);
  };
  auto text = [](double v) { return std::to_string(v); };
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotDofs& r = robots_[i];
    for (int a = 0; a < 3; ++a) {
      const double v = states[i].root.translation()[a];
      if (r.limits[a].given && outside(v, r.limits[a].min, r.limits[a].max))
        throw Error("robot " + r.name + ": base " + "XYZ"[a] + " = " + text(v) + " is outside its Limits [" + text(r.limits[a].min) + ", " +
                    text(r.limits[a].max) + "]");
    }
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const RobotDofs::Joint& joint = r.joints[j];
      const double v = states[i].joints[j];
      if (joint.type != JointType::Fixed && outside(v, joint.lower, joint.upper))
        throw Error("robot " + r.name + ": joint value " + std::to_string(j) + " (" + parameter_names_[r.first_parameter + kBaseParameters + j] +
                    ") = " + text(v) + " is outside its limits [" + text(joint.lower) + ", " + text(joint.upper) + "]");
    }
  }
}

std::vector<double> Parametrisation::controls_for(const std::vector<RobotState>& states) const {
  const Eigen::VectorXd c = controls_.controls_for(parameters(states));
  return std::vector<double>(c.data(), c.data() + c.size());
}

}  // namespace kautham
