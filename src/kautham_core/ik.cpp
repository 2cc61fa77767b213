#include "ik.h"

#include <algorithm>
#include <chrono>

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
