#include "search.h"

#include <algorithm>
#include <deque>
#include <queue>
#include <tuple>

#include "mutex.h"

namespace ff {

std::vector<std::vector<int>> goal_agenda(const GroundTask& task, RelaxedPlanHeuristic& h, const Deadline& deadline) {
  const std::vector<int>& goals = task.goal;
  const int n = static_cast<int>(goals.size());
  if (n <= 1 || n > kMaxAgendaGoals) return {goals};
  const size_t num_facts = task.facts.size();
  const MutexPairs mutexes(task, deadline);
  // The ways to achieve each goal: an action, its effect adding the goal, and the facts it needs
  // (the precondition and the effect's condition).
  struct Way {
    int action, effect;
    std::vector<int> needs;
  };
  std::vector<int> goal_of(num_facts, -1);
  for (int i = 0; i < n; ++i) goal_of[goals[i]] = i;
  std::vector<std::vector<Way>> achievers(n);
  for (int a = 0; a < static_cast<int>(task.actions.size()); ++a)
    for (int k = 0; k < static_cast<int>(task.actions[a].effects.size()); ++k)
      for (int f : task.actions[a].effects[k].add)
        if (goal_of[f] >= 0) {
          Way way{a, k, task.actions[a].pre};
          const std::vector<int>& condition = task.actions[a].effects[k].condition;
          way.needs.insert(way.needs.end(), condition.begin(), condition.end());
          achievers[goal_of[f]].push_back(std::move(way));
        }
  // before[a][b]: goal a must be achieved before goal b: once b holds, every achiever of a deletes
  // b or needs a fact of b's false set that no action keeping b reaches again (relaxed, from every
  // fact outside the false set). The false set of b: the facts false in every state where b was
  // just achieved: mutex with b, or, for every achiever, deleted by it or mutex with what it needs,
  // and not added by it.
  const std::vector<std::vector<int>> deleters = actions_by_fact(task, true);
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  std::vector<char> false_set(num_facts), after(num_facts), reached(num_facts), excluded(task.actions.size(), 0);
  for (int b = 0; b < n; ++b) {
    if (deadline.passed()) throw LimitReached(LimitReached::Kind::Time, "ordering the goals");
    for (size_t i = 0; i < achievers[b].size(); ++i) {
      const Way& way = achievers[b][i];
      std::vector<char>& target = i == 0 ? false_set : after;
      std::fill(target.begin(), target.end(), 0);
      for (int f : way.needs)
        for (int q : mutexes.mutex_with(f)) target[q] = 1;
      for_each_sure_delete(task.actions[way.action], way.effect, [&](int f) { target[f] = 1; });
      for (const GroundEffect& e : task.actions[way.action].effects)
        for (int f : e.add) target[f] = 0;  // mutex with a need, but added
      if (i > 0)
        for (size_t f = 0; f < num_facts; ++f) false_set[f] = false_set[f] && after[f];
    }
    if (achievers[b].empty()) std::fill(false_set.begin(), false_set.end(), 0);
    for (int q : mutexes.mutex_with(goals[b])) false_set[q] = 1;
    auto ordered_before_b = [&](int a, const std::vector<char>& usable) {
      return std::all_of(achievers[a].begin(), achievers[a].end(), [&](const Way& way) {
        bool deletes_b = false;
        for_each_sure_delete(task.actions[way.action], way.effect, [&](int f) { deletes_b = deletes_b || f == goals[b]; });
        return deletes_b || std::any_of(way.needs.begin(), way.needs.end(), [&](int f) { return !usable[f]; });
      });
    };
    // Only a goal some way of which deletes b or needs a false-set fact can be ordered before b:
    // without one (most goals of Miconic or Logistics), the reachability analysis is skipped.
    for (size_t f = 0; f < num_facts; ++f) reached[f] = !false_set[f];
    bool any = false;
    for (int a = 0; a < n && !any; ++a) any = a != b && !achievers[a].empty() && ordered_before_b(a, reached);
    if (!any) continue;
    for (int a : deleters[goals[b]]) excluded[a] = 1;
    h.extend_reachable(reached, excluded);
    for (int a : deleters[goals[b]]) excluded[a] = 0;
    for (int a = 0; a < n; ++a)
      if (a != b && !achievers[a].empty()) before[a][b] = ordered_before_b(a, reached);
  }
  // Level of a goal: the longest chain of orderings before it, a pair ordered both ways counting as
  // none; goals on longer cycles come last.
  std::vector<int> level(n, 0), waiting(n, 0), ready;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) waiting[b] += before[a][b] && !before[b][a];
  for (int b = 0; b < n; ++b)
    if (waiting[b] == 0) ready.push_back(b);
  for (size_t i = 0; i < ready.size(); ++i) {
    const int a = ready[i];
    for (int b = 0; b < n; ++b)
      if (before[a][b] && !before[b][a]) {
        level[b] = std::max(level[b], level[a] + 1);
        if (--waiting[b] == 0) ready.push_back(b);
      }
  }
  const int last = *std::max_element(level.begin(), level.end()) + 1;
  for (int b = 0; b < n; ++b)
    if (waiting[b] > 0) level[b] = last;
  const int top = *std::max_element(level.begin(), level.end());
  std::vector<std::vector<int>> agenda;
  std::vector<int> entry;
  for (int l = 0; l <= top; ++l) {
    bool grew = false;
    for (int a = 0; a < n; ++a)
      if (level[a] == l) { entry.push_back(goals[a]); grew = true; }
    if (grew) agenda.push_back(entry);
  }
  return agenda;
}

HelpfulActionOrder::HelpfulActionOrder(const GroundTask& task)
    : task_(task), needed_stamp_(task.facts.size(), 0), goal_stamp_(task.facts.size(), 0),
      first_step_stamp_(task.actions.size(), 0) {}

void HelpfulActionOrder::order(const std::vector<int>& goal, int previous_action, Evaluation& e) {
  // Actions that achieve goals of the task itself come first (in Satellite, taking an image before
  // turning away), then actions deleting no goal and no fact a relaxed-plan action needs and keeps,
  // then actions sharing an object with the previous action (in Satellite, going on with the
  // satellite just calibrated rather than turning one whose pointing is still needed: 34
  // evaluations a step on p28 otherwise), then the relaxed plan's first-layer actions, then the
  // other helpful ones, each group in action order (schema order, then bindings).
  // Counter values are no shared objects: every action stepping a counter shares its current
  // value with the one that stepped it there, so choosing items under a counter would always come
  // before combining the items chosen, and hill-climbing would spend every choice while the relaxed
  // plan, which sees neither the counter nor the consumption, turns to a product that cannot be
  // made (issue 23). FF has no such preference.
  ++stamp_;
  for (int g : goal) needed_stamp_[g] = stamp_;
  for (int f : e.kept_preconditions) needed_stamp_[f] = stamp_;
  for (int g : e.goals_one_step_away) goal_stamp_[g] = stamp_;
  for (int a : e.first_step_actions) first_step_stamp_[a] = stamp_;
  auto deletes_needed = [&](int a) {
    for (const GroundEffect& eff : task_.actions[a].effects)
      for (int f : eff.del)
        if (needed_stamp_[f] == stamp_) return true;
    return false;
  };
  auto goals_added = [&](int a) {
    int n = 0;
    for (const GroundEffect& eff : task_.actions[a].effects)
      for (int f : eff.add) n += goal_stamp_[f] == stamp_;
    return n;
  };
  auto shares_object = [&](int a) {
    if (previous_action < 0) return false;
    const std::vector<int>& previous = task_.actions[previous_action].args;
    for (int o : task_.actions[a].args)
      if (!task_.counter_value[o] && std::find(previous.begin(), previous.end(), o) != previous.end()) return true;
    return false;
  };
  struct Keyed { int goals_added; bool harmless, local, in_relaxed_plan; int action; };
  std::vector<Keyed> keyed;
  for (int a : e.preferred)
    keyed.push_back({goals_added(a), !deletes_needed(a), shares_object(a), first_step_stamp_[a] == stamp_, a});
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& x, const Keyed& y) {
    return std::tie(y.goals_added, y.harmless, y.local, y.in_relaxed_plan, x.action) <
           std::tie(x.goals_added, x.harmless, x.local, x.in_relaxed_plan, y.action);
  });
  for (size_t i = 0; i < keyed.size(); ++i) e.preferred[i] = keyed[i].action;
}

SearchResult enforced_hill_climbing(const GroundTask& task, Evaluator& h,
                                    const std::vector<std::vector<int>>& agenda, const Deadline& deadline,
                                    const Progress& progress) {
  SearchResult result;
  // The plan to the best state reached (latest agenda entry, then lowest h), kept when giving up:
  // the fallback search starts from its states.
  std::vector<int> best_plan;
  std::pair<size_t, int> best_progress{0, Evaluation::kInfinity};
  auto give_up = [&](std::string why) {
    result.status = SearchResult::Status::GaveUp;
    result.why_gave_up = std::move(why);
    result.plan = std::move(best_plan);
    return result;
  };
  auto report = [&](const std::string& what, int goal_distance, size_t entry) {
    if (progress)
      progress("EHC: " + what + std::to_string(goal_distance) + " (agenda entry " + std::to_string(entry + 1) + " of " +
               std::to_string(agenda.size()) + "; states evaluated: " + std::to_string(h.evaluations()) + ")");
  };
  StateRegistry registry(static_cast<int>(task.facts.size()));
  const int words = registry.words();
  std::vector<Word> buffer(words);
  bool is_new;
  int current = registry.insert(initial_state(task, words).data(), is_new);
  Evaluation eval;
  HelpfulActionOrder helpful_order(task);
  std::vector<int> added;
  std::vector<int> visited_in(1, -1);  // per state id: the breadth-first search that saw it
  // Per state id: in a region a plateau search exhausted (no better state through helpful
  // actions), for the current agenda entry. Searches from earlier states go around it.
  std::vector<char> exhausted;
  long backtrack_evaluations = 0;
  int bfs_count = 0;
  for (size_t entry = 0; entry < agenda.size(); ++entry) {
    const std::vector<int>& goal = agenda[entry];
    h.evaluate(registry.get(current), goal, added, eval);
    if (eval.h == Evaluation::kInfinity) return give_up("agenda entry " + std::to_string(entry + 1) + " is a dead end");
    report("goal distance ", eval.h, entry);
    helpful_order.order(goal, -1, eval);
    // The states hill-climbing committed to in this entry, each with its h, helpful actions and
    // the plan length that reached it: where it backs up to from an exhausted plateau.
    struct Step { int state, h; std::vector<int> helpful; size_t plan_length; };
    std::vector<Step> path{{current, eval.h, eval.preferred, result.plan.size()}};
    std::fill(exhausted.begin(), exhausted.end(), 0);
    std::vector<char> is_goal(task.facts.size(), 0);
    for (int g : goal) is_goal[g] = 1;
    while (path.back().h > 0) {
      const int current_h = path.back().h;
      current = path.back().state;
      if (std::make_pair(entry, -current_h) > std::make_pair(best_progress.first, -best_progress.second)) {
        best_progress = {entry, current_h};
        best_plan = result.plan;
      }
      // Breadth-first search from current for a state of strictly better h.
      ++bfs_count;
      struct Node { int state, parent, action; std::vector<int> helpful; };
      std::vector<Node> nodes;
      std::deque<int> queue;
      nodes.push_back({current, -1, -1, path.back().helpful});
      queue.push_back(0);
      if (visited_in.size() < registry.size()) visited_in.resize(registry.size() * 2, -1);
      visited_in[current] = bfs_count;
      int found = -1, found_h = 0;
      long plateau_evaluations = 0;
      while (!queue.empty() && found < 0) {
        if (plateau_evaluations > kMaxPlateauEvaluations)
          return give_up("no better state within " + std::to_string(kMaxPlateauEvaluations) + " states of goal distance " +
                         std::to_string(current_h));
        const int node = queue.front();
        queue.pop_front();
        const std::vector<int> helpful = std::move(nodes[node].helpful);
        for (int a : helpful) {
          if (deadline.passed()) { result.status = SearchResult::Status::TimeLimit; return result; }
          const Word* parent_state = registry.get(nodes[node].state);
          apply_action(task.actions[a], parent_state, buffer.data(), words);
          int child = registry.insert(buffer.data(), is_new);
          if (visited_in.size() <= static_cast<size_t>(child)) visited_in.resize(registry.size() * 2, -1);
          if (visited_in[child] == bfs_count) continue;
          visited_in[child] = bfs_count;
          if (static_cast<size_t>(child) < exhausted.size() && exhausted[child]) continue;
          added.clear();
          const Word* child_state = registry.get(child);
          parent_state = registry.get(nodes[node].state);
          for (const GroundEffect& e : task.actions[a].effects)
            for (int f : e.add)
              if (is_goal[f] && has_fact(child_state, f) && !has_fact(parent_state, f)) added.push_back(f);
          h.evaluate(child_state, goal, added, eval);
          ++plateau_evaluations;
          nodes.push_back({child, node, a, {}});
          if (eval.h == Evaluation::kInfinity || eval.deletes_added_goal) continue;
          helpful_order.order(goal, a, eval);
          if (eval.h < current_h) {
            found = static_cast<int>(nodes.size()) - 1;
            found_h = eval.h;
            break;
          }
          nodes.back().helpful = eval.preferred;
          queue.push_back(static_cast<int>(nodes.size()) - 1);
        }
      }
      if (found < 0) {
        // Exhausted: no helpful path from current leads below current_h. Unlike FF, which gives up
        // here, back up to the state before and search on from it around this region: a
        // commitment the relaxation could not see through (a resource used up, an object consumed
        // that was needed twice) is undone. Bounded by kMaxBacktrackEvaluations.
        backtrack_evaluations += plateau_evaluations;
        if (path.size() == 1 || backtrack_evaluations > kMaxBacktrackEvaluations)
          return give_up("every state reachable from goal distance " + std::to_string(current_h) + " is worse");
        if (exhausted.size() < registry.size()) exhausted.resize(registry.size() * 2, 0);
        for (const Node& n : nodes) exhausted[n.state] = 1;
        path.pop_back();
        result.plan.resize(path.back().plan_length);
        report("dead end at goal distance " + std::to_string(current_h) + ", back to goal distance ", path.back().h, entry);
        continue;
      }
      std::vector<int> steps;
      for (int n = found; nodes[n].parent >= 0; n = nodes[n].parent) steps.push_back(nodes[n].action);
      result.plan.insert(result.plan.end(), steps.rbegin(), steps.rend());
      path.push_back({nodes[found].state, found_h, eval.preferred, result.plan.size()});
      added.clear();
      if (found_h > 0) report("goal distance ", found_h, entry);
    }
    current = path.back().state;
  }
  result.status = SearchResult::Status::Solved;
  return result;
}

SearchResult best_first(const GroundTask& task, Evaluator& h, const BestFirstSettings& settings, const Deadline& deadline,
                        size_t memory_limit_bytes, const Progress& progress) {
  SearchResult result;
  StateRegistry registry(static_cast<int>(task.facts.size()));
  const int words = registry.words();
  std::vector<Word> buffer(words);
  bool is_new;
  struct Parent { int state, action, depth; };
  std::vector<Parent> parents;  // per state id
  std::vector<char> expanded;
  // Entries (key, insertion order, state, -1), or (key, insertion order, parent, action) whose
  // successor is made when taken (duplicates_at_expansion): lazy evaluation, the key from the
  // parent's h.
  using Entry = std::tuple<long, long, int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_all, open_preferred;
  long order = 0;
  auto key = [&](int parent_h, int depth) { return settings.heuristic_weight == 0 ? long(parent_h) : long(settings.heuristic_weight) * parent_h + depth; };
  Evaluation eval;
  const std::vector<int> no_added;
  // The initial state and the states along start_plan, each queued by its own h: the search goes
  // on from the deepest of them first, and from the initial state when that leads nowhere.
  std::vector<Word> state = initial_state(task, words);
  int previous = -1;
  for (size_t i = 0; i <= settings.start_plan.size(); ++i) {
    const int action = i == 0 ? -1 : settings.start_plan[i - 1];
    if (action >= 0) {
      apply_action(task.actions[action], state.data(), buffer.data(), words);
      state.swap(buffer);
    }
    const int id = registry.insert(state.data(), is_new);
    if (is_new) {
      parents.push_back({previous, action, previous < 0 ? 0 : parents[previous].depth + 1});
      expanded.push_back(0);
      int seed_h = 0;
      if (!settings.start_plan.empty()) {
        h.evaluate(state.data(), task.goal, no_added, eval);
        seed_h = eval.h;
      }
      if (seed_h != Evaluation::kInfinity) open_all.push({key(seed_h, parents[id].depth), -static_cast<long>(i), id, -1});
    }
    previous = id;
  }
  int best_h = Evaluation::kInfinity, boost = 0;
  bool pick_preferred = false;
  std::vector<char> preferred_mark(task.actions.size(), 0);
  while (!open_all.empty() || !open_preferred.empty()) {
    if (deadline.passed()) { result.status = SearchResult::Status::TimeLimit; return result; }
    // States (bitset, hash slot, parent, expanded flag) and open-list entries.
    const size_t bytes = registry.size() * (registry.words() * sizeof(Word) + 2 * sizeof(int) + sizeof(Parent) + 1) +
                         (open_all.size() + open_preferred.size()) * sizeof(Entry);
    if (memory_limit_bytes && bytes > memory_limit_bytes) { result.status = SearchResult::Status::MemoryLimit; return result; }
    bool from_preferred = !open_preferred.empty() && (open_all.empty() || boost > 0 || pick_preferred);
    pick_preferred = !pick_preferred;
    if (boost > 0 && from_preferred) --boost;
    auto& open = from_preferred ? open_preferred : open_all;
    const int state_or_parent = std::get<2>(open.top()), entry_action = std::get<3>(open.top());
    open.pop();
    int s = state_or_parent;
    if (entry_action >= 0) {
      apply_action(task.actions[entry_action], registry.get(state_or_parent), buffer.data(), words);
      s = registry.insert(buffer.data(), is_new);
      if (is_new) {
        parents.push_back({state_or_parent, entry_action, parents[state_or_parent].depth + 1});
        expanded.push_back(0);
      }
    }
    if (expanded[s]) continue;
    expanded[s] = 1;
    h.evaluate(registry.get(s), task.goal, no_added, eval);
    if (eval.h == 0) {
      for (int t = s; parents[t].state >= 0; t = parents[t].state) result.plan.push_back(parents[t].action);
      std::reverse(result.plan.begin(), result.plan.end());
      result.status = SearchResult::Status::Solved;
      return result;
    }
    if (eval.h == Evaluation::kInfinity) continue;
    if (eval.h < best_h) {
      best_h = eval.h;
      boost += kPreferredBoost;
      if (progress)
        progress("BFS: best goal distance " + std::to_string(best_h) + " at depth " + std::to_string(parents[s].depth) +
                 " (states evaluated: " + std::to_string(h.evaluations()) + ")");
    }
    for (int a : eval.preferred) preferred_mark[a] = 1;
    const int depth = parents[s].depth + 1;
    for (int a : eval.applicable) {
      Entry entry{key(eval.h, depth), order, s, a};
      if (!settings.duplicates_at_expansion) {
        apply_action(task.actions[a], registry.get(s), buffer.data(), words);
        const int child = registry.insert(buffer.data(), is_new);
        if (!is_new) continue;
        parents.push_back({s, a, depth});
        expanded.push_back(0);
        entry = {key(eval.h, depth), order, child, -1};
      }
      open_all.push(entry);
      if (preferred_mark[a]) open_preferred.push(entry);
      ++order;
    }
    for (int a : eval.preferred) preferred_mark[a] = 0;
  }
  result.status = SearchResult::Status::Unsolvable;
  return result;
}

}  // namespace ff
