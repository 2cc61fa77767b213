// What the parser fuzzer runs on one input, shared with the regression test that replays
// ff/fuzz/regressions/. The input is split at "\n;;;;\n" into a domain and a problem; both are
// parsed and, when small, grounded. ff::Error is the expected outcome for bad input.
#pragma once
#include <string>

#include "ff/pddl.h"
#include "ff/task.h"

namespace ff::fuzz {

// Returns true when the input parsed.
inline bool parse_and_ground(const std::string& input) {
  const size_t cut = input.find("\n;;;;\n");
  const std::string domain = input.substr(0, cut);
  const std::string problem = cut == std::string::npos ? "(define (problem p) (:domain d) (:goal ()))" : input.substr(cut + 6);
  try {
    pddl::Task task = pddl::parse(domain, "domain", problem, "problem");
    // Grounding is exponential in the nesting of quantifiers by nature; keep fuzzed tasks small.
    if (task.objects.size() <= 8 && input.size() < 4096) ground(task);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace ff::fuzz
