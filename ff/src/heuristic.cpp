#include "heuristic.h"

#include <algorithm>

namespace ff {

RelaxedPlanHeuristic::RelaxedPlanHeuristic(const GroundTask& task) : task_(task) {
  const size_t n = task.facts.size();
  units_needing_.resize(n);
  achievers_.resize(n);
  size_t num_units = 0;
  for (const GroundAction& action : task.actions) {
    num_units += 1;
    for (const GroundEffect& e : action.effects) num_units += !e.condition.empty();
  }
  units_.reserve(num_units);
  base_unit_.reserve(task.actions.size());
  for (int a = 0; a < static_cast<int>(task.actions.size()); ++a) {
    const GroundAction& action = task.actions[a];
    Unit base{a, action.pre, {}, {}};
    for (const GroundEffect& e : action.effects) {
      if (!e.condition.empty()) continue;
      base.add.insert(base.add.end(), e.add.begin(), e.add.end());
      base.del.insert(base.del.end(), e.del.begin(), e.del.end());
    }
    base_unit_.push_back(static_cast<int>(units_.size()));
    units_.push_back(std::move(base));
    for (const GroundEffect& e : action.effects) {
      if (e.condition.empty()) continue;
      Unit u{a, action.pre, e.add, e.del};
      u.pre.insert(u.pre.end(), e.condition.begin(), e.condition.end());
      std::sort(u.pre.begin(), u.pre.end());
      u.pre.erase(std::unique(u.pre.begin(), u.pre.end()), u.pre.end());
      units_.push_back(std::move(u));
    }
  }
  for (int u = 0; u < static_cast<int>(units_.size()); ++u) {
    if (units_[u].pre.empty()) units_without_pre_.push_back(u);
    for (int f : units_[u].pre) units_needing_[f].push_back(u);
    for (int f : units_[u].add) achievers_[f].push_back(u);
  }
  const size_t m = units_.size();
  for (auto* v : {&fact_layer_, &fact_stamp_, &target_stamp_, &mark_hi_, &mark_lo_, &mark_stamp_, &goal_stamp_, &added_stamp_,
                  &kept_stamp_})
    v->assign(n, 0);
  for (auto* v : {&unit_counter_, &unit_layer_, &unit_stamp_}) v->assign(m, 0);
  preferred_stamp_.assign(task.actions.size(), 0);
  selected_stamp_.assign(task.actions.size(), 0);
  selected_layer_.assign(task.actions.size(), 0);
}

bool RelaxedPlanHeuristic::build_graph(const Word* state, const std::vector<int>& goal, Evaluation& out) {
  layer_facts_.clear();
  layer_start_.clear();
  layer_units_.clear();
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
  layer_start_.push_back(0);
  for (int t = 0;; ++t) {
    const size_t fact_end = layer_facts_.size();
    const size_t unit_begin = layer_units_.size();
    if (t == 0)
      for (int u : units_without_pre_) { unreached_preconditions(u); unit_layer_[u] = 0; layer_units_.push_back(u); }
    for (size_t i = layer_start_[t]; i < fact_end; ++i)
      for (int u : units_needing_[layer_facts_[i]])
        if (--unreached_preconditions(u) == 0) { unit_layer_[u] = t; layer_units_.push_back(u); }
    layer_start_.push_back(static_cast<int>(fact_end));
    for (size_t k = unit_begin; k < layer_units_.size(); ++k) {
      const int u = layer_units_[k];
      if (t == 0 && base_unit_[units_[u].action] == u) out.applicable.push_back(units_[u].action);
      for (int f : units_[u].add) {
        if (reached(f)) continue;
        reach(f, t + 1);
        if (target_stamp_[f] != stamp_) continue;
        --goals_left;
        if (t == 0) out.goals_one_step_away.push_back(f);
      }
    }
    if (goals_left == 0) { max_layer_ = t + 1; return true; }
    if (layer_facts_.size() == fact_end) return false;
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
      for (int u : achievers_[g]) {
        if (unit_stamp_[u] != stamp_ || unit_layer_[u] != t - 1) continue;
        int difficulty = 0;
        for (int p : units_[u].pre) difficulty += fact_layer_[p];
        if (best < 0 || difficulty < best_difficulty) { best = u; best_difficulty = difficulty; }
      }
      const Unit& unit = units_[best];
      if (!(selected_stamp_[unit.action] == stamp_ && selected_layer_[unit.action] == t - 1)) {
        selected_stamp_[unit.action] = stamp_;
        selected_layer_[unit.action] = t - 1;
        if (t == 1) out.first_step_actions.push_back(unit.action);
        ++h;
      }
      if (!added_goals.empty())
        for (int d : unit.del)
          if (added_stamp_[d] == stamp_) out.deletes_added_goal = true;
      for (int p : unit.pre) {
        // Kept: needed and kept true by this action. A fact it consumes (deletes) is not kept.
        if (kept_stamp_[p] != stamp_ && std::find(unit.del.begin(), unit.del.end(), p) == unit.del.end()) {
          kept_stamp_[p] = stamp_;
          out.kept_preconditions.push_back(p);
        }
        const int layer = fact_layer_[p];
        if (layer == 0 || goal_stamp_[p] == stamp_ || marked_true(p, t - 1)) continue;
        goal_stamp_[p] = stamp_;
        goals_at_[layer].push_back(p);
      }
      for (int f : unit.add) {
        mark_stamp_[f] = stamp_;
        mark_hi_[f] = t;
        mark_lo_[f] = t - 1;
      }
    }
  }
  if (max_layer_ >= 1)
    for (int g : goals_at_[1])
      for (int u : achievers_[g])
        if (unit_stamp_[u] == stamp_ && unit_layer_[u] == 0 && preferred_stamp_[units_[u].action] != stamp_) {
          preferred_stamp_[units_[u].action] = stamp_;
          out.preferred.push_back(units_[u].action);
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
    if (excluded[units_[u].action]) return;
    for (int f : units_[u].add)
      if (!reached[f]) { reached[f] = 1; frontier.push_back(f); }
  };
  for (int u : units_without_pre_) fire(u);
  while (!frontier.empty()) {
    const int f = frontier.back();
    frontier.pop_back();
    for (int u : units_needing_[f])
      if (--unreached_preconditions(u) == 0) fire(u);
  }
}

}  // namespace ff
