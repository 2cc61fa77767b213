// The task planner's library API: PDDL in, plan out. Re-entrant: no global state.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace ff {

enum class SearchMode {
  EhcThenGreedy,    // enforced hill-climbing; if it gives up, greedy best-first search that goes on from the states it reached
  EhcThenWeighted,  // enforced hill-climbing; if it gives up, best-first search on g + 10 h from the initial state (as FF)
  Greedy,           // greedy best-first search only
  Weighted,         // best-first search on g + 10 h only
  EhcThenLazy,      // enforced hill-climbing; if it gives up, EhcThenGreedy's search with duplicates dropped when expanded
  Lazy,             // greedy best-first search with duplicates dropped when expanded (Fast Downward's lazy_greedy) only
};

// The searches by the names the command line (-s) and the node (search) take; the first is the default.
struct SearchName {
  const char* name;
  SearchMode mode;
  const char* description;
};
const std::vector<SearchName>& search_names();
const SearchName* find_search(const std::string& name);  // nullptr when unknown
std::string known_search_names();                          // "'ehc', 'bfs' or ...", for messages

struct PlanOptions {
  double time_limit = 0;  // seconds of wall time for the whole call; <= 0: none
  SearchMode mode = SearchMode::EhcThenWeighted;  // search_names()[0]
  bool goal_agenda = true;
  double memory_limit_mb = 1536;  // for the best-first search's states and open lists; <= 0: none
  // Called with a line (no newline) when a search's best goal distance improves and when enforced
  // hill-climbing gives up for best-first search; empty: silent.
  std::function<void(const std::string&)> progress;
  // Ground actions the plan must not use ("PICK TIAGO REDCAN COUNTERA", any case): what a TAMP
  // client found geometrically infeasible.
  std::vector<std::string> excluded_actions;
  // The only ground actions the plan may use (same form); empty: every one. What a TAMP client's
  // configuration binds to geometry: a plan of other steps could not be executed.
  std::vector<std::string> allowed_actions;
  // The steps already done ("ACTION ARG ...", as a plan writes them): applied in order to the
  // initial state, each of which must be applicable, and the search starts from the state they
  // reach; the plan holds the steps after them (a TAMP client replanning after a failure).
  std::vector<std::string> prefix;
  // Atoms ("(occupied counterb)") that hold once `after_steps` prefix steps are done (0: in the
  // initial state): what the TAMP client learned there.
  struct Fact {
    std::string atom;
    size_t after_steps = 0;
  };
  std::vector<Fact> facts;
};

// InternalError: the plan found did not hold when re-simulated on the PDDL task (a defect of the
// grounding or search; the message says at which step), so none is given.
enum class PlanStatus { Solved, Unsolvable, TimeLimit, MemoryLimit, InputError, InternalError };

struct PlanResult {
  PlanStatus status = PlanStatus::InputError;
  std::vector<std::string> plan;      // "ACTION ARG ...", upper case
  std::string message;                // the reason when not solved ("file:line:col: ..." for input errors)
  std::vector<std::string> warnings;
  std::string search;                 // "EHC", "BFS", or "" when no search ran
  double parse_time = 0, ground_time = 0, search_time = 0;  // seconds
  long evaluated_states = 0;
  size_t facts = 0, actions = 0;      // of the grounded task
};

// Domain and problem as file paths.
PlanResult plan_files(const std::string& domain_path, const std::string& problem_path, const PlanOptions& options = {});
// Domain and problem as PDDL text; the names are used in error messages.
PlanResult plan_text(const std::string& domain_text, const std::string& problem_text, const PlanOptions& options = {},
                     const std::string& domain_name = "<domain>", const std::string& problem_name = "<problem>");

const char* to_string(PlanStatus status);

}  // namespace ff
