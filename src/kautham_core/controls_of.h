// Joint values (and a base pose) to the controls of a control set: what a TAMP configuration's
// <Regioncontrols>, <Graspconf> and <Conf>, and a problem's <Init> and <Goal>, hold. The
// parametrisation's least-squares inverse (Parametrisation::controls_for), checked by going
// forward again (Parametrisation::states), so what the controls cannot give is said.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "parametrisation.h"
#include "problem.h"

namespace kautham {

struct BasePose {  // a robot's root in the world: x, y, and yaw about z, at its Home's height
  double x = 0, y = 0, yaw = 0;
  int robot = 0;
};

struct ControlsOf {
  std::vector<double> controls;  // one per control of the set in use, in [0, 1]
  // What those controls do not give as asked, one line each: a value outside a joint's limits,
  // joints one control couples given different values, a mimic follower given a value other than
  // its leader's gives it, a base pose outside what the Limits and controls reach.
  std::vector<std::string> differences;
};

// The controls of dofs' control set for the joints (URDF joint names, ROBOT/JOINT where several
// robots have one; radians, metres) and the base. Without `around`, every joint a control moves
// must be given but mimic followers (they move with their leader: one given is checked), and a
// moved base too; with it (the robots' current configuration, say), what is not given is taken
// from it. Throws kautham::Error for a joint unknown or that no control moves, a moved joint or
// base not given.
ControlsOf controls_of(const Parametrisation& dofs, const std::vector<std::pair<std::string, double>>& joints,
                       const std::optional<BasePose>& base, const std::vector<RobotState>* around = nullptr);

// Each robot's DOFs as a control file names them, with the link index (a configuration's
// <Link>), the joint and its limits (or "fixed"; a mimic follower's leader), one line each.
std::vector<std::string> dof_listing(const Parametrisation& dofs, const ProblemSpec& spec);

}  // namespace kautham
