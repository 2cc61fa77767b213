// The world of an open problem: robots and obstacles with their geometry in FCL, the active
// control set, attachments, and collision checking of configurations given as controls.
#pragma once
#include <fcl/fcl.h>

#include <memory>
#include <string>
#include <vector>

#include "controls.h"
#include "geometry.h"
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

// A shape where it is now, for pictures.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d pose;
  std::string owner;   // robot or obstacle name
  bool robot = false;
  bool attached = false;
};

struct CollisionReport {
  bool free = true;
  int robot = -1;
  std::string robot_part;   // "robot/link" or the attached obstacle's name
  std::string other;        // obstacle name, or "robot/link" for self- and robot-robot collision
  std::string describe() const;
};

class Scene {
 public:
  explicit Scene(ProblemSpec spec);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const ProblemSpec& spec() const { return spec_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotModel& robot(int i) const { return robots_[i].model; }
  const std::string& robot_name(int i) const { return robots_[i].name; }
  int num_obstacles() const { return static_cast<int>(obstacles_.size()); }
  const std::string& obstacle_name(int i) const { return obstacles_[i].name; }
  int obstacle_index(const std::string& name) const;  // -1 when absent

  // DOF parameters of all robots: per robot X Y Z X1 X2 X3, then one per non-root link.
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  const ControlSet& controls() const { return controls_; }
  int num_controls() const { return controls_.size(); }
  void set_controls_file(const std::string& path);  // the file is read first: on error nothing changes

  void states_from_controls(const double* controls, std::vector<RobotState>& states) const;
  void states_from_parameters(const Eigen::VectorXd& parameters, std::vector<RobotState>& states) const;
  Eigen::VectorXd parameters_from_states(const std::vector<RobotState>& states) const;  // inverse, for IK
  // One GetPath row: per robot x y z qx qy qz qw, then every joint value; and their names.
  std::vector<double> row(const std::vector<RobotState>& states) const;
  std::vector<std::string> row_names() const;
  // Link poses of robot r in the states (forward kinematics).
  void link_poses(const RobotState& state, int r, std::vector<Eigen::Isometry3d>& poses) const;

  // Places the robots at the controls (attached obstacles follow) and checks every collision.
  // padded: with the robots and what they carry grown by padding() on every side (primitives only),
  // which the planner uses between the states it checks exactly.
  CollisionReport check(const double* controls, bool padded = false);
  // The same for configurations given directly (from GetPath rows, say).
  CollisionReport check_states(const std::vector<RobotState>& states, bool padded = false);
  // A GetPath row back into robot states; throws when its length is not row_names().size().
  std::vector<RobotState> states_from_row(const std::vector<double>& row) const;
  void set_padding(double metres);
  double padding() const { return padding_; }
  long checks_done() const { return checks_; }
  // Upper bound of the distance any point of any robot (or what it carries) travels on the
  // straight segment between two control vectors.
  double max_displacement(const double* from, const double* to) const;

  // Loads an obstacle URDF (searched like the problem's files) at a pose; returns its index.
  int add_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose);
  void remove_obstacle(int obstacle);
  void set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose);
  const Eigen::Isometry3d& obstacle_pose(int obstacle) const { return obstacles_[obstacle].pose; }
  void set_robot_home(int robot, const Eigen::Isometry3d& home);
  const Eigen::Isometry3d& robot_home(int robot) const { return robots_[robot].home; }
  // Attaches at the robots' last checked configuration; the obstacle keeps its relative pose.
  void attach(int robot, int link, int obstacle);
  void detach(int obstacle);
  bool is_attached(int obstacle) const { return obstacles_[obstacle].attached_robot >= 0; }
  size_t meshes_loaded() const { return geometry_.meshes_loaded(); }
  // Every shape of the robots (at the last checked configuration) and of the obstacles: the
  // visual geometry of robot links that have one, the collision geometry otherwise.
  std::vector<PlacedShape> placed_shapes() const;

 private:
  struct Part {
    std::unique_ptr<fcl::CollisionObjectd> object;
    std::unique_ptr<fcl::CollisionObjectd> padded;  // grown by padding_
    Eigen::Isometry3d offset;  // in the link frame (robot parts) or obstacle frame
    int link;
  };
  struct RobotEntry {
    std::string name;
    RobotModel model;
    Eigen::Isometry3d home;
    Limit limits[3];
    std::vector<Part> parts;
    std::vector<double> reach;  // per link: bound of the distance from its joint to its subtree's points
    int first_parameter = 0;
    std::vector<Eigen::Isometry3d> poses;  // link poses at the last check
  };
  struct ObstacleEntry {
    std::string name;
    RobotModel model;
    Eigen::Isometry3d pose;
    bool enabled = true;
    std::vector<Part> parts;
    double radius = 0;          // of all its geometry around its frame
    int attached_robot = -1, attached_link = -1;
    Eigen::Isometry3d attach_offset = Eigen::Isometry3d::Identity();  // obstacle frame in the link frame
    std::vector<int> ignored_links;  // robot links it is not checked against while attached
  };

  ObstacleEntry load_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose);
  void build_parts(const RobotModel& model, std::vector<Part>& parts);
  void build_padded(const RobotModel& model, std::vector<Part>& parts);
  void place_obstacle(ObstacleEntry& o);
  void compute_reach(int robot);
  void refresh_manager();
  std::vector<std::pair<int, int>> self_pairs(int robot) const;

  ProblemSpec spec_;
  GeometryCache geometry_;
  std::vector<RobotEntry> robots_;
  std::vector<ObstacleEntry> obstacles_;
  std::vector<std::string> parameter_names_;
  Eigen::VectorXd default_offsets_;
  ControlSet controls_;
  std::vector<std::vector<std::pair<int, int>>> self_pairs_;  // per robot: part index pairs
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
  long checks_ = 0;
  double padding_ = 0.005;
};

}  // namespace kautham
