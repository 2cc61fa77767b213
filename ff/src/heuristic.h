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
  // A contiguous run of ints in one of the flat arrays below.
  struct Span {
    const int *first, *last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    size_t size() const { return static_cast<size_t>(last - first); }
  };
  static Span span(const std::vector<int>& begins, const std::vector<int>& items, int i) {
    return {items.data() + begins[i], items.data() + begins[i + 1]};
  }
  // A unit (an action's precondition and unconditional effects, or one conditional effect with
  // the precondition and its condition): its facts in flat arrays indexed by unit, one allocation
  // per array rather than three per unit (Satellite p33 has 978,536 units, 15 satellites turning
  // between 255 directions), so that building the graph reads memory in order.
  Span pre(int u) const { return span(pre_begin_, pre_, u); }
  Span add(int u) const { return span(add_begin_, add_, u); }
  Span del(int u) const { return span(del_begin_, del_, u); }
  // The first layer where all of u's preconditions hold, from the facts' layers of this
  // evaluation; kInfinity when one was not reached.
  int unit_layer(int u) const;
  bool build_graph(const Word* state, const std::vector<int>& goal, Evaluation& out);
  int extract_plan(const std::vector<int>& goal, const std::vector<int>& added_goals, Evaluation& out);
  // Preconditions of unit u not reached yet in the current analysis (stamp_), for units of two
  // preconditions or more.
  int& unreached_preconditions(int u) {
    Counter& c = counters_[u];
    if (c.stamp != stamp_) { c.stamp = stamp_; c.left = static_cast<int>(pre(u).size()); }
    return c.left;
  }
  bool marked_true(int f, int t) const { return mark_stamp_[f] == stamp_ && (mark_hi_[f] == t || mark_lo_[f] == t); }

  const GroundTask& task_;
  std::vector<int> unit_action_;
  std::vector<int> pre_begin_, pre_, add_begin_, add_, del_begin_, del_;
  std::vector<int> base_unit_;                    // per action: the unit of its precondition
  std::vector<int> needing_begin_, needing_;      // per fact: units with it in pre
  std::vector<int> achiever_begin_, achievers_;   // per fact: units adding it
  // Per fact: the units with two preconditions or more that need it, and the adds of the units
  // whose only precondition it is, one after the other. Past the first layer, reaching a fact
  // reaches these adds at the next layer, read in one pass: Satellite's 255 turns per pointing fact
  // need no counter each.
  std::vector<int> multi_needing_begin_, multi_needing_;
  std::vector<int> single_add_begin_, single_adds_;
  std::vector<int> units_without_pre_;

  // Per-evaluation scratch, reset through stamps and touched lists.
  int stamp_ = 0;
  long evaluations_ = 0;
  std::vector<int> fact_layer_, fact_stamp_;
  struct Counter { int stamp, left; };
  std::vector<Counter> counters_;                 // per unit
  std::vector<int> layer_facts_, layer_start_;    // facts in order of first layer
  std::vector<int> first_layer_units_;            // units applicable in the state, in order
  std::vector<int> target_stamp_;                 // facts of the goal being evaluated
  std::vector<int> mark_hi_, mark_lo_, mark_stamp_, goal_stamp_, added_stamp_, preferred_stamp_;
  std::vector<int> kept_stamp_;                   // facts relaxed-plan actions need and keep
  std::vector<int> selected_stamp_, selected_layer_;
  std::vector<std::vector<int>> goals_at_;
  int max_layer_ = 0;
};

}  // namespace ff
