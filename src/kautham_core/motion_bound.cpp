#include "motion_bound.h"

#include <algorithm>
#include <cmath>

namespace kautham {

void MotionBound::update(const CollisionWorld& world) {
  reach_.assign(world.num_robots(), {});
  for (int robot = 0; robot < world.num_robots(); ++robot) {
    const RobotModel& m = world.robot(robot);
    const std::vector<double> radius = world.link_radii(robot);
    // Length of the chain from a link's frame to its parent's, whatever the joint values.
    auto step = [&](int l) {
      const Link& k = m.links[l];
      return k.joint_origin.translation().norm() + (k.type == JointType::Prismatic ? std::max(std::abs(k.lower), std::abs(k.upper)) : 0.0);
    };
    std::vector<double>& reach = reach_[robot];
    reach.assign(m.links.size(), 0.0);
    for (int b = 0; b < static_cast<int>(m.links.size()); ++b) {
      double chain = 0;
      for (int a = b; a >= 0; a = m.links[a].parent) {
        reach[a] = std::max(reach[a], chain + radius[b]);
        chain += step(a);
      }
    }
  }
}

double MotionBound::max_displacement(const Parametrisation& parametrisation, const double* from, const double* to) const {
  const int n = parametrisation.num_controls();
  const Eigen::VectorXd dc = Eigen::Map<const Eigen::VectorXd>(to, n) - Eigen::Map<const Eigen::VectorXd>(from, n);
  const Eigen::VectorXd dp = (parametrisation.controls().matrix() * dc).cwiseAbs();  // clamping only shortens motions
  double worst = 0;
  for (int robot = 0; robot < parametrisation.num_robots(); ++robot) {
    const RobotDofs& r = parametrisation.robot(robot);
    const std::vector<double>& reach = reach_[robot];
    const int k = r.first_parameter;
    const double translation = dp.segment<3>(k).dot((r.base_max - r.base_min).cwiseAbs());
    // Exact for a yaw-only base (X1 = 0: yaw = 2 pi X3); a bound of the same form otherwise.
    const double rotation = 2 * M_PI * (dp[k + 3] + dp[k + 4] + dp[k + 5]);
    double d = translation + rotation * reach[0];
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const RobotDofs::Joint& joint = r.joints[j];
      const double dq = dp[k + Parametrisation::kBaseParameters + j] * (joint.upper - joint.lower);
      if (joint.type == JointType::Revolute) d += dq * reach[j + 1];
      else if (joint.type == JointType::Prismatic) d += dq;
    }
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace kautham
