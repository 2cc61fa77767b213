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

}  // namespace ff
