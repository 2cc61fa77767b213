// An open problem in its parts: the Kautham parametrisation of the robots (controls -> states),
// their collision world, the motion bound and the GetPath row layout. Queries are const and safe
// from several threads at once. Changes are the Session's, which drops what depends on them; they
// must not run while a query does.
#pragma once
#include <string>
#include <vector>

#include "collision_world.h"
#include "motion_bound.h"
#include "parametrisation.h"
#include "problem.h"
#include "row_codec.h"

namespace kautham {

class Scene {
 public:
  explicit Scene(ProblemSpec spec);  // loads every URDF and mesh; throws kautham::Error
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const ProblemSpec& spec() const { return spec_; }
  const Parametrisation& parametrisation() const { return parametrisation_; }
  const CollisionWorld& world() const { return world_; }
  const RowCodec& rows() const { return rows_; }

  int num_robots() const { return world_.num_robots(); }
  const RobotModel& robot(int r) const { return world_.robot(r); }
  const std::string& robot_name(int r) const { return world_.robot_name(r); }
  int num_obstacles() const { return world_.num_obstacles(); }
  const std::string& obstacle_name(int o) const { return world_.obstacle_name(o); }
  int obstacle_index(const std::string& name) const { return world_.obstacle_index(name); }
  Eigen::Isometry3d obstacle_pose(int o) const { return world_.obstacle_pose(o); }
  size_t meshes_loaded() const { return world_.meshes_loaded(); }

  const ControlSet& controls() const { return parametrisation_.controls(); }
  int num_controls() const { return parametrisation_.num_controls(); }
  void states_from_controls(const double* controls, std::vector<RobotState>& states) const { parametrisation_.states(controls, states); }
  std::vector<RobotState> states_at(const std::vector<double>& controls) const;

  // Collisions of the robots at the controls (or states). padding > 0 grows the robots and what
  // they carry by that much (primitives only): the motion validator's checks between exact ones.
  CollisionReport check(const double* controls, double padding = 0) const;
  CollisionReport check_states(const std::vector<RobotState>& states, double padding = 0) const { return world_.check(states, padding); }
  long checks_done() const { return world_.checks_done(); }
  double max_displacement(const double* from, const double* to) const { return bound_.max_displacement(parametrisation_, from, to); }

  std::vector<double> row(const std::vector<RobotState>& states) const { return rows_.row(states); }
  const std::vector<std::string>& row_names() const { return rows_.names(); }
  std::vector<RobotState> states_from_row(const std::vector<double>& row) const { return rows_.states(row); }
  std::vector<PlacedShape> placed_shapes() const { return world_.placed_shapes(); }

  // Changes.
  void set_controls(ControlSet controls) { parametrisation_.set_controls(std::move(controls)); }
  // Loads an obstacle URDF (searched like the problem's files) at a pose; returns its index.
  int add_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose);
  void remove_obstacle(int obstacle);
  void set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose) { world_.set_obstacle_pose(obstacle, pose); }
  void set_robot_home(int robot, const Eigen::Isometry3d& home) { parametrisation_.set_home(robot, home); }
  const Eigen::Isometry3d& robot_home(int robot) const { return parametrisation_.robot(robot).home; }
  // Where attachments are made and carried obstacles and pictures are placed.
  void set_configuration(const std::vector<RobotState>& states) { world_.set_configuration(states); }
  void attach(int robot, int link, int obstacle);
  void detach(int obstacle);

 private:
  void resolve_named_query();
  void attach_initial_obstacles();

  ProblemSpec spec_;
  Parametrisation parametrisation_;
  CollisionWorld world_;
  MotionBound bound_;
  RowCodec rows_;
};

}  // namespace kautham
