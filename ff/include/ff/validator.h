// Plan validation by lifted re-simulation on the PDDL task: independent of the grounder.
#pragma once
#include <string>
#include <vector>

#include "ff/pddl.h"

namespace ff {

struct Validation {
  bool valid = false;
  std::string message;  // the first step that fails and why, or "plan valid"
};

// plan: "ACTION ARG ..." strings, any case.
Validation validate_plan(const pddl::Task& task, const std::vector<std::string>& plan);

// An atom that holds once `after_steps` steps of a prefix are done (0: in the initial state).
struct PrefixFact {
  pddl::Atom atom;
  size_t after_steps = 0;
};
// Makes the state the prefix reaches the task's initial state: the prefix's steps ("ACTION ARG
// ...", any case) applied in order, each of which must be applicable, with each fact added after
// its step. Atoms of the old initial state keep their order; new ones follow in the order they
// were added. Throws ff::Error naming the step that does not apply and why.
void apply_prefix(pddl::Task& task, const std::vector<std::string>& prefix, const std::vector<PrefixFact>& facts);

}  // namespace ff
