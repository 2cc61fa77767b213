// Ground formulas for the grounder: literals over atom ids, negation normal form, its split into
// disjunctive normal form, and the static atoms of the initial state.
#pragma once
#include <algorithm>
#include <vector>

#include "ff/error.h"
#include "ff/limits.h"
#include "ff/pddl.h"

namespace ff::grounding {

// The static atoms of the initial state, as indices into it in an open-addressing table: a few
// bytes an atom rather than a hash-map node and a key vector (a 10 MB problem is mostly them).
class StaticAtoms {
 public:
  explicit StaticAtoms(const std::vector<pddl::Atom>& init) : init_(init) {}
  void reserve(size_t n) {
    size_t size = 16;
    while (size < 2 * n) size *= 2;
    slots_.assign(size, -1);
  }
  void insert(int index) {
    const pddl::Atom& a = init_[index];
    size_t slot = hash(a.predicate, a.args.data(), a.args.size());
    while (slots_[slot] >= 0) {
      if (equal(slots_[slot], a.predicate, a.args.data(), a.args.size())) return;
      slot = (slot + 1) & (slots_.size() - 1);
    }
    slots_[slot] = index;
  }
  // key: predicate, then arguments.
  bool contains(const std::vector<int>& key) const {
    if (slots_.empty()) return false;
    size_t slot = hash(key[0], key.data() + 1, key.size() - 1);
    for (; slots_[slot] >= 0; slot = (slot + 1) & (slots_.size() - 1))
      if (equal(slots_[slot], key[0], key.data() + 1, key.size() - 1)) return true;
    return false;
  }

 private:
  size_t hash(int predicate, const int* args, size_t n) const {
    size_t h = 1469598103934665603ull ^ static_cast<size_t>(predicate);
    for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<size_t>(args[i])) * 1099511628211ull;
    return (h ^ (h >> 29)) & (slots_.size() - 1);
  }
  bool equal(int index, int predicate, const int* args, size_t n) const {
    const pddl::Atom& a = init_[index];
    return a.predicate == predicate && a.args.size() == n && std::equal(args, args + n, a.args.begin());
  }
  const std::vector<pddl::Atom>& init_;
  std::vector<int> slots_;  // -1 = empty
};

struct Literal {
  int atom;
  bool positive;
  bool operator<(const Literal& o) const { return atom != o.atom ? atom < o.atom : positive < o.positive; }
  bool operator==(const Literal& o) const { return atom == o.atom && positive == o.positive; }
};
using Conjunction = std::vector<Literal>;  // sorted, no duplicates, no complementary pair

// Ground formula in negation normal form.
struct NNF {
  enum Kind { True, False, Lit, And, Or } kind = True;
  Literal literal{};
  std::vector<NNF> children;
};

NNF make_junction(NNF::Kind kind, std::vector<NNF> children);
// Conjoins with into; false when the result holds p and not p.
bool conjoin_into(Conjunction& into, const Conjunction& with);

// DNF is exponential in the worst case; past this many disjuncts the task is refused with an error
// naming the formula, rather than left to exhaust time and memory.
constexpr size_t kMaxDisjuncts = 100000;

// Memory of the formulas being expanded for one action or goal: charged to the budget while they
// live, released when their instantiation is done.
struct Transient {
  Budget* budget;  // may be null
  size_t bytes = 0;
  void charge(size_t b) {
    if (!budget) return;
    budget->tick("grounding");
    budget->charge(b, "grounding");
    bytes += b;
  }
  void release() {
    if (budget) budget->release(bytes);
    bytes = 0;
  }
};

// Throws ff::Error naming `where` past kMaxDisjuncts disjuncts.
std::vector<Conjunction> to_dnf(const NNF& f, const Location& where, Transient& mem);

}  // namespace ff::grounding
