#include "ff/planner.h"

#include <chrono>

#include "ff/pddl.h"
#include "ff/task.h"
#include "plan_improvement.h"
#include "search.h"

namespace ff {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}


PlanResult run(const std::string& domain, const std::string& domain_name, const std::string& problem,
               const std::string& problem_name, bool from_files, const PlanOptions& options) {
  PlanResult result;
  const Deadline deadline(options.time_limit);
  auto clock = std::chrono::steady_clock::now();
  pddl::Task lifted;
  try {
    const std::string domain_text = from_files ? pddl::read_file(domain) : domain;
    const std::string problem_text = from_files ? pddl::read_file(problem) : problem;
    lifted = pddl::parse(domain_text, domain_name, problem_text, problem_name);
  } catch (const Error& e) {
    result.status = PlanStatus::InputError;
    result.message = e.what();
    result.parse_time = seconds_since(clock);
    return result;
  }
  result.warnings = lifted.warnings;
  result.parse_time = seconds_since(clock);

  clock = std::chrono::steady_clock::now();
  GroundTask task;
  try {
    task = ground(lifted);
  } catch (const Error& e) {
    result.status = PlanStatus::InputError;
    result.message = e.what();
    return result;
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
  if (options.mode == SearchMode::EhcThenBestFirst) {
    result.search = "EHC";
    const std::vector<std::vector<int>> agenda = options.goal_agenda ? goal_agenda(task, h) : std::vector<std::vector<int>>{task.goal};
    found = enforced_hill_climbing(task, h, agenda, deadline, options.progress);
    if (found.status == SearchResult::Status::GaveUp && options.progress)
      options.progress("enforced hill-climbing gave up (" + found.why_gave_up + "): best-first search from the initial state");
  }
  if (found.status == SearchResult::Status::GaveUp) {
    result.search = "BFS";
    found = weighted_best_first(task, h, deadline,
                              options.memory_limit_mb > 0 ? static_cast<size_t>(options.memory_limit_mb * (1 << 20)) : 0,
                              options.progress);
  }
  result.search_time = seconds_since(clock);
  result.evaluated_states = h.evaluations();
  switch (found.status) {
    case SearchResult::Status::Solved:
      result.status = PlanStatus::Solved;
      for (int a : improve_plan(task, found.plan))
        if (task.actions[a].schema >= 0) result.plan.push_back(task.actions[a].name);
      result.message = "found legal plan of " + std::to_string(result.plan.size()) + " steps";
      break;
    case SearchResult::Status::TimeLimit:
      result.status = PlanStatus::TimeLimit;
      result.message = "time limit of " + std::to_string(options.time_limit) + " s reached";
      break;
    case SearchResult::Status::MemoryLimit:
      result.status = PlanStatus::MemoryLimit;
      result.message = "memory limit of " + std::to_string(static_cast<long>(options.memory_limit_mb)) + " MiB for the search reached";
      break;
    default:
      result.status = PlanStatus::Unsolvable;
      result.message = "best-first search space empty: problem proven unsolvable";
  }
  return result;
}

}  // namespace

PlanResult plan_files(const std::string& domain_path, const std::string& problem_path, const PlanOptions& options) {
  return run(domain_path, domain_path, problem_path, problem_path, true, options);
}

PlanResult plan_text(const std::string& domain_text, const std::string& problem_text, const PlanOptions& options,
                     const std::string& domain_name, const std::string& problem_name) {
  return run(domain_text, domain_name, problem_text, problem_name, false, options);
}

const std::vector<SearchName>& search_names() {
  static const std::vector<SearchName> names = {
      {"ehc", SearchMode::EhcThenBestFirst, "enforced hill-climbing, then best-first search if it gives up"},
      {"bfs", SearchMode::BestFirst, "best-first search only"},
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
  }
  return "?";
}

}  // namespace ff
