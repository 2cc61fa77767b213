// Sampling-based motion planning with OMPL in the scene's control space ([0,1]^n), planners chosen
// by their Kautham name. Validity: Scene::check (const: parallel planners are safe). Motions:
// SweptMotionValidator (conservative advancement), or Kautham's discrete check for comparison.
#pragma once
#include <map>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scene.h"

namespace ompl {
namespace base {
class Planner;
class SpaceInformation;
}  // namespace base
namespace geometric {
class SimpleSetup;
}  // namespace geometric
}  // namespace ompl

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
  // The motion resolution as a fraction of the scene's extent (Scene::extent, in the scene's units):
  // 1 cm in the TIAGo kitchen (16.5 m), 0.5 units in a free-flyer scene 300 units across. Paths are
  // densified so that no robot point moves more than this between two states; the contact step of
  // the motion check is a fraction of it (motion_validator.h).
  static constexpr double kResolutionOfExtent = 1.0 / 1650;

  // How motions are checked: SweptMotionValidator (the default), or as Kautham does: OMPL's
  // DiscreteMotionValidator, states Range / 5 apart in control space, each checked exactly (what
  // bench/run_motion.py compares with). It can jump an obstacle thinner than that step.
  enum class MotionCheck { Swept, KauthamDiscrete };

  explicit MotionPlanner(const Scene& scene);
  ~MotionPlanner();

  // Kautham names (omplRRTConnect, ...): throws kautham::Error listing the supported ones.
  void set_planner(const std::string& name);
  const std::string& planner() const { return planner_name_; }
  // _Max Planning Time, _Simplify Solution (0/1/2), _Incremental (0/1), Kautham's PRM Sampler, and
  // the numeric parameters of the chosen OMPL planner (Range, Goal Bias, ...); GUI-only ones
  // (_Speed Factor, _Path Drawn, ...) are ignored. Throws kautham::Error for a value that is not a
  // number or out of range, and, when strict, for a name the planner does not have (else a warning).
  void set_parameter(const std::string& name, const std::string& value, bool strict = true);
  // A problem file's <Planner>: the planner, then each parameter given, the others at their defaults.
  void set_planner(const std::string& name, const std::map<std::string, std::string>& parameters, bool strict);
  // What was accepted but differs from Kautham (a planner run as another, a parameter ignored).
  std::vector<std::string> take_warnings();
  void set_motion_check(MotionCheck check);
  double resolution() const { return resolution_; }
  // _Max Planning Time, in seconds: planning and simplification together stay within it.
  double max_time() const { return max_time_; }
  static std::vector<std::string> known_planners();

  // Plans between two control vectors. Errors in the query (wrong length, out of [0,1], colliding
  // ends) come back as messages, not exceptions. `stopped`, when given, is asked as the time left
  // is (OMPL asks it at every iteration): true ends the plan there, as a time-out would (a cancel).
  PlanOutcome solve(const std::vector<double>& init, const std::vector<double>& goal, const std::function<bool()>& stopped = {});
  // The control space changed (a new control file): drop what an incremental planner kept.
  void reset();
  // How many instances of the planner search side by side: set_instances' (one a core by default)
  // when it stops at its first solution and runs on one core (RRT-Connect, RRT, KPIECE, ...), with
  // our motion check; else 1 (RRT*, PRM, pRRT, and the Kautham baseline).
  unsigned instances() const;
  // For every planner of the process, as the seed is: 0 one a core, 1 alone (the first solution
  // found does not depend on timing, so seeded runs repeat), n that many, up to kMostInstances
  // (an Error otherwise, the process's setting unchanged).
  static constexpr long kMostInstances = 256;
  static void set_instances(long n);
  // Vertices and edges of the planner's graph after the last solve (0 before one: of the first instance).
  std::pair<unsigned, unsigned> graph_size() const;

  // For OMPL's Benchmark (kautham_console -b): a SimpleSetup of the scene with this planner, its
  // parameters and sampler, every motion checked by the motion check (no screening, no
  // simplification); and this planner configured on another setup's space.
  std::unique_ptr<ompl::geometric::SimpleSetup> benchmark_setup() const;
  std::shared_ptr<ompl::base::Planner> configured_planner(const std::shared_ptr<ompl::base::SpaceInformation>& si) const;

 private:
  std::unique_ptr<ompl::geometric::SimpleSetup> new_setup() const;
  struct Impl;
  const Scene& scene_;
  std::string planner_name_ = "omplRRTConnect";
  std::map<std::string, std::string> parameters_;
  double max_time_ = 10;  // the defaults are set_planner(name, parameters)'s too
  int simplify_ = 2;  // Kautham's default: shorten and smooth
  bool incremental_ = false;
  bool gaussian_sampler_ = false;
  MotionCheck motion_check_ = MotionCheck::Swept;
  std::vector<std::string> warnings_;
  double resolution_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kautham
