#include "motion_validator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace kautham {
namespace ob = ompl::base;

namespace {

const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// The order samples 1..steps are checked in. To report the first collision they go from s1;
// otherwise the end state comes first, then the midpoints by bisection: an invalid motion (most
// of RRT-Connect's, ending in collision or crossing an obstacle) is rejected after a few checks.
void sample_order(int steps, bool from_start, std::vector<int>& order) {
  order.clear();
  if (from_start) {
    for (int k = 1; k <= steps; ++k) order.push_back(k);
    return;
  }
  order.push_back(steps);
  std::vector<std::pair<int, int>> intervals{{0, steps}};  // open intervals (lo, hi)
  for (size_t i = 0; i < intervals.size(); ++i) {
    const auto [lo, hi] = intervals[i];
    if (hi - lo < 2) continue;
    const int mid = (lo + hi) / 2;
    order.push_back(mid);
    intervals.push_back({lo, mid});
    intervals.push_back({mid, hi});
  }
}

}  // namespace

int intervals_between(const Scene& scene, const double* from, const double* to, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(scene.max_displacement(from, to) / resolution)));
}

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const { return walk(s1, s2, nullptr); }

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const {
  return walk(s1, s2, &last_valid);
}

// States `resolution` apart are checked with the robots grown by resolution / 2, which makes
// every motion between them free too. Where a grown check fails (near contact, as when a gripper
// closes in on an object) the neighbourhood is checked exactly, ten times finer.
double first_collision_on_segment(const Scene& scene, const double* from, const double* to, double resolution, bool from_start) {
  const int n = scene.num_controls();
  const int steps = intervals_between(scene, from, to, resolution);
  thread_local std::vector<double> probe;
  thread_local std::vector<int> order;
  probe.resize(n);
  auto at = [&](double fraction) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    for (int i = 0; i < n; ++i) probe[i] = from[i] + (to[i] - from[i]) * fraction;
    return probe.data();
  };
  sample_order(steps, from_start, order);
  for (const int k : order) {
    if (k == steps) {
      if (!scene.check(at(1.0)).free) return 1.0;
    } else if (!scene.check(at(static_cast<double>(k) / steps), resolution / 2).free) {
      for (int j = -5; j <= 5; ++j) {
        const double fraction = (k + j / 10.0) / steps;
        if (!scene.check(at(fraction)).free) return std::clamp(fraction, 0.0, 1.0);
      }
    }
  }
  return -1;
}

// OMPL's valid_ and invalid_ counters are not kept: they would be a data race under a parallel planner.
bool SweptMotionValidator::walk(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* last_valid) const {
  const double failed_at = first_collision_on_segment(scene_, values(s1), values(s2), resolution_, last_valid != nullptr);
  if (failed_at >= 0 && last_valid) {
    const int steps = intervals_between(scene_, values(s1), values(s2), resolution_);
    last_valid->second = std::max(0.0, failed_at - 0.1 / steps);
    if (last_valid->first) si_->getStateSpace()->interpolate(s1, s2, last_valid->second, last_valid->first);
  }
  return failed_at < 0;
}

}  // namespace kautham
