// The state a planning server keeps between requests: the open problem, its planner, the query,
// the last solution and the robots' current configuration. Every failure throws kautham::Error
// with the reason; the session stays usable.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ik.h"
#include "planner.h"
#include "scene.h"

namespace kautham {

class Session {
 public:
  void open(const std::string& problem, const std::vector<std::string>& dirs);
  void close();
  bool is_open() const { return scene_ != nullptr; }
  Scene& scene() const;
  MotionPlanner& planner() const;

  // Query: lengths, values in [0, 1] and collisions are checked; a colliding end is refused.
  void set_query(const std::vector<double>& init, const std::vector<double>& goal);
  void set_init(const std::vector<double>& init);
  void set_goal(const std::vector<double>& goal);
  // Plans the query unless it is already solved; throws why no path was found.
  const PlanOutcome& solve();
  std::vector<std::vector<double>> path_rows();
  double last_planning_time() const { return last_planning_time_; }

  // Switches the robots' control set; the query is reset (given, or cleared).
  void set_controls(const std::string& file, const std::vector<double>* init, const std::vector<double>* goal);
  // controls, or a whole configuration row (as GetPath gives them): told apart by their length.
  CollisionReport check(const std::vector<double>& controls_or_row);
  // Moves the robots (and what they carry) to the controls, or to a whole configuration row;
  // returns their states.
  std::vector<RobotState> set_robots_config(const std::vector<double>& controls_or_row);
  const std::vector<RobotState>& robot_states() const { return current_states_; }
  void attach(int robot, int link, const std::string& obstacle);
  void detach(const std::string& obstacle);
  int obstacle(const std::string& name) const;  // throws for an unknown name, listing the known ones
  IKResult find_ik(int robot, const Eigen::Isometry3d& target, const std::vector<double>& seed, double time_budget, const std::string& link);

  void check_controls(const std::vector<double>& controls, const std::string& what) const;

 private:
  void invalidate() { solved_ = false; }
  std::vector<double> free_end(const std::vector<double>& controls, const std::string& what);
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<MotionPlanner> planner_;
  std::vector<double> init_, goal_, current_;
  std::vector<RobotState> current_states_;
  PlanOutcome solution_;
  bool solved_ = false;
  double last_planning_time_ = 0;
};

}  // namespace kautham
