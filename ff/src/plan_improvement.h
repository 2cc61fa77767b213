// Post-processing of a found plan on the grounded task: shorter, still valid.
#pragma once
#include <vector>

#include "ff/task.h"

namespace ff {

// Removes state loops, replaces runs of consecutive actions by one action reaching the same state,
// then applies greedy action elimination (Nakhost & Mueller 2010): drop an action and every later
// one that becomes inapplicable; keep the drop when the goal still holds.
std::vector<int> improve_plan(const GroundTask& task, std::vector<int> plan);

}  // namespace ff
