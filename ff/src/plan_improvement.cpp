#include "plan_improvement.h"

#include <algorithm>
#include <map>

#include "state.h"

namespace ff {
namespace {

// The states a plan goes through, the initial one first.
std::vector<std::vector<Word>> trace(const GroundTask& task, const std::vector<int>& plan) {
  const int words = state_words(task.facts.size());
  std::vector<std::vector<Word>> states{initial_state(task, words)};
  for (int a : plan) {
    std::vector<Word> next(words);
    apply_action(task.actions[a], states.back().data(), next.data(), words);
    states.push_back(std::move(next));
  }
  return states;
}

std::vector<int> remove_loops(const GroundTask& task, const std::vector<int>& plan) {
  const std::vector<std::vector<Word>> states = trace(task, plan);
  // Last occurrence of every state; jump from each state to its last occurrence.
  std::map<std::vector<Word>, size_t> last;
  for (size_t i = 0; i < states.size(); ++i) last[states[i]] = i;
  std::vector<int> result;
  for (size_t i = last[states[0]]; i < plan.size(); i = last[states[i + 1]]) result.push_back(plan[i]);
  return result;
}

// Plan with action `skip` removed, and every later action that is then inapplicable; empty
// optional-like flag when the goal no longer holds.
bool eliminate(const GroundTask& task, const std::vector<int>& plan, size_t skip, std::vector<int>& out) {
  const int words = state_words(task.facts.size());
  std::vector<Word> state = initial_state(task, words), next(words);
  out.clear();
  for (size_t i = 0; i < plan.size(); ++i) {
    if (i == skip) continue;
    const GroundAction& a = task.actions[plan[i]];
    if (i > skip && !holds_all(state.data(), a.pre)) continue;
    apply_action(a, state.data(), next.data(), words);
    state.swap(next);
    out.push_back(plan[i]);
  }
  return holds_all(state.data(), task.goal);
}

// Runs of 2 to kShortcutWindow consecutive actions replaced by one action leading to the same
// state (Miconic: up f0 f1, up f1 f2 -> up f0 f2). The rest of the plan is untouched, so it stays
// valid. Candidates are the actions adding a fact the run adds.
constexpr size_t kShortcutWindow = 8;

std::vector<int> shortcut(const GroundTask& task, std::vector<int> plan) {
  const int words = state_words(task.facts.size());
  const std::vector<std::vector<int>> achievers = actions_by_fact(task, false);
  std::vector<std::vector<Word>> states = trace(task, plan);
  std::vector<Word> next(words);
  // One action from `from` to exactly `to`, or -1.
  auto single_step = [&](const std::vector<Word>& from, const std::vector<Word>& to) {
    int added = -1;
    for (int w = 0; w < words && added < 0; ++w)
      if (Word bits = to[w] & ~from[w]) added = w * 64 + __builtin_ctzll(bits);
    if (added < 0) return -1;
    for (int a : achievers[added]) {
      if (!holds_all(from.data(), task.actions[a].pre)) continue;
      apply_action(task.actions[a], from.data(), next.data(), words);
      if (std::equal(next.begin(), next.end(), to.begin())) return a;
    }
    return -1;
  };
  for (size_t i = 0; i + 2 <= plan.size(); ++i) {
    for (size_t j = std::min(plan.size(), i + kShortcutWindow); j >= i + 2; --j) {
      const int a = single_step(states[i], states[j]);
      if (a < 0) continue;
      plan.erase(plan.begin() + i + 1, plan.begin() + j);
      plan[i] = a;
      states.erase(states.begin() + i + 1, states.begin() + j);
      break;
    }
  }
  return plan;
}

}  // namespace

std::vector<int> improve_plan(const GroundTask& task, std::vector<int> plan) {
  plan = shortcut(task, remove_loops(task, plan));
  std::vector<int> shorter;
  for (size_t i = 0; i < plan.size();) {
    if (eliminate(task, plan, i, shorter)) plan.swap(shorter);
    else ++i;
  }
  return plan;
}

}  // namespace ff
