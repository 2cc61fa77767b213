// Sampling-based motion planning with OMPL in the scene's control space ([0,1]^n), planners chosen
// by their Kautham name. Validity: Scene::check (const: parallel planners are safe). Motions:
// SweptMotionValidator, no point of a robot moving more than `resolution` metres between two checks.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene.h"

namespace kautham {

struct PlanOutcome {
  bool solved = false;
  std::string message;                       // why not, or a summary
  std::vector<std::vector<double>> controls;  // path states, no robot point moving more than the resolution between two
  double planning_time = 0;                  // seconds
  double path_length = 0;                    // in control space
};

class MotionPlanner {
 public:
  // Metres any robot point may move between two checked states: a body moving at most 1 cm per
  // check cannot pass unseen through an obstacle 1 cm thick.
  static constexpr double kDefaultResolution = 0.01;

  explicit MotionPlanner(const Scene& scene);
  ~MotionPlanner();

  // Kautham names (omplRRTConnect, ...): throws kautham::Error listing the known ones.
  void set_planner(const std::string& name);
  const std::string& planner() const { return planner_name_; }
  // _Max Planning Time, Range, _Simplify Solution (0/1/2), _Incremental (0/1), and the other numeric
  // parameters of the chosen planner; GUI-only ones (_Speed Factor, _Path Drawn, ...) are ignored.
  // Throws kautham::Error for a value that is not a number or out of range.
  void set_parameter(const std::string& name, const std::string& value);
  void set_resolution(double metres) { resolution_ = metres; }
  double resolution() const { return resolution_; }
  static std::vector<std::string> known_planners();

  // Plans between two control vectors. Errors in the query (wrong length, out of [0,1], colliding
  // ends) come back as messages, not exceptions.
  PlanOutcome solve(const std::vector<double>& init, const std::vector<double>& goal);
  // The control space changed (a new control file): drop what an incremental planner kept.
  void reset();

 private:
  struct Impl;
  const Scene& scene_;
  std::string planner_name_ = "omplRRTConnect";
  std::map<std::string, std::string> parameters_;
  double max_time_ = 10;
  int simplify_ = 1;
  bool incremental_ = false;
  double resolution_ = kDefaultResolution;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kautham
