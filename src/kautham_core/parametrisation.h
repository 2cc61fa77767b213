// Kautham's parametrisation of the robots: controls c in [0,1] -> normalised DOF parameters p in
// [0,1] (the active ControlSet) -> robot states (world pose of each root link, joint values), and
// back. The one place that gives controls their geometric meaning.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "controls.h"
#include "problem.h"
#include "robot_model.h"

namespace kautham {

struct RobotState {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();  // world pose of the root link
  // Its rotation as the controls give it: the sign of a quaternion is not in the matrix, and
  // Kautham's rows keep the one of the control mapping.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::vector<double> joints;                              // one per non-root link
};

// One robot's degrees of freedom: per robot X Y Z X1 X2 X3, then one per non-root link.
struct RobotDofs {
  struct Joint {
    JointType type = JointType::Fixed;
    double lower = 0, upper = 0;
    Mimic mimic;  // a follower's own DOF parameter is not used: it moves with its leader
    std::string name;  // the URDF joint's
  };
  std::string name;
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
  Limit limits[3];                  // X, Y, Z as the problem gives them: world-frame bounds
  // The Limits' corners in the Home frame: the base position in that frame is
  // base_min + p (base_max - base_min) per axis, and the root's world pose Home * (that, R(X1 X2 X3)).
  Eigen::Vector3d base_min = Eigen::Vector3d::Zero(), base_max = Eigen::Vector3d::Zero();
  std::vector<Joint> joints;        // per non-root link
  int first_parameter = 0;
};

class Parametrisation {
 public:
  static constexpr int kBaseParameters = 6;  // X Y Z X1 X2 X3

  void add_robot(const std::string& name, const Eigen::Isometry3d& home, const Limit limits[3], const RobotModel& model);
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotDofs& robot(int r) const { return robots_[r]; }
  void set_home(int r, const Eigen::Isometry3d& home);
  // The base moves only when the active control set names one of its DOFs X Y Z X1 X2 X3.
  bool base_moves(int r) const;

  // Every DOF parameter ("robot/X", ..., "robot/<child link>") and its offset when a file gives
  // none: Kautham's 0.5 for every one.
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  const Eigen::VectorXd& default_offsets() const;

  const ControlSet& controls() const { return controls_; }
  int num_controls() const { return controls_.size(); }
  void set_controls(ControlSet controls) { controls_ = std::move(controls); }
  ControlSet read_controls(const std::string& path) const;  // throws kautham::Error; changes nothing
  ControlSet parse_controls(const std::string& xml) const;
  ControlSet default_controls() const;                      // one per moving DOF (mimic joints follow their leaders)
  ControlSet no_controls() const;                           // nothing moves
  // What a control set says of mimic joints that their URDF <mimic> contradicts (a follower's DOF
  // moved otherwise than its leader's mimic would move it), one warning each; the mimic is used.
  std::vector<std::string> mimic_conflicts(const ControlSet& controls) const;

  void states(const double* controls, std::vector<RobotState>& states) const;
  void states_from_parameters(const Eigen::VectorXd& parameters, std::vector<RobotState>& states) const;
  // Every mimic joint's value from its leader's (states from controls have them already; a
  // configuration row given whole gets them here).
  void follow_mimics(std::vector<RobotState>& states) const;
  // A bound of how far joint j of robot r moves when the DOF parameters move by |dp|: a mimic moves
  // |multiplier| times as far as its leader.
  double joint_change_bound(int robot, int joint, const Eigen::VectorXd& dp) const;
  Eigen::VectorXd parameters(const std::vector<RobotState>& states) const;  // the inverse, clamped
  std::vector<double> controls_for(const std::vector<RobotState>& states) const;  // least squares, in [0,1]
  // Throws kautham::Error naming the first base coordinate outside its world-frame Limits or joint
  // outside its limits (states given directly, as GetPath rows, not through controls).
  void check_within_limits(const std::vector<RobotState>& states) const;

 private:
  void update_base_range(RobotDofs& r) const;
  std::vector<RobotDofs> robots_;
  std::vector<std::string> parameter_names_;
  mutable Eigen::VectorXd default_offsets_;  // made when asked for: adding 20,000 bodies copies it no time
  ControlSet controls_;
};

}  // namespace kautham
