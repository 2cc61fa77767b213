#include "ik.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <ompl/util/RandomNumbers.h>

namespace kautham {

Eigen::Isometry3d link_pose(const Scene& scene, int robot, int link, const double* controls) {
  thread_local std::vector<RobotState> states;
  thread_local std::vector<Eigen::Isometry3d> poses;
  scene.states_from_controls(controls, states);
  scene.robot(robot).forward(states[robot].root, states[robot].joints.data(), poses);
  return poses[link];
}

namespace {

// Position error, then orientation error as a rotation vector (both in the world frame).
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd r(target.linear() * current.linear().transpose());
  e.tail<3>() = r.angle() * r.axis();
  return e;
}

// Where the part of the chain that the active controls move hangs from, and how far from there
// the link's origin can be: the sum of the chain's link lengths (a prismatic joint's with its whole
// travel). Infinite when the root moves (the base is among the controls) or a prismatic joint has
// no limits.
struct ArmReach {
  int anchor_link = 0;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // its world position at the seed
  double reach = std::numeric_limits<double>::infinity();
};

ArmReach arm_reach(const Scene& scene, int robot, int link, const Eigen::VectorXd& seed, const std::vector<bool>& moves_link) {
  const RobotModel& model = scene.robot(robot);
  std::vector<RobotState> states;
  std::vector<Eigen::Isometry3d> at_seed, probed;
  scene.states_from_controls(seed.data(), states);
  model.forward(states[robot].root, states[robot].joints.data(), at_seed);
  std::vector<bool> moves(model.links.size(), false);
  for (int j = 0; j < seed.size(); ++j) {
    if (!moves_link[j]) continue;
    Eigen::VectorXd probe = seed;
    probe[j] = probe[j] < 0.5 ? probe[j] + 0.05 : probe[j] - 0.05;
    scene.states_from_controls(probe.data(), states);
    model.forward(states[robot].root, states[robot].joints.data(), probed);
    for (size_t l = 0; l < moves.size(); ++l) moves[l] = moves[l] || !probed[l].isApprox(at_seed[l], 1e-12);
  }
  ArmReach arm;
  if (moves[0]) return arm;
  double reach = 0;
  for (int l = link; l > 0 && moves[l]; l = model.links[l].parent) {
    const Link& k = model.links[l];
    const bool unlimited = k.type == JointType::Prismatic && k.lower == 0 && k.upper == 0;
    if (unlimited) return arm;
    reach += k.joint_origin.translation().norm() + (k.type == JointType::Prismatic ? std::max(std::abs(k.lower), std::abs(k.upper)) : 0);
    arm.anchor_link = k.parent;
  }
  arm.anchor = at_seed[arm.anchor_link].translation();
  arm.reach = reach;
  return arm;
}

}  // namespace

IKResult solve_ik(const Scene& scene, const IKRequest& req) {
  IKResult result;
  const int n = scene.num_controls();
  if (req.robot < 0 || req.robot >= scene.num_robots()) { result.message = "no robot " + std::to_string(req.robot); return result; }
  if (req.link < 0 || req.link >= static_cast<int>(scene.robot(req.robot).links.size())) {
    result.message = "no link " + std::to_string(req.link) + " in robot " + scene.robot_name(req.robot);
    return result;
  }
  if (!req.seed.empty() && static_cast<int>(req.seed.size()) != n) {
    result.message = "seed has " + std::to_string(req.seed.size()) + " controls, the control set has " + std::to_string(n);
    return result;
  }
  // Clamped: a huge budget would overflow the clock (and means "no limit" anyway).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::min(req.time_budget, 1e6));
  ompl::RNG rng;  // seeded from OMPL's seed sequence: one per call, so a session's calls repeat after set_seed
  const double damping = 0.05, step = 1e-6;
  bool reached_in_collision = false;
  std::string collision;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 0.5);
  if (!req.seed.empty()) x = Eigen::Map<const Eigen::VectorXd>(req.seed.data(), n);
  const Eigen::VectorXd seed = x;
  // Controls that do not move the link (a gripper, when placing the wrist) keep their seed values,
  // restarts included.
  std::vector<bool> moves_link(n, false);
  const Eigen::Isometry3d at_seed = link_pose(scene, req.robot, req.link, x.data());
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd probe = x;
    probe[j] = probe[j] < 0.5 ? probe[j] + 0.05 : probe[j] - 0.05;
    const Eigen::Isometry3d moved = link_pose(scene, req.robot, req.link, probe.data());
    moves_link[j] = !moved.isApprox(at_seed, 1e-12);
  }
  const ArmReach arm = arm_reach(scene, req.robot, req.link, x, moves_link);
  const double away = (req.target.translation() - arm.anchor).norm();
  if (away > arm.reach + req.position_tolerance) {
    char text[256];
    std::snprintf(text, sizeof text, "the target is %.3f m from %s, %.3f m beyond the arm's reach of %.3f m (the sum of its link lengths from there)",
                  away, scene.robot(req.robot).links[arm.anchor_link].name.c_str(), away - arm.reach, arm.reach);
    result.message = text;
    return result;
  }
  while (std::chrono::steady_clock::now() < deadline) {
    ++result.attempts;
    for (int iteration = 0; iteration < 300; ++iteration) {
      const Eigen::Matrix<double, 6, 1> e = pose_error(req.target, link_pose(scene, req.robot, req.link, x.data()));
      if (e.head<3>().norm() < req.position_tolerance && e.tail<3>().norm() < req.orientation_tolerance) {
        const CollisionReport c = scene.check(x.data());
        if (c.free) {
          result.found = true;
          result.controls.assign(x.data(), x.data() + n);
          result.message = "solution found after " + std::to_string(result.attempts) + " attempt(s)";
          return result;
        }
        reached_in_collision = true;
        collision = c.describe();
        break;
      }
      Eigen::MatrixXd jacobian(6, n);  // numerical: controls may be coupled, joints of any type
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd probe = x;
        probe[j] += step;
        const Eigen::Matrix<double, 6, 1> ej = pose_error(req.target, link_pose(scene, req.robot, req.link, probe.data()));
        jacobian.col(j) = (e - ej) / step;
      }
      const Eigen::MatrixXd jjt = jacobian * jacobian.transpose() + damping * damping * Eigen::MatrixXd::Identity(6, 6);
      const Eigen::VectorXd dx = jacobian.transpose() * jjt.ldlt().solve(e);
      x = (x + dx).cwiseMax(0.0).cwiseMin(1.0);
      if (dx.norm() < 1e-9) break;  // stuck at a limit or a singularity
    }
    for (int j = 0; j < n; ++j) x[j] = moves_link[j] ? rng.uniform01() : seed[j];  // restart
  }
  result.message = reached_in_collision ? "the pose is reachable only in collision (" + collision + ")"
                                        : "no solution within " + std::to_string(req.time_budget) + " s";
  return result;
}

}  // namespace kautham
