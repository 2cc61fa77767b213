#include "motion_bound.h"

#include <algorithm>
#include <cmath>

namespace kautham {

void MotionBound::update(const CollisionWorld& world) {
  levers_.assign(world.num_robots(), {});
  reach_.assign(world.num_robots(), 0.0);
  for (int robot = 0; robot < world.num_robots(); ++robot) {
    const RobotModel& m = world.robot(robot);
    const std::vector<double> radius = world.link_radii(robot);
    // Length of the chain from a link's frame to its parent's, whatever the joint values.
    auto step = [&](int l) {
      const Link& k = m.links[l];
      return k.joint_origin.translation().norm() + (k.type == JointType::Prismatic ? std::max(std::abs(k.lower), std::abs(k.upper)) : 0.0);
    };
    std::vector<LinkLevers>& levers = levers_[robot];
    levers.assign(m.links.size(), {});
    for (int l = 0; l < static_cast<int>(m.links.size()); ++l) {
      double chain = 0;  // from the frame of the link visited to link l's frame
      for (int a = l; a >= 0; a = m.links[a].parent) {
        if (m.links[a].parent < 0) levers[l].from_root = chain + radius[l];
        else if (m.links[a].type != JointType::Fixed) levers[l].joints.push_back({a - 1, chain + radius[l]});
        chain += step(a);
      }
      reach_[robot] = std::max(reach_[robot], levers[l].from_root);
    }
  }
}

void MotionBound::link_displacements(const Parametrisation& parametrisation, const double* from, const double* to,
                                     std::vector<std::vector<Displacement>>& out) const {
  const int n = parametrisation.num_controls();
  const ControlSet& controls = parametrisation.controls();
  const Eigen::VectorXd dc = Eigen::Map<const Eigen::VectorXd>(to, n) - Eigen::Map<const Eigen::VectorXd>(from, n);
  const Eigen::VectorXd dp = (controls.matrix() * dc).cwiseAbs();
  const Eigen::VectorXd p_from = controls.parameters(from), p_to = controls.parameters(to);
  out.resize(parametrisation.num_robots());
  for (int robot = 0; robot < parametrisation.num_robots(); ++robot) {
    const RobotDofs& r = parametrisation.robot(robot);
    const int k = r.first_parameter;
    const Eigen::Matrix3d home = r.home.linear();
    const Eigen::Vector3d shift = dp.segment<3>(k).cwiseProduct((r.base_max - r.base_min).cwiseAbs());
    const double translation = shift.norm();  // the root moves on a straight line (clamping only shortens it)
    const Eigen::Vector3d translation_along = home.cwiseAbs() * shift;
    // Exact for a yaw-only base (X1 = 0: yaw = 2 pi X3); a bound of the same form otherwise.
    const double rotation = 2 * M_PI * (dp[k + 3] + dp[k + 4] + dp[k + 5]);
    Eigen::Vector3d across = Eigen::Vector3d::Ones();  // how much of a turn's motion can go along each axis
    if (p_from[k + 3] == 0 && p_to[k + 3] == 0) {
      const Eigen::Vector3d axis = home.col(2);
      for (int e = 0; e < 3; ++e) across[e] = std::sqrt(std::max(0.0, 1 - axis[e] * axis[e]));
    }
    const std::vector<LinkLevers>& levers = levers_[robot];
    out[robot].resize(levers.size());
    for (size_t l = 0; l < levers.size(); ++l) {
      const double turn = rotation * levers[l].from_root;
      Displacement& d = out[robot][l];
      d.by_joints.assign(1, 0.0);
      for (const Lever& lever : levers[l].joints) {
        const double dq = parametrisation.joint_change_bound(robot, lever.joint, dp);
        d.by_joints.push_back(d.by_joints.back() + (r.joints[lever.joint].type == JointType::Prismatic ? dq : dq * lever.distance));
      }
      const double joints = d.by_joints.back();
      d.length = translation + turn + joints;
      d.along_axes = translation_along + turn * across + Eigen::Vector3d::Constant(joints);
    }
  }
}

double MotionBound::max_displacement(const Parametrisation& parametrisation, const double* from, const double* to) const {
  thread_local std::vector<std::vector<Displacement>> moves;
  link_displacements(parametrisation, from, to, moves);
  double worst = 0;
  for (const std::vector<Displacement>& robot : moves)
    for (const Displacement& d : robot) worst = std::max(worst, d.length);
  return worst;
}

}  // namespace kautham
