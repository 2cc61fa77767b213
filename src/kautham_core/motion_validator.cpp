#include "motion_validator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace kautham {
namespace ob = ompl::base;

namespace {

const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// The order the intervals 0..steps-1 are checked in. To report the first collision they go from
// the start; otherwise by bisection: an invalid motion (most of RRT-Connect's, crossing an obstacle)
// is rejected after a few checks.
void interval_order(int steps, bool from_start, std::vector<int>& order) {
  order.clear();
  if (from_start) {
    for (int k = 0; k < steps; ++k) order.push_back(k);
    return;
  }
  std::vector<std::pair<int, int>> ranges{{0, steps}};  // [lo, hi)
  for (size_t i = 0; i < ranges.size(); ++i) {
    const auto [lo, hi] = ranges[i];
    if (lo >= hi) continue;
    const int mid = (lo + hi) / 2;
    order.push_back(mid);
    ranges.push_back({lo, mid});
    ranges.push_back({mid + 1, hi});
  }
}

// Halvings of an interval near contact before a grown check that still fails counts as a collision:
// motions with less clearance than resolution / 2^(kMaxRefinement + 1) are refused.
constexpr int kMaxRefinement = 4;

}  // namespace

int intervals_between(const Scene& scene, const double* from, const double* to, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(scene.max_displacement(from, to) / resolution)));
}

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const { return walk(s1, s2, nullptr); }

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const {
  return walk(s1, s2, &last_valid);
}

// The motion is cut into intervals in which no robot point moves more than `resolution`. A check
// at an interval's middle with the robots grown by half of that covers the whole interval: every
// state in it is within resolution / 2 of the middle one. Where that grown check fails (near
// contact, as when a gripper closes in on an object) the middle is checked exactly and each half
// the same way with half the growth, down to kMaxRefinement halvings.
double first_collision_on_segment(const Scene& scene, const double* from, const double* to, double resolution, bool from_start) {
  const int n = scene.num_controls();
  const int steps = intervals_between(scene, from, to, resolution);
  thread_local std::vector<double> probe;
  thread_local std::vector<int> order;
  probe.resize(n);
  auto at = [&](double fraction) {
    for (int i = 0; i < n; ++i) probe[i] = from[i] + (to[i] - from[i]) * fraction;
    return probe.data();
  };
  // Whether [lo, hi] (fractions, displacement at most `reach`) is clear; if not, where the part
  // found clear from lo on ends.
  std::function<double(double, double, double, int)> sweep = [&](double lo, double hi, double reach, int depth) -> double {
    const double mid = (lo + hi) / 2;
    if (scene.check(at(mid), reach / 2).free) return -1;
    if (!scene.check(at(mid)).free || depth == kMaxRefinement) return lo;
    const double first = sweep(lo, mid, reach / 2, depth + 1);
    return first >= 0 ? first : sweep(mid, hi, reach / 2, depth + 1);
  };
  const bool end_free = scene.check(at(1.0)).free;
  if (!end_free && !from_start) return 1.0;
  interval_order(steps, from_start, order);
  for (const int k : order) {
    const double failed = sweep(static_cast<double>(k) / steps, static_cast<double>(k + 1) / steps, resolution, 0);
    if (failed >= 0) return failed;
  }
  return end_free ? -1 : 1.0;
}

// OMPL's valid_ and invalid_ counters are not kept: they would be a data race under a parallel planner.
bool SweptMotionValidator::walk(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* last_valid) const {
  const double failed_at = first_collision_on_segment(scene_, values(s1), values(s2), resolution_, last_valid != nullptr);
  if (failed_at >= 0 && last_valid) {
    last_valid->second = failed_at;
    if (last_valid->first) si_->getStateSpace()->interpolate(s1, s2, failed_at, last_valid->first);
  }
  return failed_at < 0;
}

}  // namespace kautham
