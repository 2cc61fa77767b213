// Invariant mutex pairs: pairs of facts no reachable state holds together, found as the greatest
// set of pairs that the initial state respects and every action preserves (an inductive pair
// invariant, where Graphplan computes its mutexes layer by layer). Used by the goal agenda: once a goal
// holds, every fact mutex with it is false.
#pragma once
#include <cstdint>
#include <vector>

#include "ff/limits.h"
#include "ff/task.h"

namespace ff {

class MutexPairs {
 public:
  // Computes the pairs when the task has at most max_facts facts (a bit per pair); else none
  // are known (every mutex() is false). Throws LimitReached when the deadline passes.
  MutexPairs(const GroundTask& task, const Deadline& deadline, size_t max_facts = kDefaultMaxFacts);
  bool known() const { return !rows_.empty(); }
  bool mutex(int p, int q) const { return known() && ((row(p)[q >> 6] >> (q & 63)) & 1u); }
  // The facts mutex with p, in order.
  std::vector<int> mutex_with(int p) const;

  static constexpr size_t kDefaultMaxFacts = 8192;  // 8 MiB of pairs

 private:
  const uint64_t* row(int p) const { return &rows_[static_cast<size_t>(p) * words_]; }
  uint64_t* row(int p) { return &rows_[static_cast<size_t>(p) * words_]; }
  size_t words_ = 0;
  std::vector<uint64_t> rows_;  // row p, bit q: {p, q} is mutex
};

}  // namespace ff
