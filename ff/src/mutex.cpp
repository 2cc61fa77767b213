#include "mutex.h"

#include <algorithm>

#include "state.h"

namespace ff {

MutexPairs::MutexPairs(const GroundTask& task, const Deadline& deadline, size_t max_facts) {
  const size_t n = task.facts.size();
  if (n == 0 || n > max_facts) return;
  words_ = (n + 63) / 64;
  // Candidates: every pair of distinct facts not both initially true; then pairs an action can
  // make both true are removed until none is.
  rows_.assign(n * words_, ~uint64_t(0));
  std::vector<uint64_t> init(words_, 0);
  for (int f : task.init) init[f >> 6] |= uint64_t(1) << (f & 63);
  for (size_t p = 0; p < n; ++p) {
    uint64_t* r = row(static_cast<int>(p));
    if ((init[p >> 6] >> (p & 63)) & 1u)
      for (size_t w = 0; w < words_; ++w) r[w] &= ~init[w];
    r[p >> 6] &= ~(uint64_t(1) << (p & 63));
    if (n % 64) r[words_ - 1] &= (uint64_t(1) << (n % 64)) - 1;
  }
  // An effect adding p keeps {p, q} apart when it deletes q for sure or its conditions (the
  // precondition and the effect's condition) include a fact mutex with q; it breaks the pair
  // when any effect of the action may add q.
  // A fact and its complementary fact never hold together: actions whose effects both add and
  // delete the atom set the complement from the fact after their effects (GroundAction::complements),
  // which the effect-by-effect test below cannot see.
  std::vector<int> complement_of(n, -1);
  for (const GroundAction& a : task.actions)
    for (const auto& [fact, complement] : a.complements) {
      complement_of[fact] = complement;
      complement_of[complement] = fact;
    }
  // An action's verdicts change only when a row of a fact it needs shrank: after the first pass,
  // only those actions are looked at again.
  std::vector<uint64_t> apart(words_), added(words_);
  auto set = [](std::vector<uint64_t>& bits, int f) { bits[f >> 6] |= uint64_t(1) << (f & 63); };
  std::vector<char> shrank(n, 0), shrinking(n, 0);
  auto needs_shrank = [&](const GroundAction& a) {
    for (int f : a.pre)
      if (shrank[f]) return true;
    for (const GroundEffect& e : a.effects)
      for (int f : e.condition)
        if (shrank[f]) return true;
    return false;
  };
  for (bool first_pass = true, changed = true; changed; first_pass = false) {
    changed = false;
    if (deadline.passed()) throw LimitReached(LimitReached::Kind::Time, "finding mutex pairs");
    for (const GroundAction& a : task.actions) {
      if (!first_pass && !needs_shrank(a)) continue;
      std::fill(added.begin(), added.end(), 0);
      for (const GroundEffect& e : a.effects)
        for (int f : e.add) set(added, f);
      for (const GroundEffect& e : a.effects) {
        if (e.add.empty()) continue;
        std::fill(apart.begin(), apart.end(), 0);
        for_each_sure_delete(a, static_cast<int>(&e - a.effects.data()), [&](int f) { set(apart, f); });
        for (const std::vector<int>* needs : {&a.pre, &e.condition})
          for (int r : *needs) {
            const uint64_t* m = row(r);
            for (size_t w = 0; w < words_; ++w) apart[w] |= m[w];
          }
        for (size_t w = 0; w < words_; ++w) apart[w] &= ~added[w];
        for (int p : e.add) {
          uint64_t* m = row(p);
          for (size_t w = 0; w < words_; ++w) {
            uint64_t broken = m[w] & ~apart[w];
            if (const int c = complement_of[p]; c >= 0 && static_cast<size_t>(c >> 6) == w) broken &= ~(uint64_t(1) << (c & 63));
            if (!broken) continue;
            changed = true;
            m[w] &= ~broken;
            shrinking[p] = 1;
            for (uint64_t bits = broken; bits; bits &= bits - 1) {
              const size_t q = w * 64 + __builtin_ctzll(bits);
              row(static_cast<int>(q))[p >> 6] &= ~(uint64_t(1) << (p & 63));
              shrinking[q] = 1;
            }
          }
        }
      }
    }
    shrank.swap(shrinking);
    std::fill(shrinking.begin(), shrinking.end(), 0);
  }
}

std::vector<int> MutexPairs::mutex_with(int p) const {
  std::vector<int> out;
  if (!known()) return out;
  const uint64_t* r = row(p);
  for (size_t w = 0; w < words_; ++w)
    for (uint64_t bits = r[w]; bits; bits &= bits - 1) out.push_back(static_cast<int>(w * 64 + __builtin_ctzll(bits)));
  return out;
}

}  // namespace ff
