// Grounding: lifted PDDL task -> propositional task with conditional effects.
// Stages: binding enumeration (types, static literals, equality), instantiation into negation
// normal form with statics evaluated, DNF split, relaxed reachability, negation compilation,
// backward relevance, renumbering.
#include <algorithm>
#include <sstream>
#include <cctype>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "ff/limits.h"
#include "ff/task.h"
#include "normal_form.h"

namespace ff {
namespace {

using pddl::Formula;
using pddl::FormulaKind;
using pddl::Term;
using namespace grounding;

struct IntVectorHash {
  size_t operator()(const std::vector<int>& v) const {
    size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<size_t>(x)) * 1099511628211ull;
    return h;
  }
};

// A ground action before reachability analysis: literals over atom ids.
struct Candidate {
  int schema;
  std::vector<int> args;
  Conjunction pre;
  struct Effect {
    Conjunction condition;
    std::vector<int> add, del;
  };
  std::vector<Effect> effects;
};

class Grounder {
 public:
  Grounder(const pddl::Task& task, Budget* budget, const std::vector<std::string>& excluded, const std::vector<std::string>& allowed)
      : task_(task), budget_(budget), transient_{budget}, static_true_(task.init), excluded_(normalised(excluded)),
        allowed_(normalised(allowed)) {
    fluent_.assign(task.predicates.size(), false);
    for (const auto& a : task.actions) {
      literal_precondition_.push_back(is_conjunction_of_literals(a.precondition));
      unconditional_effects_.push_back(std::all_of(a.effects.begin(), a.effects.end(), [](const pddl::Effect& e) {
        return e.condition.kind == FormulaKind::True;
      }));
    }
    reached_by_predicate_.assign(task.predicates.size(), 0);
    for (const auto& a : task.actions)
      for (const auto& e : a.effects) fluent_[e.predicate] = true;
    static_true_.reserve(task.init.size());
    charge(task.init.size() * 2 * sizeof(int));
    for (size_t i = 0; i < task.init.size(); ++i) {
      const pddl::Atom& atom = task.init[i];
      if (fluent_[atom.predicate]) init_atoms_.push_back(atom_id(atom.predicate, atom.args));
      else {
        charge(atom.args.size() * sizeof(int));  // its static-index entries
        static_true_.insert(static_cast<int>(i));
        for (size_t p = 0; p < atom.args.size(); ++p) static_index_[index_key(atom.predicate, p, atom.args)].push_back(atom.args[p]);
      }
    }
  }

  // Rounds of enumeration: bindings whose positive fluent preconditions are reached so far; each
  // round's candidates join an incremental relaxed reachability analysis. Stops when a round
  // reaches no new atom.
  GroundTask run() {
    grow_atom_tables();
    for (int a : init_atoms_) reach(a);
    propagate();
    for (size_t reached = init_atoms_.size();;) {
      for (int s = 0; s < static_cast<int>(task_.actions.size()); ++s) ground_schema(s);
      add_new_candidates();
      if (reached_count_ == reached) break;
      reached = reached_count_;
    }
    ground_goal();
    add_new_candidates();
    drop_unfired_effects();
    GroundTask g = assemble();
    g.counter_value = counter_values();
    return g;
  }

 private:
  static std::vector<int> key(int predicate, const std::vector<int>& args) {
    std::vector<int> k;
    k.reserve(args.size() + 1);
    k.push_back(predicate);
    k.insert(k.end(), args.begin(), args.end());
    return k;
  }

  // Static literals, (in)equalities and positive fluent atoms of the precondition's top-level
  // conjunction over parameters: checked as soon as their last parameter is bound, to prune the
  // enumeration early (fluent atoms against the atoms reached so far).
  struct StaticCheck {
    const Formula* formula;
    bool negated;
    int last_parameter;
  };

  // Key of the static atoms of `predicate` that agree with args everywhere but at `position`.
  static std::vector<int> index_key(int predicate, size_t position, const std::vector<int>& args) {
    std::vector<int> k{predicate, static_cast<int>(position)};
    for (size_t i = 0; i < args.size(); ++i)
      if (i != position) k.push_back(args[i]);
    return k;
  }

  // The objects parameter i can take: from the static index when a positive static atom binds it
  // last (once), else every object of its type.
  const std::vector<int>* candidates_for(const pddl::Action& a, int i, const std::vector<int>& binding,
                                         const std::vector<const StaticCheck*>& checks) {
    static const std::vector<int> kNone;
    for (const StaticCheck* c : checks) {
      const Formula& f = *c->formula;
      if (c->negated || f.kind != FormulaKind::Atom || fluent_[f.predicate]) continue;
      size_t position = f.args.size(), occurrences = 0;
      index_scratch_.assign({f.predicate, 0});  // index_key's layout, built without allocating
      for (size_t k = 0; k < f.args.size(); ++k) {
        if (f.args[k].is_variable && f.args[k].index == i) { position = k; ++occurrences; }
        else index_scratch_.push_back(resolve(f.args[k], binding));
      }
      if (occurrences != 1) continue;
      index_scratch_[1] = static_cast<int>(position);
      auto it = static_index_.find(index_scratch_);
      return it == static_index_.end() ? &kNone : &it->second;
    }
    return &objects_of(a.variables[i]);
  }

  int atom_id(int predicate, const std::vector<int>& args) { return atom_id(key(predicate, args)); }

  // Id of the atom with key (predicate, args...); the key is copied only when the atom is new.
  int atom_id(const std::vector<int>& atom_key) {
    auto it = atom_ids_.find(atom_key);
    if (it != atom_ids_.end()) return it->second;
    charge(sizeof(pddl::Atom) + 96 + 2 * atom_key.size() * sizeof(int));  // the atom, its hash-map node and key
    atoms_.push_back({atom_key[0], std::vector<int>(atom_key.begin() + 1, atom_key.end())});
    return atom_ids_.emplace(atom_key, static_cast<int>(atoms_.size()) - 1).first->second;
  }

  // The key of atom f under binding, built in scratch_key_ without allocating (the hot loops).
  const std::vector<int>& scratch_key(int predicate, const std::vector<Term>& args, const std::vector<int>& binding) {
    scratch_key_.clear();
    scratch_key_.push_back(predicate);
    for (const Term& t : args) scratch_key_.push_back(resolve(t, binding));
    return scratch_key_;
  }

  int resolve(const Term& t, const std::vector<int>& binding) const {
    return t.is_variable ? binding[t.index] : t.index;
  }

  const std::vector<int>& objects_of(const pddl::Variable& v) {
    auto it = objects_by_types_.find(v.types);
    if (it == objects_by_types_.end()) it = objects_by_types_.emplace(v.types, task_.objects_of(v.types)).first;
    return it->second;
  }

  NNF instantiate(const Formula& f, std::vector<int>& binding, const std::vector<pddl::Variable>& vars, bool negated) {
    transient_.charge(sizeof(NNF));
    NNF result;
    switch (f.kind) {
      case FormulaKind::True:
      case FormulaKind::False:
        result.kind = ((f.kind == FormulaKind::True) != negated) ? NNF::True : NNF::False;
        return result;
      case FormulaKind::Equal: {
        bool equal = resolve(f.args[0], binding) == resolve(f.args[1], binding);
        result.kind = (equal != negated) ? NNF::True : NNF::False;
        return result;
      }
      case FormulaKind::Atom: {
        const std::vector<int>& atom_key = scratch_key(f.predicate, f.args, binding);
        if (!fluent_[f.predicate]) {
          bool holds = static_true_.contains(atom_key);
          result.kind = (holds != negated) ? NNF::True : NNF::False;
        } else {
          result.kind = NNF::Lit;
          result.literal = {atom_id(atom_key), !negated};
        }
        return result;
      }
      case FormulaKind::Not:
        return instantiate(f.children[0], binding, vars, !negated);
      case FormulaKind::And:
      case FormulaKind::Or: {
        std::vector<NNF> children;
        for (const Formula& c : f.children) children.push_back(instantiate(c, binding, vars, negated));
        bool conjunction = (f.kind == FormulaKind::And) != negated;
        return make_junction(conjunction ? NNF::And : NNF::Or, std::move(children));
      }
      case FormulaKind::Imply: {  // a -> b  ==  not a or b
        std::vector<NNF> children;
        children.push_back(instantiate(f.children[0], binding, vars, !negated));
        children.push_back(instantiate(f.children[1], binding, vars, negated));
        return make_junction(negated ? NNF::And : NNF::Or, std::move(children));
      }
      case FormulaKind::Exists:
      case FormulaKind::Forall: {
        bool conjunction = (f.kind == FormulaKind::Forall) != negated;
        std::vector<NNF> children;
        expand(f.bound, 0, binding, vars, [&] { children.push_back(instantiate(f.children[0], binding, vars, negated)); });
        return make_junction(conjunction ? NNF::And : NNF::Or, std::move(children));
      }
    }
    return result;
  }

  // Calls body for every binding of the given variable slots to objects of their types.
  template <class Body>
  void expand(const std::vector<int>& slots, size_t i, std::vector<int>& binding,
              const std::vector<pddl::Variable>& vars, const Body& body) {
    if (i == slots.size()) { body(); return; }
    for (int o : objects_of(vars[slots[i]])) {
      binding[slots[i]] = o;
      expand(slots, i + 1, binding, vars, body);
    }
    binding[slots[i]] = -1;
  }

  void collect_checks(const Formula& f, bool negated, int num_parameters, std::vector<StaticCheck>& out) {
    if (f.kind == FormulaKind::And && !negated) {
      for (const Formula& c : f.children) collect_checks(c, false, num_parameters, out);
      return;
    }
    if (f.kind == FormulaKind::Not) { collect_checks(f.children[0], !negated, num_parameters, out); return; }
    bool checkable = f.kind == FormulaKind::Equal || (f.kind == FormulaKind::Atom && (!fluent_[f.predicate] || !negated));
    if (!checkable) return;
    int last = -1;
    for (const Term& t : f.args) {
      if (t.is_variable && t.index >= num_parameters) return;
      if (t.is_variable) last = std::max(last, t.index);
    }
    out.push_back({&f, negated, last});
  }

  bool check_holds(const StaticCheck& c, const std::vector<int>& binding) {
    bool holds;
    if (c.formula->kind == FormulaKind::Equal) {
      holds = resolve(c.formula->args[0], binding) == resolve(c.formula->args[1], binding);
    } else {
      const std::vector<int>& atom_key = scratch_key(c.formula->predicate, c.formula->args, binding);
      if (fluent_[c.formula->predicate]) {
        auto it = atom_ids_.find(atom_key);
        holds = it != atom_ids_.end() && it->second < static_cast<int>(reached_.size()) && reached_[it->second];
      } else {
        holds = static_true_.contains(atom_key);
      }
    }
    return holds != c.negated;
  }

  // Predicates of the positive fluent atoms a precondition's top-level conjunction requires.
  void required_fluents(const Formula& f, std::vector<int>& out) const {
    if (f.kind == FormulaKind::And)
      for (const Formula& c : f.children) required_fluents(c, out);
    else if (f.kind == FormulaKind::Atom && fluent_[f.predicate])
      out.push_back(f.predicate);
  }

  void ground_schema(int s) {
    const pddl::Action& a = task_.actions[s];
    // A later round finds new bindings only if a required fluent predicate gained atoms.
    std::vector<int> required;
    required_fluents(a.precondition, required);
    schema_seen_.resize(task_.actions.size());
    if (!schema_seen_[s].empty() && !required.empty() &&
        std::none_of(required.begin(), required.end(), [&](int p) { return reached_by_predicate_[p] > schema_seen_[s][p]; }))
      return;
    schema_seen_[s] = reached_by_predicate_;
    std::vector<StaticCheck> checks;
    collect_checks(a.precondition, false, a.num_parameters, checks);
    std::vector<std::vector<const StaticCheck*>> checks_at(a.num_parameters + 1);
    for (const StaticCheck& c : checks) checks_at[c.last_parameter + 1].push_back(&c);
    std::vector<int> binding(a.variables.size(), -1);
    for (const StaticCheck* c : checks_at[0])
      if (!check_holds(*c, binding)) return;
    bind_parameter(s, 0, binding, checks_at);
  }

  void bind_parameter(int s, int i, std::vector<int>& binding, const std::vector<std::vector<const StaticCheck*>>& checks_at) {
    const pddl::Action& a = task_.actions[s];
    if (i == a.num_parameters) {
      index_scratch_.assign({s});
      index_scratch_.insert(index_scratch_.end(), binding.begin(), binding.begin() + a.num_parameters);
      if (seen_bindings_.insert(index_scratch_).second) {
        charge(64 + index_scratch_.size() * sizeof(int));  // the hash-set node and key
        instantiate_action(s, binding);
        transient_.release();
      }
      return;
    }
    const std::vector<int>& typed = objects_of(a.variables[i]);
    const std::vector<int>* domain = candidates_for(a, i, binding, checks_at[i + 1]);
    for (int o : *domain) {
      tick();
      if (domain != &typed && !task_.object_has_type(o, a.variables[i].types)) continue;
      binding[i] = o;
      bool ok = true;
      for (const StaticCheck* c : checks_at[i + 1])
        if (!check_holds(*c, binding)) { ok = false; break; }
      if (ok) bind_parameter(s, i + 1, binding, checks_at);
    }
    binding[i] = -1;
  }

  // A precondition that is a conjunction of literals (STRIPS, most IPC domains) needs no NNF tree
  // and no DNF: its literals are collected directly. Same atoms, created in the same order.
  static bool is_conjunction_of_literals(const Formula& f) {
    switch (f.kind) {
      case FormulaKind::True:
      case FormulaKind::Atom:
      case FormulaKind::Equal: return true;
      case FormulaKind::Not: return f.children[0].kind == FormulaKind::Atom || f.children[0].kind == FormulaKind::Equal;
      case FormulaKind::And: return std::all_of(f.children.begin(), f.children.end(), is_conjunction_of_literals);
      default: return false;
    }
  }

  // Appends the fluent literals of a conjunction of literals; false when a static one fails.
  bool collect_literals(const Formula& f, const std::vector<int>& binding, bool negated, Conjunction& out) {
    switch (f.kind) {
      case FormulaKind::Equal:
        return (resolve(f.args[0], binding) == resolve(f.args[1], binding)) != negated;
      case FormulaKind::Atom: {
        const std::vector<int>& atom_key = scratch_key(f.predicate, f.args, binding);
        if (!fluent_[f.predicate]) return (static_true_.contains(atom_key)) != negated;
        out.push_back({atom_id(atom_key), !negated});
        return true;
      }
      case FormulaKind::Not: return collect_literals(f.children[0], binding, !negated, out);
      case FormulaKind::And: {
        bool holds = true;  // every child is visited, so atoms are numbered as by instantiate()
        for (const Formula& c : f.children) holds = collect_literals(c, binding, negated, out) && holds;
        return holds;
      }
      default: return true;
    }
  }

  std::vector<Conjunction> precondition_dnf(int s, std::vector<int>& binding) {
    const pddl::Action& a = task_.actions[s];
    if (!literal_precondition_[s]) return to_dnf(instantiate(a.precondition, binding, a.variables, false), a.precondition.where, transient_);
    Conjunction literals;
    if (!collect_literals(a.precondition, binding, false, literals)) return {};
    std::sort(literals.begin(), literals.end());
    literals.erase(std::unique(literals.begin(), literals.end()), literals.end());
    for (size_t i = 1; i < literals.size(); ++i)
      if (literals[i].atom == literals[i - 1].atom) return {};  // p and not p
    return {std::move(literals)};
  }

  static void sort_unique(std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  void instantiate_action(int s, std::vector<int>& binding) {
    const pddl::Action& a = task_.actions[s];
    std::vector<Conjunction> pres = precondition_dnf(s, binding);
    if (pres.empty()) return;
    std::vector<int> args(binding.begin(), binding.begin() + a.num_parameters);
    if (unconditional_effects_[s]) {  // one effect, no conditions to group by
      Candidate::Effect effect;
      for (const pddl::Effect& e : a.effects)
        expand(e.forall, 0, binding, a.variables, [&] {
          (e.is_delete ? effect.del : effect.add).push_back(atom_id(scratch_key(e.predicate, e.args, binding)));
        });
      sort_unique(effect.add);
      sort_unique(effect.del);
      for (Conjunction& pre : pres) {
        candidates_.push_back({s, args, std::move(pre), {}});
        if (!effect.add.empty() || !effect.del.empty()) candidates_.back().effects.push_back(effect);
        charge_candidate(candidates_.back());
      }
      return;
    }
    // Effects grouped by condition; each condition disjunct becomes its own conditional effect.
    std::map<Conjunction, Candidate::Effect> by_condition;
    for (const pddl::Effect& e : a.effects) {
      expand(e.forall, 0, binding, a.variables, [&] {
        std::vector<Conjunction> conditions = to_dnf(instantiate(e.condition, binding, a.variables, false), e.where, transient_);
        if (conditions.empty()) return;
        int atom = atom_id(scratch_key(e.predicate, e.args, binding));
        for (Conjunction& c : conditions) {
          Candidate::Effect& target = by_condition[c];
          (e.is_delete ? target.del : target.add).push_back(atom);
        }
      });
    }
    for (Conjunction& pre : pres) {
      Candidate c{s, args, pre, {}};
      std::map<Conjunction, Candidate::Effect> effects;
      for (const auto& [condition, effect] : by_condition) {
        Conjunction remaining;  // condition literals not already implied by the precondition
        bool possible = true;
        for (const Literal& l : condition) {
          if (std::binary_search(pre.begin(), pre.end(), l)) continue;
          if (std::binary_search(pre.begin(), pre.end(), Literal{l.atom, !l.positive})) { possible = false; break; }
          remaining.push_back(l);
        }
        if (!possible) continue;
        Candidate::Effect& target = effects[remaining];
        target.condition = remaining;
        target.add.insert(target.add.end(), effect.add.begin(), effect.add.end());
        target.del.insert(target.del.end(), effect.del.begin(), effect.del.end());
      }
      for (auto& [condition, effect] : effects) {
        sort_unique(effect.add);
        sort_unique(effect.del);
        c.effects.push_back(std::move(effect));  // std::map order puts the empty condition first
      }
      candidates_.push_back(std::move(c));
      charge_candidate(candidates_.back());
    }
  }

  void charge(size_t bytes) {
    if (budget_) budget_->charge(bytes, "grounding");
  }
  void tick() {
    if (budget_) budget_->tick("grounding");
  }

  // A candidate and, later, its ground action and the reachability counters: about three times
  // its lists.
  void charge_candidate(const Candidate& c) {
    size_t ints = c.args.size() + 2 * c.pre.size();
    for (const Candidate::Effect& e : c.effects) ints += 2 * e.condition.size() + e.add.size() + e.del.size();
    charge(3 * (sizeof(Candidate) + sizeof(GroundAction) + c.effects.size() * 96 + ints * sizeof(int)));
  }

  void ground_goal() {
    std::vector<int> binding(task_.goal_variables.size(), -1);
    goal_dnf_ = to_dnf(instantiate(task_.goal, binding, task_.goal_variables, false), task_.goal.where, transient_);
    transient_.release();
    // Each disjunct of a disjunctive goal becomes an artificial action achieving one goal fact.
    if (goal_dnf_.size() > 1) {
      goal_atom_ = atom_id(-1, {});
      for (const Conjunction& d : goal_dnf_) candidates_.push_back({-1, {}, d, {{{}, {goal_atom_}, {}}}});
    }
  }

  // Relaxed reachability, incremental: precondition and effect-condition counters over the
  // positive literals (negative ones are taken as reachable), woken by the atoms they wait for.
  void grow_atom_tables() {
    reached_.resize(atoms_.size(), 0);
    waiting_.resize(atoms_.size());
  }

  void reach(int atom) {
    if (reached_[atom]) return;
    reached_[atom] = 1;
    ++reached_count_;
    if (atoms_[atom].predicate >= 0) ++reached_by_predicate_[atoms_[atom].predicate];
    queue_.push_back(atom);
  }

  // Counts the unreached positive literals of c and makes each wake (candidate, effect) up.
  int missing(const Conjunction& c, int candidate, int effect) {
    int count = 0;
    for (const Literal& l : c)
      if (l.positive && !reached_[l.atom]) {
        waiting_[l.atom].push_back({candidate, effect});
        ++count;
      }
    return count;
  }

  void fire(int candidate, int effect) {
    fired_[candidate][effect] = 1;
    for (int atom : candidates_[candidate].effects[effect].add) reach(atom);
  }

  void make_reachable(int candidate) {
    reachable_[candidate] = 1;
    const Candidate& c = candidates_[candidate];
    for (int k = 0; k < static_cast<int>(c.effects.size()); ++k)
      if ((effect_missing_[candidate][k] = missing(c.effects[k].condition, candidate, k)) == 0) fire(candidate, k);
  }

  void add_new_candidates() {
    grow_atom_tables();
    for (int i = static_cast<int>(reachable_.size()); i < static_cast<int>(candidates_.size()); ++i) {
      tick();
      reachable_.push_back(0);
      fired_.emplace_back(candidates_[i].effects.size(), 0);
      effect_missing_.emplace_back(candidates_[i].effects.size(), 0);
      pre_missing_.push_back(missing(candidates_[i].pre, i, -1));
      if (pre_missing_[i] == 0) make_reachable(i);
    }
    propagate();
  }

  void propagate() {
    while (!queue_.empty()) {
      const int atom = queue_.back();
      queue_.pop_back();
      for (size_t w = 0; w < waiting_[atom].size(); ++w) {
        tick();
        const auto [candidate, effect] = waiting_[atom][w];
        if (effect < 0) {
          if (--pre_missing_[candidate] == 0) make_reachable(candidate);
        } else if (--effect_missing_[candidate][effect] == 0) {
          fire(candidate, effect);
        }
      }
      waiting_[atom].clear();
    }
  }

  void drop_unfired_effects() {
    for (size_t i = 0; i < candidates_.size(); ++i) {
      if (!reachable_[i]) continue;
      auto& effects = candidates_[i].effects;
      std::vector<Candidate::Effect> kept;
      for (size_t k = 0; k < effects.size(); ++k)
        if (fired_[i][k]) kept.push_back(std::move(effects[k]));
      effects = std::move(kept);
    }
  }

  std::string atom_name(int atom) const {
    const pddl::Atom& a = atoms_[atom];
    if (a.predicate < 0) return "(GOAL-REACHED)";
    std::string name = "(" + task_.predicates[a.predicate].name;
    for (int o : a.args) name += " " + task_.objects[o].name;
    return upper(name + ")");
  }

  // "pick  tiago RedCan" -> "PICK TIAGO REDCAN": ground action names as they are printed.
  static std::vector<std::string> normalised(const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const std::string& name : names) {
      std::istringstream words(name);
      std::string word, joined;
      while (words >> word) joined += (joined.empty() ? "" : " ") + upper(word);
      if (!joined.empty()) out.push_back(joined);
    }
    return out;
  }

  static std::string upper(std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s;
  }

  // Objects of static binary relations that order their objects in one line (see GroundTask).
  std::vector<char> counter_values() const {
    std::vector<char> value(task_.objects.size(), 0);
    const int n = static_cast<int>(task_.objects.size());
    // Atoms per static binary predicate, counted (not collected: an init of millions of atoms would
    // hold as many pointers); a predicate with fewer than two is skipped without a scan.
    std::vector<size_t> count(task_.predicates.size(), 0);
    for (const pddl::Atom& atom : task_.init)
      if (!fluent_[atom.predicate] && atom.args.size() == 2) ++count[atom.predicate];
    for (int p = 0; p < static_cast<int>(task_.predicates.size()); ++p) {
      if (count[p] < 2) continue;
      std::vector<int> successor(n, -1), predecessor(n, -1);
      int pairs = 0;
      bool line = true;
      for (const pddl::Atom& atom : task_.init) {
        if (atom.predicate != p) continue;
        const int a = atom.args[0], b = atom.args[1];
        if (a == b || (successor[a] >= 0 && successor[a] != b) || (predecessor[b] >= 0 && predecessor[b] != a)) { line = false; break; }
        pairs += successor[a] < 0;
        successor[a] = b;
        predecessor[b] = a;
      }
      if (!line || pairs < 2) continue;
      // One line: the walk from its only first object (no predecessor) covers every pair, so there
      // is no cycle and no second line (Rovers' (store_of s r) pairs stores with rovers).
      int firsts = 0, covered = 0;
      for (int first = 0; first < n; ++first)
        if (predecessor[first] < 0 && successor[first] >= 0) {
          ++firsts;
          for (int o = first; successor[o] >= 0; o = successor[o]) ++covered;
        }
      if (firsts != 1 || covered != pairs) continue;
      for (int o = 0; o < n; ++o)
        if (successor[o] >= 0 || predecessor[o] >= 0) value[o] = 1;
    }
    return value;
  }

  GroundTask assemble() {
    GroundTask g;
    std::vector<char> in_init(atoms_.size(), 0);
    for (int a : init_atoms_) in_init[a] = 1;

    // Facts: a positive and, where some condition needs it, a complementary fact per atom.
    // Unreached atoms are false forever: their positive literals make a condition impossible,
    // their negative ones always hold.
    std::vector<int> pos_fact(atoms_.size(), -1), neg_fact(atoms_.size(), -1);
    std::vector<int> atom_of_positive_fact;  // -1 for complementary facts
    auto fact_for = [&](const Literal& l) -> int {
      std::vector<int>& table = l.positive ? pos_fact : neg_fact;
      if (table[l.atom] < 0) {
        table[l.atom] = static_cast<int>(g.facts.size());
        atom_of_positive_fact.push_back(l.positive ? l.atom : -1);
        g.facts.push_back(l.positive ? atom_name(l.atom) : "(NOT " + atom_name(l.atom) + ")");
      }
      return table[l.atom];
    };
    // Returns false when the conjunction can never hold; else appends its facts.
    auto translate = [&](const Conjunction& c, std::vector<int>& out) {
      for (const Literal& l : c) {
        if (!reached_[l.atom]) {
          if (l.positive) return false;
          continue;
        }
        out.push_back(fact_for(l));
      }
      return true;
    };

    if (goal_dnf_.empty()) g.goal_status = GroundTask::GoalStatus::TriviallyFalse;
    else if (goal_dnf_.size() == 1 && goal_dnf_[0].empty()) g.goal_status = GroundTask::GoalStatus::TriviallyTrue;
    if (g.goal_status != GroundTask::GoalStatus::Normal) return g;
    if (goal_dnf_.size() > 1) {
      if (reached_[goal_atom_]) g.goal.push_back(fact_for({goal_atom_, true}));
      else g.goal_status = GroundTask::GoalStatus::TriviallyFalse;
    } else if (!translate(goal_dnf_[0], g.goal)) {
      g.goal_status = GroundTask::GoalStatus::TriviallyFalse;
    }
    if (g.goal_status != GroundTask::GoalStatus::Normal) return g;

    std::vector<GroundAction> actions;
    actions.reserve(candidates_.size());
    for (size_t i = 0; i < candidates_.size(); ++i) {
      tick();
      if (!reachable_[i]) continue;
      const Candidate& c = candidates_[i];
      GroundAction a;
      a.schema = c.schema;
      a.args = c.args;
      if (!translate(c.pre, a.pre)) continue;
      for (const Candidate::Effect& e : c.effects) {
        GroundEffect ge;
        if (!translate(e.condition, ge.condition)) continue;
        for (int atom : e.add) ge.add.push_back(fact_for({atom, true}));
        for (int atom : e.del) {
          if (!reached_[atom]) continue;
          ge.del.push_back(fact_for({atom, true}));
        }
        a.effects.push_back(std::move(ge));
      }
      actions.push_back(std::move(a));
    }
    // PDDL applies adds after deletes: an atom an action both deletes and adds (drive ?from ?to
    // with ?from = ?to) stays true. Such a delete is dropped whenever the add fires with it (its
    // condition implies the add's), else the complementary fact below would hold next to the atom.
    for (GroundAction& a : actions) {
      for (GroundEffect& e : a.effects) std::sort(e.condition.begin(), e.condition.end());
      for (GroundEffect& d : a.effects)
        d.del.erase(std::remove_if(d.del.begin(), d.del.end(), [&](int f) {
          return std::any_of(a.effects.begin(), a.effects.end(), [&](const GroundEffect& e) {
            return std::find(e.add.begin(), e.add.end(), f) != e.add.end() &&
                   std::includes(d.condition.begin(), d.condition.end(), e.condition.begin(), e.condition.end());
          });
        }), d.del.end());
    }
    // Complementary facts follow their atoms: adding p deletes (not p) and vice versa.
    // Facts created here (a complementary fact no condition needs) are pruned as irrelevant below.
    for (GroundAction& a : actions) {
      if (a.effects.size() >= 2) {  // one effect no longer both adds and deletes an atom (above)
        std::vector<int> added, deleted, both;
        for (const GroundEffect& e : a.effects) {
          added.insert(added.end(), e.add.begin(), e.add.end());
          deleted.insert(deleted.end(), e.del.begin(), e.del.end());
        }
        sort_unique(added);
        sort_unique(deleted);
        std::set_intersection(added.begin(), added.end(), deleted.begin(), deleted.end(), std::back_inserter(both));
        for (int f : both)
          if (neg_fact[atom_of_positive_fact[f]] >= 0) a.complements.push_back({f, neg_fact[atom_of_positive_fact[f]]});
      }
      for (GroundEffect& e : a.effects) {
        std::vector<int> add = e.add, del = e.del;
        for (int f : add) {
          int atom = atom_of_positive_fact[f];
          if (neg_fact[atom] >= 0) e.del.push_back(neg_fact[atom]);
        }
        for (int f : del) {
          int atom = atom_of_positive_fact[f];
          if (neg_fact[atom] >= 0) e.add.push_back(neg_fact[atom]);
        }
      }
    }
    for (size_t atom = 0; atom < atoms_.size(); ++atom) {
      if (pos_fact[atom] >= 0 && in_init[atom]) g.init.push_back(pos_fact[atom]);
      if (neg_fact[atom] >= 0 && !in_init[atom]) g.init.push_back(neg_fact[atom]);
    }
    for (GroundAction& a : actions) {
      if (a.schema < 0) { a.name = "REACH-GOAL"; continue; }
      a.name = task_.actions[a.schema].name;
      for (int o : a.args) a.name += " " + task_.objects[o].name;
      a.name = upper(a.name);
    }
    // Ground actions the caller excludes (a TAMP client's geometrically infeasible steps) are
    // dropped before relevance, as if their schema had no such binding.
    // With an allowed set (a TAMP client's: the ground actions its configuration binds to geometry),
    // only its members stay; a member that is no ground action is no mistake (the configuration
    // may bind steps this task never needs), so it is not warned of.
    if (!allowed_.empty()) {
      const std::unordered_set<std::string> allowed(allowed_.begin(), allowed_.end());
      actions.erase(std::remove_if(actions.begin(), actions.end(), [&](const GroundAction& a) {
        return a.schema >= 0 && !allowed.count(a.name);
      }), actions.end());
    }
    if (!excluded_.empty()) {
      std::unordered_map<std::string, bool> matched;  // excluded name -> some ground action has it
      for (const std::string& name : excluded_) matched.emplace(name, false);
      actions.erase(std::remove_if(actions.begin(), actions.end(), [&](const GroundAction& a) {
        const auto it = a.schema < 0 ? matched.end() : matched.find(a.name);
        if (it == matched.end()) return false;
        it->second = true;
        return true;
      }), actions.end());
      // A few names, then a count: 200,000 names that match nothing are one warning, not 200,000.
      constexpr size_t kShown = 5;
      size_t unmatched = 0;
      for (const std::string& name : excluded_) {
        bool& seen = matched[name];
        if (seen) continue;
        seen = true;  // each name once
        if (unmatched++ < kShown) g.warnings.push_back("no ground action " + quoted(name) + " to exclude");
      }
      if (unmatched > kShown) g.warnings.push_back(std::to_string(unmatched - kShown) + " more excluded names match no ground action");
    }
    g.actions = std::move(actions);
    prune_irrelevant(g);
    for (const GroundAction& a : g.actions) g.num_artificial += a.schema < 0;
    return g;
  }

  // Backward relevance from the goal: keep facts some goal or kept action needs, and actions
  // that add one or delete a fact a kept action's effect condition tests (turning an effect off
  // helps); then renumber the facts densely.
  void prune_irrelevant(GroundTask& g) {
    const int n = static_cast<int>(g.facts.size());
    std::vector<char> relevant(n, 0), tested(n, 0), kept(g.actions.size(), 0);
    for (int f : g.goal) relevant[f] = 1;
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t i = 0; i < g.actions.size(); ++i) {
        tick();
        if (kept[i]) {
          // A complement this action sets from its fact needs the fact.
          for (const auto& [fact, complement] : g.actions[i].complements)
            if (relevant[complement] && !relevant[fact]) {
              relevant[fact] = 1;
              changed = true;
            }
          continue;
        }
        bool useful = false;
        for (const GroundEffect& e : g.actions[i].effects) {
          for (int f : e.add) useful = useful || relevant[f];
          for (int f : e.del) useful = useful || tested[f];
        }
        if (!useful) continue;
        kept[i] = 1;
        changed = true;
        for (int f : g.actions[i].pre) relevant[f] = 1;
        for (const GroundEffect& e : g.actions[i].effects)
          for (int f : e.condition) relevant[f] = tested[f] = 1;
      }
    }
    std::vector<int> renumber(n, -1);
    std::vector<std::string> facts;
    for (int f = 0; f < n; ++f)
      if (relevant[f]) { renumber[f] = static_cast<int>(facts.size()); facts.push_back(g.facts[f]); }
    auto map_facts = [&](std::vector<int>& v) {  // in place: no allocation
      size_t kept_facts = 0;
      for (int f : v)
        if (renumber[f] >= 0) v[kept_facts++] = renumber[f];
      v.resize(kept_facts);
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    std::vector<GroundAction> actions;
    for (size_t i = 0; i < g.actions.size(); ++i) {
      if (!kept[i]) continue;
      GroundAction& a = g.actions[i];
      map_facts(a.pre);
      std::vector<GroundEffect> effects;
      for (GroundEffect& e : a.effects) {
        map_facts(e.condition);
        map_facts(e.add);
        map_facts(e.del);
        if (!e.add.empty() || !e.del.empty()) effects.push_back(std::move(e));
      }
      a.effects = std::move(effects);
      std::vector<std::pair<int, int>> complements;
      for (const auto& [fact, complement] : a.complements)
        if (renumber[complement] >= 0) complements.push_back({renumber[fact], renumber[complement]});
      a.complements = std::move(complements);
      actions.push_back(std::move(a));
    }
    map_facts(g.init);
    map_facts(g.goal);
    g.facts = std::move(facts);
    g.actions = std::move(actions);
  }

  const pddl::Task& task_;
  Budget* budget_;  // may be null
  Transient transient_;
  std::vector<bool> fluent_;
  std::vector<bool> literal_precondition_, unconditional_effects_;  // per schema: the fast paths of instantiate_action
  StaticAtoms static_true_;
  std::vector<std::string> excluded_;  // ground action names, normalised
  std::vector<std::string> allowed_;   // ground action names, normalised; empty: every one
  std::unordered_map<std::vector<int>, std::vector<int>, IntVectorHash> static_index_;
  std::unordered_map<std::vector<int>, int, IntVectorHash> atom_ids_;
  std::vector<pddl::Atom> atoms_;
  std::vector<int> init_atoms_;
  std::map<std::vector<int>, std::vector<int>> objects_by_types_;
  std::vector<Candidate> candidates_;
  std::unordered_set<std::vector<int>, IntVectorHash> seen_bindings_;  // (schema, parameters) instantiated
  std::vector<Conjunction> goal_dnf_;
  int goal_atom_ = -1;
  std::vector<char> reached_, reachable_;   // per atom, per candidate
  size_t reached_count_ = 0;
  std::vector<int> scratch_key_, index_scratch_;
  std::vector<long> reached_by_predicate_;          // atoms reached so far, per predicate
  std::vector<std::vector<long>> schema_seen_;      // per schema: reached_by_predicate_ when last enumerated (empty: never)
  std::vector<std::vector<std::pair<int, int>>> waiting_;  // per atom: (candidate, effect or -1 for its precondition)
  std::vector<int> queue_, pre_missing_;
  std::vector<std::vector<char>> fired_;
  std::vector<std::vector<int>> effect_missing_;
};

}  // namespace

GroundTask ground(const pddl::Task& task, Budget* budget, const std::vector<std::string>& excluded_actions,
                  const std::vector<std::string>& allowed_actions) {
  return Grounder(task, budget, excluded_actions, allowed_actions).run();
}

}  // namespace ff
