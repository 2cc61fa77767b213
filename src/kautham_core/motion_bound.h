// Bounds on how far any point of a robot, or of what it carries, moves on the straight segment
// between two control vectors: per link (what the motion check advances by) and for the whole
// robot (what paths are densified by).
#pragma once
#include <vector>

#include "collision_world.h"
#include "parametrisation.h"

namespace kautham {

class MotionBound {
 public:
  // Again whenever geometry a robot carries or the robots themselves change.
  void update(const CollisionWorld& world);
  // Per robot, per link: a bound on how far any point of the link's geometry (and what it carries)
  // moves from `from` to `to`: the base's translation (its length), its rotation times the point's distance from
  // the root, and over the joints above the link |dq| times the point's distance from the joint
  // (prismatic: |dq|). Along each world axis the same, except that a base turning about its Home z
  // only (X1 = 0) moves its points across that axis. Clamping of parameters only slows them, so a
  // part of the segment moves at most its fraction of this.
  void link_displacements(const Parametrisation& parametrisation, const double* from, const double* to,
                          std::vector<std::vector<Displacement>>& out) const;
  // The largest of the links' bounds.
  double max_displacement(const Parametrisation& parametrisation, const double* from, const double* to) const;
  // Bound of the distance from the robot's root to any of its points (or what it carries).
  double reach(int robot) const { return reach_[robot]; }

 private:
  struct Lever {
    int joint;        // index into RobotDofs::joints
    double distance;  // from the joint to the farthest point of the link
  };
  struct LinkLevers {
    double from_root = 0;       // from the root link's frame to the farthest point of the link
    std::vector<Lever> joints;  // every moving joint between the root and the link
  };
  std::vector<std::vector<LinkLevers>> levers_;  // per robot, per link
  std::vector<double> reach_;                    // per robot
};

}  // namespace kautham
