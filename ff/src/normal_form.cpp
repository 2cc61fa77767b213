#include "normal_form.h"

namespace ff::grounding {

NNF make_junction(NNF::Kind kind, std::vector<NNF> children) {
  const NNF::Kind absorbing = kind == NNF::And ? NNF::False : NNF::True;
  const NNF::Kind neutral = kind == NNF::And ? NNF::True : NNF::False;
  NNF result;
  result.kind = kind;
  for (NNF& c : children) {
    if (c.kind == absorbing) { NNF a; a.kind = absorbing; return a; }
    if (c.kind == neutral) continue;
    if (c.kind == kind) for (NNF& g : c.children) result.children.push_back(std::move(g));
    else result.children.push_back(std::move(c));
  }
  if (result.children.empty()) { NNF n; n.kind = neutral; return n; }
  if (result.children.size() == 1) return std::move(result.children[0]);
  return result;
}

bool conjoin_into(Conjunction& into, const Conjunction& with) {
  Conjunction merged;
  std::merge(into.begin(), into.end(), with.begin(), with.end(), std::back_inserter(merged));
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  for (size_t i = 1; i < merged.size(); ++i)
    if (merged[i].atom == merged[i - 1].atom) return false;  // p and not p
  into = std::move(merged);
  return true;
}

std::vector<Conjunction> to_dnf(const NNF& f, const Location& where, Transient& mem) {
  switch (f.kind) {
    case NNF::True: return {Conjunction{}};
    case NNF::False: return {};
    case NNF::Lit: return {Conjunction{f.literal}};
    case NNF::Or: {
      std::vector<Conjunction> result;
      for (const NNF& c : f.children)
        for (Conjunction& d : to_dnf(c, where, mem)) {
          mem.charge(sizeof(Conjunction) + d.size() * sizeof(Literal));
          result.push_back(std::move(d));
        }
      if (result.size() > kMaxDisjuncts)
        throw Error(where, "formula expands to more than " + std::to_string(kMaxDisjuncts) + " disjuncts in disjunctive normal form");
      return result;
    }
    case NNF::And: {
      // The literal children make one conjunction at once; the others multiply it out.
      Conjunction literals;
      for (const NNF& c : f.children)
        if (c.kind == NNF::Lit) literals.push_back(c.literal);
      std::sort(literals.begin(), literals.end());
      literals.erase(std::unique(literals.begin(), literals.end()), literals.end());
      for (size_t i = 1; i < literals.size(); ++i)
        if (literals[i].atom == literals[i - 1].atom) return {};  // p and not p
      std::vector<Conjunction> result{std::move(literals)};
      for (const NNF& c : f.children) {
        if (c.kind == NNF::Lit) continue;
        std::vector<Conjunction> next;
        for (const Conjunction& d : to_dnf(c, where, mem))
          for (const Conjunction& r : result) {
            Conjunction merged = r;
            mem.charge(sizeof(Conjunction) + (r.size() + d.size()) * sizeof(Literal));
            if (conjoin_into(merged, d)) next.push_back(std::move(merged));
            if (next.size() > kMaxDisjuncts)
              throw Error(where, "formula expands to more than " + std::to_string(kMaxDisjuncts) +
                                     " disjuncts in disjunctive normal form; simplify its quantifiers and disjunctions");
          }
        result = std::move(next);
        if (result.empty()) break;
      }
      return result;
    }
  }
  return {};
}

}  // namespace ff::grounding
