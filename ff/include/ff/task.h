// Grounded task: propositional STRIPS with conditional effects, the data model of the search.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "ff/limits.h"
#include "ff/pddl.h"

namespace ff {

struct GroundEffect {
  std::vector<int> condition;  // facts; empty when unconditional
  std::vector<int> add, del;
};

struct GroundAction {
  std::string name;            // "PICK-UP A", upper case as FF prints it
  int schema = -1;             // index into the lifted task's actions; -1 for artificial goal actions
  std::vector<int> args;       // object indices
  std::vector<int> pre;        // facts
  std::vector<GroundEffect> effects;  // the unconditional one first (when it exists)
  // (fact, its complementary fact) for each atom one effect adds and another deletes under other
  // conditions: which of the two wins depends on the state, so the complement is set after the
  // effects as the negation of the fact (adds after deletes would leave both true).
  std::vector<std::pair<int, int>> complements;
};

struct GroundTask {
  std::vector<std::string> facts;   // "(ON A B)", "(NOT (CLEAR A))" for complementary facts
  std::vector<GroundAction> actions;
  std::vector<int> init;            // facts true initially
  std::vector<int> goal;            // facts
  enum class GoalStatus { Normal, TriviallyTrue, TriviallyFalse } goal_status = GoalStatus::Normal;
  int num_artificial = 0;           // goal actions (disjunctive goals); never printed in a plan
  // Per object (index into the lifted task's objects): a value of a counter, i.e. of a static
  // binary relation that orders its objects in one line (each has at most one successor and one
  // predecessor, no cycle, at least two pairs): (next l0 l1), Freecell's (successor n1 n0).
  std::vector<char> counter_value;
  std::vector<std::string> warnings;  // e.g. an excluded action that does not exist
};

// Grounds a lifted task: statics evaluated, quantifiers expanded, negations compiled to
// complementary facts, disjunctions split, then only relaxed-reachable facts and actions kept.
// Throws ff::Error when a formula's disjunctive normal form grows past 100,000 disjuncts, and
// LimitReached when the budget (may be null) runs out. Ground actions named in excluded_actions
// ("PICK TIAGO REDCAN COUNTERA", any case and spacing) are left out, and so, when allowed_actions
// is not empty, are those it does not name.
GroundTask ground(const pddl::Task& task, Budget* budget = nullptr, const std::vector<std::string>& excluded_actions = {},
                  const std::vector<std::string>& allowed_actions = {});

}  // namespace ff
