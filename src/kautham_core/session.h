// One planning session, as a server keeps it between requests: the open problem (Scene), its
// planner, the query, the last solution and the robots' current configuration. Session is the only
// thing that changes them, and each change drops exactly the results that depend on it: a scene
// change drops the solution and the planner's incremental data, a planner change and a query change
// the solution. Every failure throws kautham::Error with the reason; the session stays usable.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ik.h"
#include "planner.h"
#include "scene.h"
#include "shapes.h"

namespace kautham {

class Session {
 public:
  // Seeds OMPL's random numbers, which are process-wide: every session of the process shares them.
  static void set_seed(unsigned long seed);

  void open(const std::string& problem, const std::vector<std::string>& dirs);
  void open(ProblemSpec problem);
  void close();
  bool is_open() const { return scene_ != nullptr; }
  const Scene& scene() const;             // throws when no problem is open
  // What the last requests accepted but read differently from Kautham, or ignored: for the log.
  std::vector<std::string> take_warnings();
  const MotionPlanner& planner() const;

  // Planner: by Kautham name; parameters as MotionPlanner::set_parameter.
  void set_planner(const std::string& name);
  void set_parameter(const std::string& name, const std::string& value);
  void set_planner(const PlannerSpec& planner);  // name, then every parameter
  std::pair<unsigned, unsigned> planner_graph_size() const { return planner().graph_size(); }
  void clear_planner_data();

  // Query (controls): lengths, values in [0, 1] and collisions are checked; a colliding end is refused.
  void set_query(const std::vector<double>& init, const std::vector<double>& goal);
  void set_init(const std::vector<double>& init);
  void set_goal(const std::vector<double>& goal);
  // Plans the query unless it is solved already in the scene as it is; throws why no path was found.
  // `stopped`: see MotionPlanner::solve (a cancel).
  const PlanOutcome& solve(const std::function<bool()>& stopped = {});
  std::vector<std::vector<double>> path_rows(const std::function<bool()>& stopped = {});
  double last_planning_time() const { return last_planning_time_; }

  // Control sets, read from a file (searched like the problem's) or from XML text, not yet in use.
  ControlSet robot_controls_file(const std::string& file) const;
  ControlSet robot_controls_text(const std::string& xml) const;
  ControlSet obstacle_controls_file(const std::string& file) const;
  ControlSet obstacle_controls_text(const std::string& xml) const;
  // Switches the robots' control set; the robots stay where they are; the query is reset (given, or cleared).
  void use_controls(const ControlSet& controls, const std::vector<double>* init, const std::vector<double>* goal);
  void use_default_controls(const std::vector<double>& init, const std::vector<double>& goal);
  // Switches the obstacles' control set and places them at the values (default: 0.5 each).
  void use_obstacle_controls(const ControlSet& controls, const std::vector<double>* values);
  void set_obstacle_controls(const std::vector<double>& values);

  // The scene.
  void set_obstacle_pose(const std::string& obstacle, const Eigen::Isometry3d& pose);
  Eigen::Isometry3d obstacle_pose(const std::string& obstacle) const;
  int add_obstacle(const std::string& urdf, double scale, const Eigen::Isometry3d& pose, const std::string& name = "");
  void remove_obstacle(const std::string& obstacle);
  void attach(int robot, int link, const std::string& obstacle);  // where the robots are now
  void detach(const std::string& obstacle);
  void set_robot_home(int robot, const Eigen::Isometry3d& home);

  // Checkpoints, for a client that backtracks: what the robots' control set, Homes, configuration
  // and query, the obstacle control set and every obstacle's pose and attachment are now. rollback
  // puts them all back (the checkpoint stays, to roll back to again); it is refused when obstacles
  // were added or removed since. Opening or closing a problem drops every checkpoint.
  int checkpoint();
  void rollback(int id);
  int num_checkpoints() const { return static_cast<int>(checkpoints_.size()); }

  // The robots: controls, or a whole configuration row (as GetPath gives them), told apart by length.
  std::vector<RobotState> set_robots_config(const std::vector<double>& controls_or_row);
  const std::vector<RobotState>& robot_states() const { return current_states_; }
  CollisionReport check(const std::vector<double>& controls_or_row) const;
  // Whether the straight motion between two control vectors is free, checked as the planner checks.
  bool connects(const std::vector<double>& from, const std::vector<double>& to) const;
  // World pose of a link at a configuration (controls or a row; empty: the current one).
  Eigen::Isometry3d link_pose(int robot, int link, const std::vector<double>& controls_or_row) const;
  // How far the gripper of a link (it and the links below it) is from an obstacle's extent at a
  // configuration (grasp.h): what a client checks before it attaches the obstacle to the link.
  double gripper_gap(int robot, int link, const std::string& obstacle, const std::vector<double>& controls_or_row) const;
  // The collision geometry of an obstacle (robot -1: `name` is the obstacle) or of a robot's link
  // and the links below it at a configuration (shapes.h): what grasps and placements are made from.
  ShapeSet shapes(long long robot, const std::string& name, const std::vector<double>& controls_or_row) const;
  // IK of a link (-1: the problem's IK link, see ik_link); the robots do not move.
  IKResult find_ik(int robot, int link, const Eigen::Isometry3d& target, const std::vector<double>& seed, double time_budget) const;
  // The link IK places when the caller names none: the problem's <InvKinematic> when it names a
  // link of the robot, else the tip of the robot's longest chain of moving joints.
  int ik_link(int robot) const;

  // Indices and names checked, with the reason when they are wrong.
  int obstacle(const std::string& name) const;
  int robot(long long index) const;
  int link(int robot, const std::string& name_or_index) const;
  int link(int robot, long long index) const;
  void check_controls(const std::vector<double>& controls, const std::string& what) const;
  void check_values(const std::vector<double>& values, const ControlSet& controls, const std::string& what) const;

 private:
  Scene& mutable_scene();
  void scene_changed();
  void move_robots(std::vector<double> controls);
  std::vector<Eigen::Isometry3d> link_poses(int robot, const std::vector<double>& controls_or_row) const;  // robot checked
  std::vector<RobotState> row_states(const std::vector<double>& row) const;  // checked against the limits
  std::vector<RobotState> states_of(const std::vector<double>& controls_or_row, const std::string& what) const;
  std::vector<double> free_end(const std::vector<double>& controls, const std::string& what) const;

  struct Checkpoint {
    ControlSet controls, obstacle_controls;
    std::vector<Eigen::Isometry3d> homes;
    std::vector<double> init, goal, current;
    std::vector<ObstaclePlacement> obstacles;
  };
  std::vector<Checkpoint> checkpoints_;  // the id is the index
  std::vector<std::string> warnings_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<MotionPlanner> planner_;
  std::vector<double> init_, goal_, current_;
  std::vector<RobotState> current_states_;
  PlanOutcome solution_;
  bool solved_ = false;
  double last_planning_time_ = 0;
};

}  // namespace kautham
