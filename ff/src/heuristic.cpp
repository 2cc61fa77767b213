#include "heuristic.h"

#include <algorithm>

namespace ff {

namespace {

// Per key (0..num_keys-1) the items given as (key, item) pairs, as offsets and one flat array;
// items of a key keep the order of the pairs.
void group_by_key(size_t num_keys, const std::vector<std::pair<int, int>>& pairs, std::vector<int>& begins,
                  std::vector<int>& items) {
  begins.assign(num_keys + 1, 0);
  for (const auto& [key, item] : pairs) ++begins[key + 1];
  for (size_t k = 0; k < num_keys; ++k) begins[k + 1] += begins[k];
  items.resize(pairs.size());
  std::vector<int> next(begins.begin(), begins.end() - 1);
  for (const auto& [key, item] : pairs) items[next[key]++] = item;
}

}  // namespace

RelaxedPlanHeuristic::RelaxedPlanHeuristic(const GroundTask& task) : task_(task) {
  const size_t n = task.facts.size();
  pre_begin_.push_back(0);
  add_begin_.push_back(0);
  del_begin_.push_back(0);
  auto add_unit = [&](int a, const std::vector<int>& pre, const std::vector<int>& add, const std::vector<int>& del) {
    unit_action_.push_back(a);
    pre_.insert(pre_.end(), pre.begin(), pre.end());
    add_.insert(add_.end(), add.begin(), add.end());
    del_.insert(del_.end(), del.begin(), del.end());
    pre_begin_.push_back(static_cast<int>(pre_.size()));
    add_begin_.push_back(static_cast<int>(add_.size()));
    del_begin_.push_back(static_cast<int>(del_.size()));
  };
  // Sizes first (preconditions at most, before duplicates are dropped): the arrays are the
  // heuristic's memory.
  size_t num_units = 0, num_pre = 0, num_add = 0, num_del = 0;
  for (const GroundAction& action : task.actions) {
    num_units += 1;
    num_pre += action.pre.size();
    for (const GroundEffect& e : action.effects) {
      if (!e.condition.empty()) {
        num_units += 1;
        num_pre += action.pre.size() + e.condition.size();
      }
      num_add += e.add.size();
      num_del += e.del.size();
    }
  }
  for (auto* v : {&unit_action_, &pre_begin_, &add_begin_, &del_begin_}) v->reserve(num_units + 1);
  pre_.reserve(num_pre);
  add_.reserve(num_add);
  del_.reserve(num_del);
  base_unit_.reserve(task.actions.size());
  std::vector<int> adds, dels, needs;
  for (int a = 0; a < static_cast<int>(task.actions.size()); ++a) {
    const GroundAction& action = task.actions[a];
    adds.clear();
    dels.clear();
    for (const GroundEffect& e : action.effects) {
      if (!e.condition.empty()) continue;
      adds.insert(adds.end(), e.add.begin(), e.add.end());
      dels.insert(dels.end(), e.del.begin(), e.del.end());
    }
    base_unit_.push_back(static_cast<int>(unit_action_.size()));
    add_unit(a, action.pre, adds, dels);
    for (const GroundEffect& e : action.effects) {
      if (e.condition.empty()) continue;
      needs = action.pre;
      needs.insert(needs.end(), e.condition.begin(), e.condition.end());
      std::sort(needs.begin(), needs.end());
      needs.erase(std::unique(needs.begin(), needs.end()), needs.end());
      add_unit(a, needs, e.add, e.del);
    }
  }
  const int m = static_cast<int>(unit_action_.size());
  std::vector<std::pair<int, int>> needing, achieving, multi, single;
  for (int u = 0; u < m; ++u) {
    const Span p = pre(u);
    if (p.size() == 0) units_without_pre_.push_back(u);
    for (int f : p) needing.emplace_back(f, u);
    if (p.size() > 1)
      for (int f : p) multi.emplace_back(f, u);
    if (p.size() == 1)
      for (int f : add(u)) single.emplace_back(*p.begin(), f);
    for (int f : add(u)) achieving.emplace_back(f, u);
  }
  group_by_key(n, needing, needing_begin_, needing_);
  group_by_key(n, achieving, achiever_begin_, achievers_);
  group_by_key(n, multi, multi_needing_begin_, multi_needing_);
  group_by_key(n, single, single_add_begin_, single_adds_);
  for (auto* v : {&fact_layer_, &fact_stamp_, &target_stamp_, &mark_hi_, &mark_lo_, &mark_stamp_, &goal_stamp_, &added_stamp_,
                  &kept_stamp_})
    v->assign(n, 0);
  counters_.assign(m, Counter{0, 0});
  preferred_stamp_.assign(task.actions.size(), 0);
  selected_stamp_.assign(task.actions.size(), 0);
  selected_layer_.assign(task.actions.size(), 0);
}

int RelaxedPlanHeuristic::unit_layer(int u) const {
  int layer = 0;
  for (int p : pre(u)) {
    if (fact_stamp_[p] != stamp_) return Evaluation::kInfinity;
    layer = std::max(layer, fact_layer_[p]);
  }
  return layer;
}

bool RelaxedPlanHeuristic::build_graph(const Word* state, const std::vector<int>& goal, Evaluation& out) {
  layer_facts_.clear();
  layer_start_.clear();
  first_layer_units_.clear();
  const int words = state_words(task_.facts.size());
  auto reach = [&](int f, int t) {
    fact_stamp_[f] = stamp_;
    fact_layer_[f] = t;
    layer_facts_.push_back(f);
  };
  auto reached = [&](int f) { return fact_stamp_[f] == stamp_; };
  for (int w = 0; w < words; ++w)
    for (Word bits = state[w]; bits; bits &= bits - 1) reach(w * 64 + __builtin_ctzll(bits), 0);
  int goals_left = 0;
  for (int g : goal) {
    target_stamp_[g] = stamp_;
    if (!reached(g)) ++goals_left;
  }
  // Reaches f at layer t + 1 if new; true when that was the last goal.
  auto reach_next = [&](int f, int t) {
    if (reached(f)) return false;
    reach(f, t + 1);
    if (target_stamp_[f] != stamp_) return false;
    if (t == 0) out.goals_one_step_away.push_back(f);
    return --goals_left == 0;
  };
  // The first layer unit by unit, in the order they become applicable: the applicable actions.
  layer_start_.push_back(0);
  for (int u : units_without_pre_) first_layer_units_.push_back(u);
  const size_t state_end = layer_facts_.size();
  for (size_t i = 0; i < state_end; ++i) {
    const int f = layer_facts_[i];
    for (int k = needing_begin_[f]; k < needing_begin_[f + 1]; ++k) {
      const int u = needing_[k];
      if (pre_begin_[u + 1] - pre_begin_[u] == 1 || --unreached_preconditions(u) == 0) first_layer_units_.push_back(u);
    }
  }
  layer_start_.push_back(static_cast<int>(state_end));
  for (int u : first_layer_units_) {
    if (base_unit_[unit_action_[u]] == u) out.applicable.push_back(unit_action_[u]);
    for (int f : add(u)) reach_next(f, 0);
  }
  // Later layers fact by fact: the adds of the units it is the only precondition of, then the
  // units of more preconditions it completes. Facts of the last layer past the goals are not
  // needed (the relaxed plan uses only goals there), so the layer stops at the last goal.
  for (int t = 1;; ++t) {
    if (goals_left == 0) { max_layer_ = t; return true; }
    const size_t fact_end = layer_facts_.size();
    if (static_cast<size_t>(layer_start_[t]) == fact_end) return false;
    for (size_t i = layer_start_[t]; i < fact_end; ++i) {
      const int f = layer_facts_[i];
      for (int k = single_add_begin_[f]; k < single_add_begin_[f + 1]; ++k)
        if (reach_next(single_adds_[k], t)) { max_layer_ = t + 1; return true; }
      for (int k = multi_needing_begin_[f]; k < multi_needing_begin_[f + 1]; ++k) {
        const int u = multi_needing_[k];
        if (--unreached_preconditions(u) > 0) continue;
        for (int g : add(u))
          if (reach_next(g, t)) { max_layer_ = t + 1; return true; }
      }
    }
    layer_start_.push_back(static_cast<int>(fact_end));
  }
}

int RelaxedPlanHeuristic::extract_plan(const std::vector<int>& goal, const std::vector<int>& added_goals, Evaluation& out) {
  if (goals_at_.size() < static_cast<size_t>(max_layer_ + 1)) goals_at_.resize(max_layer_ + 1);
  for (int t = 0; t <= max_layer_; ++t) goals_at_[t].clear();
  for (int g : goal)
    if (fact_layer_[g] > 0 && goal_stamp_[g] != stamp_) { goal_stamp_[g] = stamp_; goals_at_[fact_layer_[g]].push_back(g); }
  for (int f : added_goals) added_stamp_[f] = stamp_;
  int h = 0;
  for (int t = max_layer_; t > 0; --t) {
    for (size_t i = 0; i < goals_at_[t].size(); ++i) {
      const int g = goals_at_[t][i];
      if (marked_true(g, t)) continue;
      // Achiever at layer t-1 with the smallest difficulty (sum of its preconditions' layers).
      int best = -1, best_difficulty = 0;
      for (int u : span(achiever_begin_, achievers_, g)) {
        if (unit_layer(u) != t - 1) continue;
        int difficulty = 0;
        for (int p : pre(u)) difficulty += fact_layer_[p];
        if (best < 0 || difficulty < best_difficulty) { best = u; best_difficulty = difficulty; }
      }
      const int action = unit_action_[best];
      const Span deletes = del(best);
      if (!(selected_stamp_[action] == stamp_ && selected_layer_[action] == t - 1)) {
        selected_stamp_[action] = stamp_;
        selected_layer_[action] = t - 1;
        if (t == 1) out.first_step_actions.push_back(action);
        ++h;
      }
      if (!added_goals.empty())
        for (int d : deletes)
          if (added_stamp_[d] == stamp_) out.deletes_added_goal = true;
      for (int p : pre(best)) {
        // Kept: needed and kept true by this action. A fact it consumes (deletes) is not kept.
        if (kept_stamp_[p] != stamp_ && std::find(deletes.begin(), deletes.end(), p) == deletes.end()) {
          kept_stamp_[p] = stamp_;
          out.kept_preconditions.push_back(p);
        }
        const int layer = fact_layer_[p];
        if (layer == 0 || goal_stamp_[p] == stamp_ || marked_true(p, t - 1)) continue;
        goal_stamp_[p] = stamp_;
        goals_at_[layer].push_back(p);
      }
      for (int f : add(best)) {
        mark_stamp_[f] = stamp_;
        mark_hi_[f] = t;
        mark_lo_[f] = t - 1;
      }
    }
  }
  if (max_layer_ >= 1)
    for (int g : goals_at_[1])
      for (int u : span(achiever_begin_, achievers_, g))
        if (unit_layer(u) == 0 && preferred_stamp_[unit_action_[u]] != stamp_) {
          preferred_stamp_[unit_action_[u]] = stamp_;
          out.preferred.push_back(unit_action_[u]);
        }
  return h;
}

void RelaxedPlanHeuristic::evaluate(const Word* state, const std::vector<int>& goal, const std::vector<int>& added_goals,
                                    Evaluation& out) {
  ++stamp_;
  ++evaluations_;
  out.applicable.clear();
  out.preferred.clear();
  out.first_step_actions.clear();
  out.kept_preconditions.clear();
  out.goals_one_step_away.clear();
  out.deletes_added_goal = false;
  if (holds_all(state, goal)) { out.h = 0; return; }
  if (!build_graph(state, goal, out)) { out.h = Evaluation::kInfinity; return; }
  out.h = extract_plan(goal, added_goals, out);
}

void RelaxedPlanHeuristic::extend_reachable(std::vector<char>& reached, const std::vector<char>& excluded) {
  ++stamp_;
  std::vector<int> frontier;
  for (size_t f = 0; f < reached.size(); ++f)
    if (reached[f]) frontier.push_back(static_cast<int>(f));
  auto fire = [&](int u) {
    if (excluded[unit_action_[u]]) return;
    for (int f : add(u))
      if (!reached[f]) { reached[f] = 1; frontier.push_back(f); }
  };
  for (int u : units_without_pre_) fire(u);
  while (!frontier.empty()) {
    const int f = frontier.back();
    frontier.pop_back();
    for (int u : span(needing_begin_, needing_, f))
      if (pre(u).size() == 1 || --unreached_preconditions(u) == 0) fire(u);
  }
}

}  // namespace ff
