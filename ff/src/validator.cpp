#include "ff/validator.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <sstream>
#include <unordered_set>

namespace ff {
namespace {

using pddl::Formula;
using pddl::FormulaKind;
using AtomKey = std::vector<int>;  // predicate, then object indices
struct AtomKeyHash {
  size_t operator()(const AtomKey& k) const {
    size_t h = 1469598103934665603ull;
    for (int x : k) h = (h ^ static_cast<size_t>(x)) * 1099511628211ull;
    return h;
  }
};

// The state while re-simulating: the initial atoms in one sorted array of 64-bit codes and the
// changes since in two hash sets, so that a million static atoms take 8 MB, not a hash node each.
// A code holds the predicate and up to three objects in 16 bits each; a task whose atoms do not
// fit keeps every atom as a key in a hash set.
class State {
 public:
  State(const pddl::Task& task, const std::vector<char>& mentioned) {
    packed_ = task.objects.size() < 0xffff && task.predicates.size() < 0xffff;
    for (const pddl::Predicate& p : task.predicates) packed_ = packed_ && p.arg_types.size() <= 3;
    AtomKey k;
    for (const pddl::Atom& a : task.init) {
      if (!mentioned[a.predicate]) continue;
      k.assign(1, a.predicate);
      k.insert(k.end(), a.args.begin(), a.args.end());
      if (packed_) init_.push_back(code(k));
      else wide_.insert(k);
    }
    std::sort(init_.begin(), init_.end());
  }
  bool contains(const AtomKey& k) const {
    if (!packed_) return wide_.count(k) > 0;
    const uint64_t c = code(k);
    if (added_.count(c)) return true;
    return !deleted_.count(c) && std::binary_search(init_.begin(), init_.end(), c);
  }
  void insert(const AtomKey& k) {
    if (!packed_) { wide_.insert(k); return; }
    const uint64_t c = code(k);
    deleted_.erase(c);
    if (!std::binary_search(init_.begin(), init_.end(), c)) added_.insert(c);
  }
  void erase(const AtomKey& k) {
    if (!packed_) { wide_.erase(k); return; }
    const uint64_t c = code(k);
    added_.erase(c);
    if (std::binary_search(init_.begin(), init_.end(), c)) deleted_.insert(c);
  }

 private:
  static uint64_t code(const AtomKey& k) {
    uint64_t c = 0;
    for (size_t i = 0; i < 4; ++i) c = (c << 16) | (i < k.size() ? static_cast<uint64_t>(k[i]) : 0);
    return c;
  }
  bool packed_ = false;
  std::vector<uint64_t> init_;
  std::unordered_set<uint64_t> added_, deleted_;
  std::unordered_set<AtomKey, AtomKeyHash> wide_;
};

class Simulator {
 public:
  explicit Simulator(const pddl::Task& task) : task_(task) {}

  bool holds(const Formula& f, std::vector<int>& binding, const State& s) const {
    switch (f.kind) {
      case FormulaKind::True: return true;
      case FormulaKind::False: return false;
      case FormulaKind::Atom: {  // looked up through one reused key: no allocation per test
        scratch_.assign(1, f.predicate);
        for (const pddl::Term& t : f.args) scratch_.push_back(value(t, binding));
        return s.contains(scratch_);
      }
      case FormulaKind::Equal: return value(f.args[0], binding) == value(f.args[1], binding);
      case FormulaKind::Not: return !holds(f.children[0], binding, s);
      case FormulaKind::And:
        for (const Formula& c : f.children)
          if (!holds(c, binding, s)) return false;
        return true;
      case FormulaKind::Or:
        for (const Formula& c : f.children)
          if (holds(c, binding, s)) return true;
        return false;
      case FormulaKind::Imply: return !holds(f.children[0], binding, s) || holds(f.children[1], binding, s);
      case FormulaKind::Exists:
      case FormulaKind::Forall: {
        const bool want = f.kind == FormulaKind::Forall;
        bool result = want;
        for_each_binding(f.bound, 0, binding, [&] {
          if (result == want && holds(f.children[0], binding, s) != want) result = !want;
        });
        return result;
      }
    }
    return false;
  }

  // Appends the atoms added to `added` when given.
  void apply(const pddl::Action& a, std::vector<int>& binding, State& s, std::vector<AtomKey>* added = nullptr) const {
    std::vector<AtomKey> adds, dels;
    for (const pddl::Effect& e : a.effects)
      for_each_binding(e.forall, 0, binding, [&] {
        if (holds(e.condition, binding, s)) (e.is_delete ? dels : adds).push_back(key(e.predicate, e.args, binding));
      });
    for (const AtomKey& k : dels) s.erase(k);
    for (const AtomKey& k : adds) s.insert(k);
    if (added) added->insert(added->end(), adds.begin(), adds.end());
  }

  template <class Body>
  void for_each_binding(const std::vector<int>& slots, size_t i, std::vector<int>& binding, const Body& body) const {
    if (i == slots.size()) { body(); return; }
    for (int o = 0; o < static_cast<int>(task_.objects.size()); ++o) {
      if (!task_.object_has_type(o, variables_->at(slots[i]).types)) continue;
      binding[slots[i]] = o;
      for_each_binding(slots, i + 1, binding, body);
    }
  }

  void use_variables(const std::vector<pddl::Variable>& v) { variables_ = &v; }

 private:
  int value(const pddl::Term& t, const std::vector<int>& binding) const { return t.is_variable ? binding[t.index] : t.index; }
  AtomKey key(int predicate, const std::vector<pddl::Term>& args, const std::vector<int>& binding) const {
    AtomKey k{predicate};
    for (const pddl::Term& t : args) k.push_back(value(t, binding));
    return k;
  }
  const pddl::Task& task_;
  const std::vector<pddl::Variable>* variables_ = nullptr;
  mutable AtomKey scratch_;
};

void mark_predicates(const Formula& f, std::vector<char>& mentioned) {
  if (f.kind == FormulaKind::Atom) mentioned[f.predicate] = 1;
  for (const Formula& c : f.children) mark_predicates(c, mentioned);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The action of a step ("ACTION ARG ...", any case) with its parameters bound in `binding`, or
// -1 with the reason in `why`.
int bind_step(const pddl::Task& task, const std::string& step, std::vector<int>& binding, std::string& why) {
  std::istringstream words(lower(step));
  std::string name, word;
  words >> name;
  const int index = task.find_action(name);
  if (index < 0) { why = "unknown action " + quoted(name); return -1; }
  const pddl::Action& a = task.actions[index];
  binding.assign(a.variables.size(), -1);
  int given = 0;
  while (words >> word) {
    if (given >= a.num_parameters) { why = "too many arguments"; return -1; }
    const int o = task.find_object(word);
    if (o < 0) { why = "unknown object " + quoted(word); return -1; }
    if (!task.object_has_type(o, a.variables[given].types)) {
      why = "object " + quoted(word) + " has the wrong type for " + a.variables[given].name;
      return -1;
    }
    binding[given++] = o;
  }
  if (given != a.num_parameters) {
    why = "expects " + std::to_string(a.num_parameters) + " arguments, given " + std::to_string(given);
    return -1;
  }
  return index;
}

std::string step_text(size_t step, const std::string& text) { return "step " + std::to_string(step) + " (" + printable(text) + "): "; }

AtomKey key_of(const pddl::Atom& atom) {
  AtomKey k{atom.predicate};
  k.insert(k.end(), atom.args.begin(), atom.args.end());
  return k;
}

}  // namespace

void apply_prefix(pddl::Task& task, const std::vector<std::string>& prefix, const std::vector<PrefixFact>& facts) {
  for (const PrefixFact& f : facts)
    if (f.after_steps > prefix.size())
      throw Error(Location{}, "a fact is to hold after " + std::to_string(f.after_steps) + " prefix steps, and the prefix has " +
                                  std::to_string(prefix.size()));
  Simulator sim(task);
  State state(task, std::vector<char>(task.predicates.size(), 1));
  std::vector<AtomKey> added;  // in the order they were added: the new initial state keeps the order of atoms
  auto add_facts = [&](size_t after_steps) {
    for (const PrefixFact& f : facts)
      if (f.after_steps == after_steps) {
        state.insert(key_of(f.atom));
        added.push_back(key_of(f.atom));
      }
  };
  add_facts(0);
  std::vector<int> binding;
  std::string why;
  for (size_t step = 0; step < prefix.size(); ++step) {
    const int index = bind_step(task, prefix[step], binding, why);
    if (index < 0) throw Error(Location{}, "prefix " + step_text(step, prefix[step]) + why);
    const pddl::Action& a = task.actions[index];
    sim.use_variables(a.variables);
    if (!sim.holds(a.precondition, binding, state))
      throw Error(Location{}, "prefix " + step_text(step, prefix[step]) + "precondition does not hold");
    sim.apply(a, binding, state, &added);
    add_facts(step + 1);
  }
  std::vector<pddl::Atom> init;
  std::set<AtomKey> kept;
  auto keep = [&](const AtomKey& k) {
    if (state.contains(k) && kept.insert(k).second) init.push_back({k[0], std::vector<int>(k.begin() + 1, k.end())});
  };
  for (const pddl::Atom& atom : task.init) keep(key_of(atom));
  for (const AtomKey& k : added) keep(k);
  task.init = std::move(init);
}

Validation validate_plan(const pddl::Task& task, const std::vector<std::string>& plan) {
  Simulator sim(task);
  // Only atoms of predicates an action or the goal mentions can matter: a large table of init
  // atoms no formula reads is not copied.
  std::vector<char> mentioned(task.predicates.size(), 0);
  mark_predicates(task.goal, mentioned);
  for (const pddl::Action& a : task.actions) {
    mark_predicates(a.precondition, mentioned);
    for (const pddl::Effect& e : a.effects) {
      mentioned[e.predicate] = 1;
      mark_predicates(e.condition, mentioned);
    }
  }
  State state(task, mentioned);
  std::vector<int> binding;
  std::string why;
  for (size_t step = 0; step < plan.size(); ++step) {
    const int index = bind_step(task, plan[step], binding, why);
    if (index < 0) return {false, step_text(step, plan[step]) + why};
    const pddl::Action& a = task.actions[index];
    sim.use_variables(a.variables);
    if (!sim.holds(a.precondition, binding, state)) return {false, step_text(step, plan[step]) + "precondition does not hold"};
    sim.apply(a, binding, state);
  }
  binding.assign(task.goal_variables.size(), -1);
  sim.use_variables(task.goal_variables);
  if (!sim.holds(task.goal, binding, state)) return {false, "goal does not hold after the last step"};
  return {true, "plan valid"};
}

}  // namespace ff
