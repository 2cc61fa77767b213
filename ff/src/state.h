// States as bitsets over the grounded facts, and a registry giving each distinct state an id.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "ff/task.h"

namespace ff {

using Word = uint64_t;

inline bool has_fact(const Word* s, int f) { return (s[f >> 6] >> (f & 63)) & 1u; }
inline void set_fact(Word* s, int f) { s[f >> 6] |= Word(1) << (f & 63); }
inline void clear_fact(Word* s, int f) { s[f >> 6] &= ~(Word(1) << (f & 63)); }

inline bool holds_all(const Word* s, const std::vector<int>& facts) {
  for (int f : facts)
    if (!has_fact(s, f)) return false;
  return true;
}

// Words of a state bitset over n facts.
inline int state_words(size_t num_facts) { return static_cast<int>(num_facts / 64 + 1); }

std::vector<Word> initial_state(const GroundTask& task, int words);

// Per fact: the actions adding it (deletes = false) or deleting it (true) in any effect, in order.
std::vector<std::vector<int>> actions_by_fact(const GroundTask& task, bool deletes);

// Calls body(f) for each fact surely false once effect k of a fires: deleted by that effect or by
// an unconditional one, and added by none of a's effects (adds win).
template <class Body>
void for_each_sure_delete(const GroundAction& a, int k, const Body& body) {
  auto added = [&](int f) {
    for (const GroundEffect& e : a.effects)
      if (std::find(e.add.begin(), e.add.end(), f) != e.add.end()) return true;
    return false;
  };
  for (int j = 0; j < static_cast<int>(a.effects.size()); ++j)
    if (j == k || a.effects[j].condition.empty())
      for (int f : a.effects[j].del)
        if (!added(f)) body(f);
}

// Successor: effects whose conditions hold in s fire; deletes are applied before adds, then the
// action's complements are set from their facts.
void apply_action(const GroundAction& a, const Word* s, Word* out, int words);

class StateRegistry {
 public:
  explicit StateRegistry(int num_facts);
  int words() const { return words_; }
  // Returns the id of s, inserting it if new (is_new tells which).
  int insert(const Word* s, bool& is_new);
  const Word* get(int id) const { return &pool_[static_cast<size_t>(id) * words_]; }
  size_t size() const { return count_; }

 private:
  size_t hash(const Word* s) const;
  void grow();
  int words_;
  std::vector<Word> pool_;
  std::vector<int> table_;  // open addressing; -1 = empty
  size_t count_ = 0;
};

}  // namespace ff
