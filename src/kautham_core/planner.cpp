#include "planner.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>
#include <vector>

#include "error.h"
#include "motion_validator.h"
#include "on_every_core.h"
#include "planner_registry.h"

namespace kautham {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string value_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A time limit longer than this (about 11 days) means no limit.
constexpr double kLongestTime = 1e6;

double as_number(const std::string& name, const std::string& value, bool infinity_allowed = false) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end || std::isnan(v) || (std::isinf(v) && !(infinity_allowed && v > 0))) throw Error("planner parameter '" + name + "': expected a number, got '" + value + "'");
  return v;
}

// An OMPL range suggestion "low:step:high", when the parameter has one.
bool suggested_range(const ob::ParamSet& params, const std::string& key, double& low, double& high) {
  double step = 0;
  return std::sscanf(params.getParams().at(key)->getRangeSuggestion().c_str(), "%lf:%lf:%lf", &low, &step, &high) == 3;
}

std::string parameter_names(const ob::ParamSet& params) {
  std::string names = "_Max Planning Time, _Simplify Solution, _Incremental (0/1)";
  for (const auto& [name, param] : params.getParams()) names += ", " + name;
  return names;
}

// The planners' searches side by side on the cores, each with its own random numbers: the first
// exact solution stops the others. The first planner searches alone for a millisecond first (a
// search that ends sooner, most arm motions in the kitchen, does not pay for starting the others),
// then goes on where it stopped (an OMPL planner keeps its graph between calls).
ob::PlannerStatus race(const std::vector<ob::PlannerPtr>& planners, const ob::PlannerTerminationCondition& ptc) {
  if (planners.size() == 1) return planners[0]->solve(ptc);
  const ob::PlannerStatus alone = planners[0]->solve(ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(0.001)));
  if (alone == ob::PlannerStatus::EXACT_SOLUTION || ptc.eval()) return alone;
  std::atomic<bool> solved{false};
  const ob::PlannerTerminationCondition until = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([&] { return solved.load(); }));
  std::vector<ob::PlannerStatus> status(planners.size());
  std::atomic<size_t> next{0};
  on_every_core(planners.size(), [&] {
    for (size_t k; (k = next++) < planners.size();)
      if ((status[k] = planners[k]->solve(until)) == ob::PlannerStatus::EXACT_SOLUTION) solved = true;
  });
  for (const ob::PlannerStatus& s : status)
    if (s == ob::PlannerStatus::EXACT_SOLUTION) return s;
  return status[0];
}

}  // namespace

struct MotionPlanner::Impl {
  std::unique_ptr<og::SimpleSetup> setup;
  ob::MotionValidatorPtr screen;   // Kautham's discrete check: what the planner explores with
  ob::MotionValidatorPtr certify;  // SweptMotionValidator: what every motion of an answer passes (none: the Kautham baseline)
  std::vector<ob::PlannerPtr> racers;  // more instances of the planner, racing it on the other cores
  int dimension = 0;
  ob::PlannerPtr probe;  // an instance of the chosen planner, for the names and ranges of its parameters
};

MotionPlanner::MotionPlanner(const Scene& scene)
    : scene_(scene), resolution_(scene.extent() > 0 ? scene.extent() * kResolutionOfExtent : 0.01), impl_(std::make_unique<Impl>()) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  set_planner(scene.spec().planner, scene.spec().planner_parameters, false);
}

void MotionPlanner::set_planner(const std::string& name, const std::map<std::string, std::string>& parameters, bool strict) {
  set_planner(name);
  parameters_.clear();
  max_time_ = 10;
  simplify_ = 2;
  incremental_ = gaussian_sampler_ = false;
  for (const auto& [parameter, value] : parameters) set_parameter(parameter, value, strict);
}

MotionPlanner::~MotionPlanner() = default;

std::vector<std::string> MotionPlanner::known_planners() { return supported_planners(); }

void MotionPlanner::set_planner(const std::string& name) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(std::max(1, scene_.num_controls()));
  space->setBounds(0.0, 1.0);
  impl_->probe = make_planner(name, std::make_shared<ob::SpaceInformation>(space));
  planner_name_ = name;
  if (const std::string difference = planner_difference(name); !difference.empty()) warnings_.push_back(name + " " + difference);
  reset();
}

void MotionPlanner::set_parameter(const std::string& name, const std::string& value, bool strict) {
  auto refuse = [&](const std::string& why) {
    if (strict) throw Error(why);
    warnings_.push_back(why + ": ignored");
  };
  if (is_gui_only_parameter(name)) return;
  const double v = as_number(name, value, name == "_Max Planning Time");
  if (name == "_Max Planning Time") {
    if (!(v > 0)) throw Error("planner parameter '_Max Planning Time' must be positive, got " + value);
    max_time_ = std::min(v, kLongestTime);  // beyond that, OMPL's clock would overflow: no limit
  } else if (name == "_Simplify Solution") {
    if (v != 0 && v != 1 && v != 2) throw Error("planner parameter '_Simplify Solution' must be 0, 1 or 2, got " + value);
    simplify_ = static_cast<int>(v);
  } else if (name == "_Incremental (0/1)") {
    if (v != 0 && v != 1) throw Error("planner parameter '_Incremental (0/1)' must be 0 or 1, got " + value);
    incremental_ = v == 1;
  } else if (name == "Sampler") {  // Kautham's PRM: 0 random, 1 Halton, 2 SDK, 3 gaussian
    if (v != 0 && v != 1 && v != 2 && v != 3) throw Error("planner parameter 'Sampler' must be 0 (random), 1 (Halton), 2 (SDK) or 3 (gaussian), got " + value);
    gaussian_sampler_ = v == 3;
    if (v == 1 || v == 2) warnings_.push_back("Sampler " + value + " (" + (v == 1 ? "Halton" : "SDK") + ") has no OMPL counterpart: states are sampled uniformly");
  } else if (is_kautham_only_parameter(name)) {
    warnings_.push_back("planner parameter '" + name + "' has no OMPL counterpart: ignored");
  } else {
    const std::string key = ompl_parameter(name);
    const ob::ParamSet& params = impl_->probe->params();
    if (!params.hasParam(key))
      return refuse("planner parameter '" + name + "' is not one of " + planner_name_ + "'s (" + parameter_names(params) + ")");
    double low = 0, high = 0;
    if (suggested_range(params, key, low, high) && !(v >= low && v <= high))
      throw Error("planner parameter '" + name + "' of " + planner_name_ + " must be in [" + value_text(low) + ", " + value_text(high) + "], got " + value);
    parameters_[name] = value;  // applied to the OMPL planner that has it
  }
  reset();
}

void MotionPlanner::set_motion_check(MotionCheck check) {
  motion_check_ = check;
  reset();
}

std::vector<std::string> MotionPlanner::take_warnings() { return std::exchange(warnings_, {}); }

void MotionPlanner::reset() { impl_->setup.reset(); }

namespace {
std::atomic<unsigned> instances_asked{0};
}  // namespace

void MotionPlanner::set_instances(long n) {
  if (n < 0 || n > kMostInstances)
    throw Error("instances: expected 0 (one a core) to " + std::to_string(kMostInstances) + ", got " + std::to_string(n));
  instances_asked = static_cast<unsigned>(n);
}

unsigned MotionPlanner::instances() const {
  const ob::PlannerSpecs& specs = impl_->probe->getSpecs();
  if (motion_check_ != MotionCheck::Swept || specs.optimizingPaths || specs.multithreaded) return 1;
  return instances_asked > 0 ? instances_asked.load() : std::max(1u, std::thread::hardware_concurrency());
}

std::pair<unsigned, unsigned> MotionPlanner::graph_size() const {
  if (!impl_->setup || !impl_->setup->getPlanner()) return {0, 0};
  ob::PlannerData data(impl_->setup->getSpaceInformation());
  impl_->setup->getPlanner()->getPlannerData(data);
  return {data.numVertices(), data.numEdges()};
}

std::unique_ptr<og::SimpleSetup> MotionPlanner::new_setup() const {
  const int n = scene_.num_controls();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(0.0, 1.0);
  auto setup = std::make_unique<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  const Scene* scene = &scene_;
  setup->setStateValidityChecker([scene](const ob::State* s) { return scene->check(s->as<ob::RealVectorStateSpace::StateType>()->values).free; });
  // Kautham's resolution: 5 states per Range step; OMPL's fraction is of the space's extent, sqrt(n).
  const auto range = parameters_.find("Range");
  const double step = (range == parameters_.end() ? 0.05 : std::stod(range->second)) / 5;
  si->setStateValidityCheckingResolution(std::min(1.0, step / std::sqrt(static_cast<double>(n))));
  if (gaussian_sampler_)
    si->setValidStateSamplerAllocator([](const ob::SpaceInformation* s) { return std::make_shared<ob::GaussianValidStateSampler>(s); });
  setup->setPlanner(configured_planner(si));
  return setup;
}

ob::PlannerPtr MotionPlanner::configured_planner(const ob::SpaceInformationPtr& si) const {
  ob::PlannerPtr planner = make_planner(planner_name_, si);
  if (planner->params().hasParam("range")) planner->params().setParam("range", "0.05");  // Kautham's default
  for (const auto& [name, value] : parameters_)
    if (planner->params().hasParam(ompl_parameter(name))) planner->params().setParam(ompl_parameter(name), value);
  return planner;
}

std::unique_ptr<og::SimpleSetup> MotionPlanner::benchmark_setup() const {
  std::unique_ptr<og::SimpleSetup> setup = new_setup();
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  if (motion_check_ == MotionCheck::Swept) si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, scene_, resolution_));
  return setup;
}

PlanOutcome MotionPlanner::solve(const std::vector<double>& init, const std::vector<double>& goal, const std::function<bool()>& stopped) {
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
    impl_->setup = new_setup();
    impl_->dimension = n;
    const ob::SpaceInformationPtr& si = impl_->setup->getSpaceInformation();
    impl_->screen = std::make_shared<ob::DiscreteMotionValidator>(si);
    impl_->certify = motion_check_ == MotionCheck::Swept ? std::make_shared<SweptMotionValidator>(si, scene_, resolution_, true) : nullptr;
    impl_->racers.clear();
    for (unsigned k = 1; k < instances(); ++k) impl_->racers.push_back(configured_planner(si));
  } else {
    impl_->setup->getPlanner()->clearQuery();
    for (const ob::PlannerPtr& racer : impl_->racers) racer->clearQuery();
    impl_->setup->getProblemDefinition()->clearSolutionPaths();
  }
  og::SimpleSetup& ss = *impl_->setup;
  ob::ScopedState<> start(ss.getStateSpace()), target(ss.getStateSpace());
  for (int i = 0; i < n; ++i) { start[i] = init[i]; target[i] = goal[i]; }
  ss.setStartAndGoalStates(start, target, 1e-9);
  const auto started = std::chrono::steady_clock::now();
  auto was_stopped = [&] { return stopped && stopped(); };
  auto seconds_left = [&] { return was_stopped() ? 0.0 : max_time_ - std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  auto within = [&](double seconds) {
    return ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(seconds), ob::PlannerTerminationCondition(was_stopped));
  };
  // Whether every motion of the path certifies within the time left (not: the time is up). The
  // motions are independent: they are certified on every core (the checks are thread-safe).
  auto certified = [&](const og::PathGeometric& p) {
    if (!impl_->certify) return true;
    std::atomic<size_t> next{1};
    std::atomic<bool> all{true};
    auto work = [&] {
      for (size_t k; all && (k = next++) < p.getStateCount();)
        if (seconds_left() <= 0 || !impl_->certify->checkMotion(p.getState(k - 1), p.getState(k))) all = false;
    };
    on_every_core(p.getStateCount(), work);
    return all.load();
  };
  // Kautham's _Simplify Solution: 1 B-spline smoothing only; 2 shortening, then smoothing (one pass
  // of each: OMPL's simplifyMax repeats until nothing changes, at many times the cost). A step
  // starts only while _Max Planning Time is not spent. The answer is certified as simplified; when
  // that does not certify, the planner's own path is.
  auto time_left = [&] { return seconds_left() > 0; };
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  auto simplify_and_certify = [&](og::PathGeometric& path) {
    if (simplify_ == 0) return certified(path);
    const og::PathGeometric answer = path;
    og::PathSimplifier simplifier(si);
    if (simplify_ == 2 && time_left()) simplifier.reduceVertices(path);
    if (simplify_ == 2 && time_left()) simplifier.shortcutPath(path);
    if (time_left()) simplifier.smoothBSpline(path, 2);  // two rounds: OMPL's five took the kitchen queries from 41 to 79 ms
    if (certified(path)) return true;
    path = answer;
    return certified(path);
  };
  // The planner and its racers, on the query of `ss`.
  auto search = [&](double seconds) {
    ss.setup();
    std::vector<ob::PlannerPtr> planners{ss.getPlanner()};
    for (const ob::PlannerPtr& racer : impl_->racers) {
      racer->setProblemDefinition(ss.getProblemDefinition());
      if (!racer->isSetup()) racer->setup();
      planners.push_back(racer);
    }
    return race(planners, within(seconds));
  };
  // The planner explores with Kautham's check, and its answer is certified motion by motion. An
  // answer that does not certify (a motion grazing or crossing what the discrete check missed) is
  // planned again from scratch, up to kScreenedAttempts times, then with the certified check, in
  // the time left.
  constexpr int kScreenedAttempts = 3;
  si->setMotionValidator(impl_->screen);
  ob::PlannerStatus status = search(max_time_);
  for (int attempt = 1; status == ob::PlannerStatus::EXACT_SOLUTION && !simplify_and_certify(ss.getSolutionPath()); ++attempt) {
    if (attempt == kScreenedAttempts) si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, scene_, resolution_));
    ss.getPlanner()->clear();
    for (const ob::PlannerPtr& racer : impl_->racers) racer->clear();
    ss.getProblemDefinition()->clearSolutionPaths();
    status = seconds_left() > 0 ? search(seconds_left()) : ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
  }
  out.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.message = was_stopped() ? "stopped (canceled) after " + std::to_string(out.planning_time) + " s, no path"
                  : status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION
                      ? "no path found within _Max Planning Time = " + std::to_string(max_time_) + " s (" + planner_name_ + ")"
                      : std::string("planner failed: ") + status.asString();
    return out;
  }
  const og::PathGeometric& path = ss.getSolutionPath();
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
