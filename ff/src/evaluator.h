// What a search asks of a state evaluator, in the manner of Fast Downward's evaluators: a goal
// distance estimate and preferred actions, plus what the evaluator learnt on the way that a
// search may use to order them (h_FF fills the relaxed-plan fields; other evaluators leave them empty).
#pragma once
#include <climits>
#include <vector>

#include "state.h"

namespace ff {

struct Evaluation {
  static constexpr int kInfinity = INT_MAX;
  int h = kInfinity;                    // kInfinity: dead end
  std::vector<int> applicable;          // actions applicable in the state
  std::vector<int> preferred;           // applicable actions worth trying first (h_FF: helpful actions)
  bool deletes_added_goal = false;      // the estimate's plan deletes one of the given added goals
  // Relaxed plan, for ordering the preferred actions:
  std::vector<int> first_step_actions;  // its actions at the first layer
  std::vector<int> kept_preconditions;  // facts its actions need and do not delete
  std::vector<int> goals_one_step_away; // goals first reached at layer 1 of the relaxed planning graph
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Evaluates state for goal; added_goals (may be empty): goals the last action achieved, for
  // added-goal deletion.
  virtual void evaluate(const Word* state, const std::vector<int>& goal, const std::vector<int>& added_goals,
                        Evaluation& out) = 0;
  virtual long evaluations() const = 0;  // states evaluated so far
};

}  // namespace ff
