#include "state.h"

namespace ff {

std::vector<Word> initial_state(const GroundTask& task, int words) {
  std::vector<Word> s(words, 0);
  for (int f : task.init) set_fact(s.data(), f);
  return s;
}

std::vector<std::vector<int>> actions_by_fact(const GroundTask& task, bool deletes) {
  std::vector<std::vector<int>> index(task.facts.size());
  for (int a = 0; a < static_cast<int>(task.actions.size()); ++a)
    for (const GroundEffect& e : task.actions[a].effects)
      for (int f : deletes ? e.del : e.add)
        if (index[f].empty() || index[f].back() != a) index[f].push_back(a);
  return index;
}

void apply_action(const GroundAction& a, const Word* s, Word* out, int words) {
  std::memcpy(out, s, sizeof(Word) * words);
  for (const GroundEffect& e : a.effects)
    if (holds_all(s, e.condition))
      for (int f : e.del) clear_fact(out, f);
  for (const GroundEffect& e : a.effects)
    if (holds_all(s, e.condition))
      for (int f : e.add) set_fact(out, f);
  for (const auto& [fact, complement] : a.complements) {
    if (has_fact(out, fact)) clear_fact(out, complement);
    else set_fact(out, complement);
  }
}

StateRegistry::StateRegistry(int num_facts) : words_(state_words(num_facts)), table_(1024, -1) {}

size_t StateRegistry::hash(const Word* s) const {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < words_; ++i) {
    h ^= s[i] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
  }
  return static_cast<size_t>(h ^ (h >> 31));
}

void StateRegistry::grow() {
  std::vector<int> table(table_.size() * 2, -1);
  const size_t mask = table.size() - 1;
  for (size_t id = 0; id < count_; ++id) {
    size_t slot = hash(get(static_cast<int>(id))) & mask;
    while (table[slot] >= 0) slot = (slot + 1) & mask;
    table[slot] = static_cast<int>(id);
  }
  table_ = std::move(table);
}

int StateRegistry::insert(const Word* s, bool& is_new) {
  if ((count_ + 1) * 2 > table_.size()) grow();
  const size_t mask = table_.size() - 1;
  size_t slot = hash(s) & mask;
  while (table_[slot] >= 0) {
    if (std::memcmp(get(table_[slot]), s, sizeof(Word) * words_) == 0) { is_new = false; return table_[slot]; }
    slot = (slot + 1) & mask;
  }
  pool_.insert(pool_.end(), s, s + words_);
  table_[slot] = static_cast<int>(count_);
  is_new = true;
  return static_cast<int>(count_++);
}

}  // namespace ff
