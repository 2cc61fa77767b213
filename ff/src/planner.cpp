#include "ff/planner.h"

#include <chrono>
#include <cstdio>
#include <new>

#include "ff/limits.h"
#include "ff/pddl.h"
#include "ff/task.h"
#include "ff/validator.h"
#include "plan_improvement.h"
#include "search.h"

namespace ff {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string number_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}


// The weight of best-first search on g + w h. FF's weighted A* uses 5; with our lazy evaluation 10
// solved Freecell p19 (12 s, FF 30 s) where 5 timed out, and the five fallback-heavy domains as a
// whole: 156 of 157 solved against 155.
constexpr int kWeightedBestFirstWeight = 10;

PlanResult run(const std::string& domain, const std::string& domain_name, const std::string& problem,
               const std::string& problem_name, bool from_files, const PlanOptions& options) {
  PlanResult result;
  // One budget for reading, parsing and grounding; the search keeps its own estimate of its
  // states against the same number of MiB, and the deadline.
  Budget budget(options.time_limit, options.memory_limit_mb);
  const Deadline& deadline = budget.deadline();
  auto clock = std::chrono::steady_clock::now();
  bool grounding = false;
  auto stop = [&](PlanStatus status, const std::string& message) {
    result.status = status;
    result.message = message;
    (grounding ? result.ground_time : result.parse_time) = seconds_since(clock);
    return result;
  };
  pddl::Task lifted;
  GroundTask task;
  try {
    {
      const std::string domain_text = from_files ? pddl::read_file(domain, &budget) : domain;
      const std::string problem_text = from_files ? pddl::read_file(problem, &budget) : problem;
      lifted = pddl::parse(domain_text, domain_name, problem_text, problem_name, &budget);
    }
    if (!options.prefix.empty() || !options.facts.empty()) {
      std::vector<PrefixFact> facts;
      for (size_t i = 0; i < options.facts.size(); ++i)
        facts.push_back({pddl::parse_atom(options.facts[i].atom, "facts[" + std::to_string(i) + "]", lifted), options.facts[i].after_steps});
      apply_prefix(lifted, options.prefix, facts);
    }
    result.warnings = lifted.warnings;
    result.parse_time = seconds_since(clock);
    clock = std::chrono::steady_clock::now();
    grounding = true;
    task = ground(lifted, &budget, options.excluded_actions, options.allowed_actions);
    result.warnings.insert(result.warnings.end(), task.warnings.begin(), task.warnings.end());
  } catch (const Error& e) {
    return stop(PlanStatus::InputError, e.what());
  } catch (const LimitReached& e) {
    if (e.kind() == LimitReached::Kind::Time)
      return stop(PlanStatus::TimeLimit, "time limit of " + number_text(options.time_limit) + " s reached while " + e.stage());
    return stop(PlanStatus::MemoryLimit, "memory limit of " + number_text(options.memory_limit_mb) + " MiB reached while " + e.stage());
  }
  result.ground_time = seconds_since(clock);
  result.facts = task.facts.size();
  result.actions = task.actions.size();
  if (task.goal_status == GroundTask::GoalStatus::TriviallyTrue) {
    result.status = PlanStatus::Solved;
    result.message = "goal can be simplified to TRUE: the empty plan solves it";
    return result;
  }
  if (task.goal_status == GroundTask::GoalStatus::TriviallyFalse) {
    result.status = PlanStatus::Unsolvable;
    result.message = "goal can be simplified to FALSE: problem proven unsolvable";
    return result;
  }

  clock = std::chrono::steady_clock::now();
  RelaxedPlanHeuristic h(task);
  SearchResult found;
  found.status = SearchResult::Status::GaveUp;
  const SearchMode mode = options.mode;
  const bool hill_climbing = mode == SearchMode::EhcThenGreedy || mode == SearchMode::EhcThenWeighted || mode == SearchMode::EhcThenLazy;
  const bool lazy = mode == SearchMode::EhcThenLazy || mode == SearchMode::Lazy;
  const bool greedy = lazy || mode == SearchMode::EhcThenGreedy || mode == SearchMode::Greedy;
  if (hill_climbing) {
    result.search = "EHC";
    std::vector<std::vector<int>> agenda{task.goal};
    try {
      if (options.goal_agenda) agenda = goal_agenda(task, h, deadline);
      found = enforced_hill_climbing(task, h, agenda, deadline, options.progress);
    } catch (const LimitReached&) {
      found.status = SearchResult::Status::TimeLimit;
    }
    if (found.status == SearchResult::Status::GaveUp && options.progress)
      options.progress("enforced hill-climbing gave up (" + found.why_gave_up + "): best-first search from " +
                       (greedy ? "the states it reached" : "the initial state"));
  }
  if (found.status == SearchResult::Status::GaveUp) {
    BestFirstSettings settings;
    settings.heuristic_weight = greedy ? 0 : kWeightedBestFirstWeight;
    if (greedy) settings.start_plan = std::move(found.plan);
    settings.duplicates_at_expansion = lazy;
    result.search = "BFS";
    found = best_first(task, h, settings, deadline, budget.memory_limit_bytes(), options.progress);
  }
  result.search_time = seconds_since(clock);
  result.evaluated_states = h.evaluations();
  switch (found.status) {
    case SearchResult::Status::Solved:
      result.status = PlanStatus::Solved;
      for (int a : improve_plan(task, found.plan))
        if (task.actions[a].schema >= 0) result.plan.push_back(task.actions[a].name);
      // Re-simulated on the lifted task, independently of the grounding: a wrong plan is never given.
      if (const Validation v = validate_plan(lifted, result.plan); !v.valid) {
        result.status = PlanStatus::InternalError;
        result.message = "internal error: the plan found does not hold on the PDDL task (" + v.message + "); no plan is given";
        result.plan.clear();
        break;
      }
      result.message = "found legal plan of " + std::to_string(result.plan.size()) + " steps";
      break;
    case SearchResult::Status::TimeLimit:
      result.status = PlanStatus::TimeLimit;
      result.message = "time limit of " + number_text(options.time_limit) + " s reached while searching";
      break;
    case SearchResult::Status::MemoryLimit:
      result.status = PlanStatus::MemoryLimit;
      result.message = "memory limit of " + number_text(options.memory_limit_mb) + " MiB reached while searching";
      break;
    default:
      result.status = PlanStatus::Unsolvable;
      result.message = "best-first search space empty: problem proven unsolvable";
  }
  return result;
}


// An allocation that fails past the budget's estimates (the command also limits its address
// space) ends the call, not the process.
PlanResult run_guarded(const std::string& domain, const std::string& domain_name, const std::string& problem,
                       const std::string& problem_name, bool from_files, const PlanOptions& options) {
  try {
    return run(domain, domain_name, problem, problem_name, from_files, options);
  } catch (const std::bad_alloc&) {
    PlanResult result;
    result.status = PlanStatus::MemoryLimit;
    result.message = "out of memory";
    return result;
  }
}

}  // namespace

PlanResult plan_files(const std::string& domain_path, const std::string& problem_path, const PlanOptions& options) {
  return run_guarded(domain_path, domain_path, problem_path, problem_path, true, options);
}

PlanResult plan_text(const std::string& domain_text, const std::string& problem_text, const PlanOptions& options,
                     const std::string& domain_name, const std::string& problem_name) {
  return run_guarded(domain_text, domain_name, problem_text, problem_name, false, options);
}

const std::vector<SearchName>& search_names() {
  // The default (first) solves most of the suite: of the 27 instances where hill-climbing gives
  // up, the greedy fallback is faster on 19 but loses Freecell p18 (docs/benchmarks.md).
  static const std::vector<SearchName> names = {
      {"ehc", SearchMode::EhcThenWeighted,
       "enforced hill-climbing, then best-first search on g + 10 h from the initial state if it gives up"},
      {"ehc-gbfs", SearchMode::EhcThenGreedy,
       "enforced hill-climbing, then greedy best-first search from the states it reached if it gives up"},
      {"bfs", SearchMode::Weighted, "best-first search on g + 10 h only"},
      {"gbfs", SearchMode::Greedy, "greedy best-first search only"},
      {"ehc-lazy", SearchMode::EhcThenLazy,
       "enforced hill-climbing, then greedy best-first search from the states it reached, duplicates dropped when "
       "expanded (Fast Downward's lazy_greedy), if it gives up"},
      {"lazy", SearchMode::Lazy, "greedy best-first search, duplicates dropped when expanded, only"},
  };
  return names;
}

const SearchName* find_search(const std::string& name) {
  for (const SearchName& s : search_names())
    if (name == s.name) return &s;
  return nullptr;
}

std::string known_search_names() {
  std::string text;
  const std::vector<SearchName>& names = search_names();
  for (size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "'" : i + 1 == names.size() ? " or '" : ", '") + std::string(names[i].name) + "'";
  return text;
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::Unsolvable: return "unsolvable";
    case PlanStatus::TimeLimit: return "time-limit";
    case PlanStatus::MemoryLimit: return "memory-limit";
    case PlanStatus::InputError: return "input-error";
    case PlanStatus::InternalError: return "internal-error";
  }
  return "?";
}

}  // namespace ff
