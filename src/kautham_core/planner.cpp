#include "planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "error.h"
#include "motion_validator.h"

namespace kautham {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Factory = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);
template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

// Kautham's planner names. A planner is added here by one line.
const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> planners = {
      {"omplRRTConnect", make<og::RRTConnect>}, {"omplRRT", make<og::RRT>},          {"omplRRTStar", make<og::RRTstar>},
      {"omplPRM", make<og::PRM>},               {"omplLazyPRM", make<og::LazyPRM>},  {"omplKPIECE", make<og::KPIECE1>},
      {"omplBKPIECE", make<og::BKPIECE1>},      {"omplSBL", make<og::SBL>},          {"omplEST", make<og::EST>},
      {"omplProjEST", make<og::ProjEST>},       {"omplLazyRRT", make<og::LazyRRT>},  {"omplTRRT", make<og::TRRT>},
      {"omplBiTRRT", make<og::BiTRRT>},         {"omplpRRT", make<og::pRRT>},
  };
  return planners;
}

// Parameters that only steer Kautham's GUI.
bool is_gui_only(const std::string& name) {
  return name == "_Speed Factor" || name == "_Path Drawn (0/1)" || name == "_Cspace Drawn" || name == "_Cspace Drawn (0/1)";
}

double as_number(const std::string& name, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end || !std::isfinite(v)) throw Error("planner parameter '" + name + "': expected a number, got '" + value + "'");
  return v;
}

// "Goal Bias" -> "goal_bias": Kautham's parameter names to OMPL's.
std::string ompl_name(const std::string& kautham) {
  std::string n;
  for (char c : kautham) n += c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

}  // namespace

struct MotionPlanner::Impl {
  std::unique_ptr<og::SimpleSetup> setup;
  int dimension = 0;
};

MotionPlanner::MotionPlanner(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  set_planner(scene.spec().planner);
  for (const auto& [name, value] : scene.spec().planner_parameters) set_parameter(name, value);
}

MotionPlanner::~MotionPlanner() = default;

std::vector<std::string> MotionPlanner::known_planners() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

void MotionPlanner::set_planner(const std::string& name) {
  if (!registry().count(name)) {
    std::string known;
    for (const std::string& n : known_planners()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown planner '" + name + "' (known: " + known + ")");
  }
  planner_name_ = name;
  reset();
}

void MotionPlanner::set_parameter(const std::string& name, const std::string& value) {
  if (is_gui_only(name)) return;
  if (name == "_Max Planning Time") {
    const double t = as_number(name, value);
    if (!(t > 0)) throw Error("planner parameter '_Max Planning Time' must be positive, got " + value);
    max_time_ = t;
  } else if (name == "_Simplify Solution") {
    const double s = as_number(name, value);
    if (s != 0 && s != 1 && s != 2) throw Error("planner parameter '_Simplify Solution' must be 0, 1 or 2, got " + value);
    simplify_ = static_cast<int>(s);
  } else if (name == "_Incremental (0/1)") {
    const double s = as_number(name, value);
    if (s != 0 && s != 1) throw Error("planner parameter '_Incremental (0/1)' must be 0 or 1, got " + value);
    incremental_ = s == 1;
  } else {
    as_number(name, value);
    parameters_[name] = value;  // applied to the OMPL planner that has it; others ignore it
  }
  reset();
}

void MotionPlanner::reset() { impl_->setup.reset(); }

PlanOutcome MotionPlanner::solve(const std::vector<double>& init, const std::vector<double>& goal) {
  PlanOutcome out;
  const int n = scene_.num_controls();
  for (const auto& [query, what] : {std::pair{&init, "init"}, std::pair{&goal, "goal"}}) {
    if (static_cast<int>(query->size()) != n) {
      out.message = std::string(what) + " has " + std::to_string(query->size()) + " controls, the control set has " + std::to_string(n);
      return out;
    }
    for (size_t i = 0; i < query->size(); ++i)
      if (!((*query)[i] >= 0 && (*query)[i] <= 1)) {
        out.message = std::string(what) + " control " + std::to_string(i) + " (" + scene_.controls().names()[i] + ") is " +
                      std::to_string((*query)[i]) + ", outside [0, 1]";
        return out;
      }
    const CollisionReport c = scene_.check(query->data());
    if (!c.free) {
      out.message = std::string(what) + " configuration is in collision: " + c.describe();
      return out;
    }
  }
  if (!impl_->setup || impl_->dimension != n || !incremental_) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    space->setBounds(0.0, 1.0);
    impl_->setup = std::make_unique<og::SimpleSetup>(space);
    impl_->dimension = n;
    const ob::SpaceInformationPtr& si = impl_->setup->getSpaceInformation();
    const Scene* scene = &scene_;
    impl_->setup->setStateValidityChecker([scene](const ob::State* s) {
      return scene->check(s->as<ob::RealVectorStateSpace::StateType>()->values).free;
    });
    si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, scene_, resolution_));
    ob::PlannerPtr planner = registry().at(planner_name_)(si);
    if (planner->params().hasParam("range")) planner->params().setParam("range", "0.05");
    for (const auto& [name, value] : parameters_)
      if (planner->params().hasParam(ompl_name(name))) planner->params().setParam(ompl_name(name), value);
    impl_->setup->setPlanner(planner);
  } else {
    impl_->setup->getPlanner()->clearQuery();
    impl_->setup->getProblemDefinition()->clearSolutionPaths();
  }
  og::SimpleSetup& ss = *impl_->setup;
  ob::ScopedState<> start(ss.getStateSpace()), target(ss.getStateSpace());
  for (int i = 0; i < n; ++i) { start[i] = init[i]; target[i] = goal[i]; }
  ss.setStartAndGoalStates(start, target, 1e-9);
  const ob::PlannerStatus status = ss.solve(max_time_);
  out.planning_time = ss.getLastPlanComputationTime();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.message = status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION
                      ? "no path found within _Max Planning Time = " + std::to_string(max_time_) + " s (" + planner_name_ + ")"
                      : std::string("planner failed: ") + status.asString();
    return out;
  }
  og::PathGeometric& path = ss.getSolutionPath();
  if (simplify_ >= 1) {  // one pass of each: simplifyMax repeats until nothing changes, at many times the cost
    og::PathSimplifier simplifier(ss.getSpaceInformation());
    simplifier.reduceVertices(path);
    simplifier.shortcutPath(path);
    if (simplify_ == 2) simplifier.smoothBSpline(path);
  }
  out.solved = true;
  out.path_length = path.length();
  // Densified so that no robot point moves more than the resolution between consecutive states.
  for (size_t k = 0; k < path.getStateCount(); ++k) {
    const double* v = path.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    if (k > 0) {
      const std::vector<double> from = out.controls.back();
      const int steps = intervals_between(scene_, from.data(), v, resolution_);
      for (int s = 1; s < steps; ++s) {
        std::vector<double> between(n);
        for (int i = 0; i < n; ++i) between[i] = from[i] + (v[i] - from[i]) * s / steps;
        out.controls.push_back(std::move(between));
      }
    }
    out.controls.emplace_back(v, v + n);
  }
  out.message = "path of " + std::to_string(out.controls.size()) + " states found in " + std::to_string(out.planning_time) + " s";
  return out;
}

}  // namespace kautham
