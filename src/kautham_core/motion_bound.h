// A bound on how far any point of any robot, or of what it carries, moves on the straight segment
// between two control vectors: what motions are cut by so that no obstacle is jumped over.
#pragma once
#include <vector>

#include "collision_world.h"
#include "parametrisation.h"

namespace kautham {

class MotionBound {
 public:
  // Again whenever geometry a robot carries or the robots themselves change.
  void update(const CollisionWorld& world);
  // The sum over joints of |dq| times the joint's reach, plus the base's translation and its
  // rotation times the robot's reach.
  double max_displacement(const Parametrisation& parametrisation, const double* from, const double* to) const;

 private:
  // Per robot, per link: bound of the distance from the link's joint to any point of its subtree.
  std::vector<std::vector<double>> reach_;
};

}  // namespace kautham
