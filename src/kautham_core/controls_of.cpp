#include "controls_of.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "error.h"

namespace kautham {
namespace {

std::string g(double v) {  // as %g: what a user typed comes back as typed
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Around a configuration, a value the controls give this near it is it (controls travel as
// float32 in ROS messages: 1e-7 of a joint's range).
constexpr double kAroundTolerance = 1e-5;

struct JointRef {
  int robot, joint;
};

}  // namespace

ControlsOf controls_of(const Parametrisation& dofs, const std::vector<std::pair<std::string, double>>& joints, const std::optional<BasePose>& base,
                       const std::vector<RobotState>* around) {
  const ControlSet& set = dofs.controls();
  const std::string file = set.file().empty() ? std::string("the default controls") : set.file();
  auto parameter = [&](int r, int j) { return dofs.robot(r).first_parameter + Parametrisation::kBaseParameters + j; };
  auto moved = [&](int p) { return set.matrix().row(p).cwiseAbs().sum() > 0; };  // by a control, not only placed by an <Offset>
  // A follower moves when its leader does.
  auto joint_moved = [&](int r, int j) {
    const int leader = dofs.robot(r).joints[j].mimic.leader;
    return moved(parameter(r, leader >= 0 ? leader : j));
  };
  std::map<std::string, std::vector<JointRef>> by_name;
  std::vector<std::string> moving;  // plain names, in URDF order
  for (int r = 0; r < dofs.num_robots(); ++r)
    for (int j = 0; j < static_cast<int>(dofs.robot(r).joints.size()); ++j) {
      const RobotDofs::Joint& joint = dofs.robot(r).joints[j];
      if (joint.type == JointType::Fixed) continue;
      std::vector<JointRef>& same = by_name[joint.name];
      if (same.empty()) moving.push_back(joint.name);
      same.push_back({r, j});
      by_name[dofs.robot(r).name + "/" + joint.name] = {{r, j}};
    }
  auto plain_name = [&](int r, int j) {
    const std::string& name = dofs.robot(r).joints[j].name;
    return by_name[name].size() == 1 ? name : dofs.robot(r).name + "/" + name;
  };

  // Where the robots are around, else where the controls' offsets put them; the joints and base
  // asked for are set on that.
  std::vector<RobotState> wanted;
  if (around) wanted = *around;
  else dofs.states_from_parameters(set.offsets(), wanted);
  struct Asked {
    JointRef at;
    std::string name;
    double value;
  };
  std::map<int, Asked> asked;  // by parameter: the differences in the DOFs' order
  for (const auto& [name, value] : joints) {
    const auto found = by_name.find(name);
    if (found == by_name.end()) {
      std::string all;
      for (const std::string& m : moving) all += (all.empty() ? "" : ", ") + m;
      throw Error("no moving joint '" + name + "' (the robots' moving joints: " + all + ")");
    }
    if (found->second.size() > 1) throw Error("joint '" + name + "' is in several robots: name it ROBOT/" + name);
    const JointRef at = found->second[0];
    const int p = parameter(at.robot, at.joint);
    if (!joint_moved(at.robot, at.joint))
      throw Error(file + ": no control moves joint '" + name + "' (DOF " + dofs.parameter_names()[p] + "): it stays where the <Offset> puts it, " +
                  g(wanted[at.robot].joints[at.joint]));
    wanted[at.robot].joints[at.joint] = value;
    asked[p] = {at, name, value};
  }
  std::string missing;
  for (int r = 0; r < dofs.num_robots(); ++r)
    for (int j = 0; j < static_cast<int>(dofs.robot(r).joints.size()); ++j) {
      const RobotDofs::Joint& joint = dofs.robot(r).joints[j];
      if (joint.type != JointType::Fixed && joint.mimic.leader < 0 && joint_moved(r, j) && !asked.count(parameter(r, j)))
        missing += (missing.empty() ? "" : ", ") + plain_name(r, j);
    }
  if (!missing.empty() && !around) throw Error(file + ": its controls move joints not given: " + missing + " (give each NAME=VALUE)");
  if (base && (base->robot < 0 || base->robot >= dofs.num_robots()))
    throw Error("--robot " + std::to_string(base->robot) + ": the problem has " + std::to_string(dofs.num_robots()) + " robots");
  for (int r = 0; r < dofs.num_robots(); ++r) {
    const int first = dofs.robot(r).first_parameter;
    bool base_moved = false;
    for (int k = 0; k < Parametrisation::kBaseParameters; ++k) base_moved = base_moved || moved(first + k);
    if (base_moved && !around && !(base && base->robot == r))
      throw Error(file + ": its controls move the base of " + dofs.robot(r).name + ": give --base X Y YAW" + (r ? " --robot " + std::to_string(r) : ""));
  }
  if (base) {
    RobotState& s = wanted[base->robot];
    s.root = Eigen::Translation3d(base->x, base->y, dofs.robot(base->robot).home.translation().z()) * Eigen::AngleAxisd(base->yaw, Eigen::Vector3d::UnitZ());
  }
  dofs.follow_mimics(wanted);  // a follower's value is its leader's business

  ControlsOf out;
  out.controls = dofs.controls_for(wanted);
  std::vector<RobotState> got;
  dofs.states(out.controls.data(), got);
  for (const auto& [p, a] : asked) {
    const RobotDofs::Joint& joint = dofs.robot(a.at.robot).joints[a.at.joint];
    const double value = got[a.at.robot].joints[a.at.joint];
    if (std::abs(value - a.value) <= 1e-9) continue;
    std::string line = a.name + ": asked " + g(a.value) + ", the controls give " + g(value);
    if (!(joint.lower <= a.value && a.value <= joint.upper)) line += " (its limits are [" + g(joint.lower) + ", " + g(joint.upper) + "])";
    if (joint.mimic.leader >= 0) line += " (it mimics " + joint.mimic.leader_joint + ")";
    out.differences.push_back(line);
  }
  // Around a configuration, what was not asked is the configuration's: said where the controls
  // do not give it (an arm the control set holds elsewhere, a base its <Offset> puts elsewhere).
  if (around)
    for (int r = 0; r < dofs.num_robots(); ++r) {
      for (int j = 0; j < static_cast<int>(dofs.robot(r).joints.size()); ++j) {
        const RobotDofs::Joint& joint = dofs.robot(r).joints[j];
        if (joint.type == JointType::Fixed || asked.count(parameter(r, j))) continue;
        const double was = (*around)[r].joints[j], value = got[r].joints[j];
        if (std::abs(value - was) > kAroundTolerance) out.differences.push_back(plain_name(r, j) + ": at " + g(was) + ", the controls give " + g(value));
      }
      if (base && base->robot == r) continue;
      const Eigen::Isometry3d &was = (*around)[r].root, &root = got[r].root;
      if ((root.translation() - was.translation()).norm() > kAroundTolerance ||
          Eigen::Quaterniond(root.linear()).angularDistance(Eigen::Quaterniond(was.linear())) > kAroundTolerance)
        out.differences.push_back("the base of " + dofs.robot(r).name + ": at x y z " + g(was.translation().x()) + " " + g(was.translation().y()) +
                                  " " + g(was.translation().z()) + ", the controls put it at " + g(root.translation().x()) + " " +
                                  g(root.translation().y()) + " " + g(root.translation().z()));
    }
  if (base) {
    const Eigen::Isometry3d& asked_root = wanted[base->robot].root;
    const Eigen::Isometry3d& root = got[base->robot].root;
    if ((root.translation() - asked_root.translation()).norm() > 1e-9 ||
        Eigen::Quaterniond(root.linear()).angularDistance(Eigen::Quaterniond(asked_root.linear())) > 1e-9)
      out.differences.push_back("the base: asked x y yaw " + g(base->x) + " " + g(base->y) + " " + g(base->yaw) +
                                ", outside what its Limits and controls reach");
  }
  return out;
}

std::vector<std::string> dof_listing(const Parametrisation& dofs, const ProblemSpec& spec) {
  std::vector<std::string> lines;
  for (int r = 0; r < dofs.num_robots(); ++r) {
    const RobotDofs& robot = dofs.robot(r);
    lines.push_back("robot " + robot.name + " (" + spec.robots[r].urdf + "): DOF, link index, joint, limits");
    for (int k = 0; k < Parametrisation::kBaseParameters; ++k) lines.push_back("  " + dofs.parameter_names()[robot.first_parameter + k] + "  (base)");
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      const RobotDofs::Joint& joint = robot.joints[j];
      std::string line = "  " + dofs.parameter_names()[robot.first_parameter + Parametrisation::kBaseParameters + j] + "  link " +
                         std::to_string(j + 1) + "  " + joint.name + "  ";
      line += joint.type == JointType::Fixed ? std::string("fixed") : "[" + g(joint.lower) + ", " + g(joint.upper) + "]";
      if (joint.mimic.leader >= 0) line += "  mimics " + joint.mimic.leader_joint;
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace kautham
