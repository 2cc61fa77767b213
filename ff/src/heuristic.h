// h_FF (Hoffmann & Nebel 2001): the length of a relaxed plan extracted from the relaxed planning
// graph; its preferred actions are the helpful actions: applicable actions adding a (sub)goal the
// relaxed plan places at layer 1. Conditional effects are relaxed as separate units.
#pragma once
#include <vector>

#include "evaluator.h"

namespace ff {

class RelaxedPlanHeuristic : public Evaluator {
 public:
  explicit RelaxedPlanHeuristic(const GroundTask& task);
  void evaluate(const Word* state, const std::vector<int>& goal, const std::vector<int>& added_goals,
                Evaluation& out) override;
  // Extends `reached` (per fact) with every fact relaxed-reachable from it by the actions not in
  // `excluded` (per action). Invalidates the last evaluation.
  void extend_reachable(std::vector<char>& reached, const std::vector<char>& excluded);
  long evaluations() const override { return evaluations_; }

 private:
  struct Unit {
    int action;
    std::vector<int> pre, add, del;
  };
  bool build_graph(const Word* state, const std::vector<int>& goal, Evaluation& out);
  int extract_plan(const std::vector<int>& goal, const std::vector<int>& added_goals, Evaluation& out);
  // Preconditions of unit u not reached yet in the current analysis (stamp_).
  int& unreached_preconditions(int u) {
    if (unit_stamp_[u] != stamp_) {
      unit_stamp_[u] = stamp_;
      unit_counter_[u] = static_cast<int>(units_[u].pre.size());
      unit_layer_[u] = Evaluation::kInfinity;
    }
    return unit_counter_[u];
  }
  bool marked_true(int f, int t) const { return mark_stamp_[f] == stamp_ && (mark_hi_[f] == t || mark_lo_[f] == t); }

  const GroundTask& task_;
  std::vector<Unit> units_;
  std::vector<int> base_unit_;                    // per action: the unit of its precondition
  std::vector<std::vector<int>> units_needing_;   // per fact: units with it in pre
  std::vector<std::vector<int>> achievers_;       // per fact: units adding it
  std::vector<int> units_without_pre_;

  // Per-evaluation scratch, reset through stamps and touched lists.
  int stamp_ = 0;
  long evaluations_ = 0;
  std::vector<int> fact_layer_, fact_stamp_;
  std::vector<int> unit_counter_, unit_layer_, unit_stamp_;
  std::vector<int> layer_facts_, layer_start_;    // facts in order of first layer
  std::vector<int> layer_units_;                  // units in order of layer
  std::vector<int> target_stamp_;                 // facts of the goal being evaluated
  std::vector<int> mark_hi_, mark_lo_, mark_stamp_, goal_stamp_, added_stamp_, preferred_stamp_;
  std::vector<int> kept_stamp_;                   // facts relaxed-plan actions need and keep
  std::vector<int> selected_stamp_, selected_layer_;
  std::vector<std::vector<int>> goals_at_;
  int max_layer_ = 0;
};

}  // namespace ff
