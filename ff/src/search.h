// Search algorithms over the grounded task, guided by an Evaluator (h_FF in the planner).
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "ff/limits.h"
#include "heuristic.h"

namespace ff {

struct SearchResult {
  enum class Status { Solved, GaveUp, Unsolvable, TimeLimit, MemoryLimit } status = Status::GaveUp;
  std::vector<int> plan;  // action indices
  std::string why_gave_up;  // GaveUp: the reason, for the progress line
};

// Receives a progress line (no newline) when the best h improves; may be empty.
using Progress = std::function<void(const std::string&)>;

// Goal agenda (Koehler & Hoffmann 2000): goals in entries to be achieved one entry after the other.
// A goal A is ordered before B when, once B holds, every way to achieve A deletes B or needs a
// fact of B's false set (the facts false in every state where B was just achieved: mutex with B,
// or deleted by each of B's achievers or mutex with what it needs) that the actions keeping B
// cannot reach again, relaxed, from all the other facts. In Blocksworld this orders a tower
// bottom-up. Each entry is the union of all goals up to that level. More than kMaxAgendaGoals
// goals get one entry (the orderings are a goal-by-goal matrix). LimitReached when the deadline
// passes.
constexpr int kMaxAgendaGoals = 4096;
std::vector<std::vector<int>> goal_agenda(const GroundTask& task, RelaxedPlanHeuristic& h, const Deadline& deadline);

// Enforced hill-climbing's order of the preferred (helpful) actions of an evaluation: which
// improving successor it finds first. Reads the evaluation's relaxed-plan fields.
class HelpfulActionOrder {
 public:
  explicit HelpfulActionOrder(const GroundTask& task);
  // Orders e.preferred for goal; previous_action (-1: none) is the action that led to the state.
  void order(const std::vector<int>& goal, int previous_action, Evaluation& e);

 private:
  const GroundTask& task_;
  int stamp_ = 0;
  std::vector<int> needed_stamp_, goal_stamp_, first_step_stamp_;  // per fact, fact, action
};

// Enforced hill-climbing over preferred actions in HelpfulActionOrder, with breadth-first search out of plateaus and
// added-goal deletion, run on each agenda entry in turn. When a breadth-first search exhausts its
// space (no helpful path leads to a better state), hill-climbing backs up to the state it came from
// and searches on from there around the exhausted region (FF gives up here), until the
// plateau searches that ended so have evaluated kMaxBacktrackEvaluations states. GaveUp when
// backing up is not possible or over that budget, or when a breadth-first search evaluates more than
// kMaxPlateauEvaluations states (FF would search the plateau to its end; in Blocksworld that takes
// minutes where best-first search takes milliseconds): the caller then falls back to a complete
// search. On GaveUp, plan leads to the best state reached (latest agenda entry, then lowest h).
constexpr long kMaxPlateauEvaluations = 2000;
constexpr long kMaxBacktrackEvaluations = 10000;
SearchResult enforced_hill_climbing(const GroundTask& task, Evaluator& h,
                                    const std::vector<std::vector<int>>& agenda, const Deadline& deadline,
                                    const Progress& progress = {});

// Complete best-first search with lazy evaluation (a state is queued by its parent's h and
// evaluated when expanded) and two open lists, all successors and successors by preferred actions;
// the preferred one is taken every other time, and kPreferredBoost times in a row after each new
// best h (as Fast Downward's lazy search with preferred operators).
// Duplicates are dropped when generated, or, with duplicates_at_expansion, when expanded (as Fast
// Downward's lazy search): the open lists then hold (parent, action) pairs, the successor is made
// when taken, and a state first reached by a non-preferred action from a poor parent is queued
// again, preferred, when a better parent reaches it by a helpful action.
constexpr int kPreferredBoost = 1000;
struct BestFirstSettings {
  // Open-list key: heuristic_weight * h + g, or h alone (greedy best-first search) when 0.
  int heuristic_weight = 0;
  // Actions from the initial state (what hill-climbing reached): the states along them are queued
  // by their own h before the search starts, so it goes on from the best of them first. The initial
  // state is always queued, so the search stays complete.
  std::vector<int> start_plan;
  bool duplicates_at_expansion = false;
};
// MemoryLimit when its states and open lists would exceed memory_limit_bytes (0: no limit).
SearchResult best_first(const GroundTask& task, Evaluator& h, const BestFirstSettings& settings, const Deadline& deadline,
                        size_t memory_limit_bytes = 0, const Progress& progress = {});

}  // namespace ff
