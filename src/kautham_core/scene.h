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

  // The first query that gives robot controls; nullptr when none does.
  const Query* robot_query() const;

  const ControlSet& controls() const { return parametrisation_.controls(); }
  int num_controls() const { return parametrisation_.num_controls(); }
  void states_from_controls(const double* controls, std::vector<RobotState>& states) const { parametrisation_.states(controls, states); }
  std::vector<RobotState> states_at(const std::vector<double>& controls) const;

  // Collisions of the robots at the controls (or states), what they carry included.
  CollisionReport check(const double* controls) const;
  CollisionReport check_states(const std::vector<RobotState>& states) const { return world_.check(states); }
  // The smallest distance between two things checked against each other, up to `cap` (0 or less: touching).
  double clearance(const double* controls, double cap) const;
  long checks_done() const { return world_.checks_done(); }
  double max_displacement(const double* from, const double* to) const { return bound_.max_displacement(parametrisation_, from, to); }
  void link_displacements(const double* from, const double* to, std::vector<std::vector<Displacement>>& out) const {
    bound_.link_displacements(parametrisation_, from, to, out);
  }
  // Diagonal of the box holding every place the robots can reach (their base's Limits grown by
  // their reach) and the obstacles that meet it: the scene's size, in its own units.
  double extent() const;

  std::vector<double> row(const std::vector<RobotState>& states) const { return rows_.row(states); }
  const std::vector<std::string>& row_names() const { return rows_.names(); }
  std::vector<RobotState> states_from_row(const std::vector<double>& row) const { return rows_.states(row); }
  std::vector<PlacedShape> placed_shapes(CollisionWorld::Drawn drawn = CollisionWorld::Drawn::Visual) const { return world_.placed_shapes(drawn); }

  // Changes.
  void set_controls(ControlSet controls) { parametrisation_.set_controls(std::move(controls)); }
  // Obstacle controls (<Controls obstacle=>): obstacles' DOFs as robots' are, from their Limits and Home.
  const Parametrisation& obstacle_parametrisation() const { return obstacle_dofs_; }
  const ControlSet& obstacle_controls() const { return obstacle_dofs_.controls(); }
  void set_obstacle_controls(ControlSet controls) { obstacle_dofs_.set_controls(std::move(controls)); }
  // Moves the obstacles whose base the obstacle control set names (not carried ones) to the values.
  void place_obstacles(const std::vector<double>& obstacle_controls);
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
  std::vector<ObstaclePlacement> obstacle_placements() const { return world_.placements(); }
  void restore_obstacles(const std::vector<ObstaclePlacement>& placements) { world_.restore(placements); }

 private:
  void resolve_queries();
  void attach_initial_obstacles();

  ProblemSpec spec_;
  Parametrisation parametrisation_;
  Parametrisation obstacle_dofs_;  // one entry per obstacle of the problem file
  CollisionWorld world_;
  MotionBound bound_;
  RowCodec rows_;
};

}  // namespace kautham
