#include "plan_improvement.h"

#include <map>

#include "state.h"

namespace ff {
namespace {

std::vector<int> remove_loops(const GroundTask& task, const std::vector<int>& plan) {
  const int words = static_cast<int>(task.facts.size() / 64 + 1);
  std::vector<std::vector<Word>> states{initial_state(task, words)};
  for (int a : plan) {
    std::vector<Word> next(words);
    apply_action(task.actions[a], states.back().data(), next.data(), words);
    states.push_back(std::move(next));
  }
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
  const int words = static_cast<int>(task.facts.size() / 64 + 1);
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

}  // namespace

std::vector<int> improve_plan(const GroundTask& task, std::vector<int> plan) {
  plan = remove_loops(task, plan);
  std::vector<int> shorter;
  for (size_t i = 0; i < plan.size();) {
    if (eliminate(task, plan, i, shorter)) plan.swap(shorter);
    else ++i;
  }
  return plan;
}

}  // namespace ff
