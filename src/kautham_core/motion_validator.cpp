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
// closes in on an object) the neighbourhood is checked exactly, ten times finer. OMPL's valid_ and
// invalid_ counters are not kept: they would be a data race under a parallel planner.
bool SweptMotionValidator::walk(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* last_valid) const {
  const int steps = intervals_between(scene_, values(s1), values(s2), resolution_);
  ob::State* probe = si_->allocState();
  auto at = [&](double fraction) {
    si_->getStateSpace()->interpolate(s1, s2, std::clamp(fraction, 0.0, 1.0), probe);
    return values(probe);
  };
  thread_local std::vector<int> order;
  sample_order(steps, last_valid != nullptr, order);
  double failed_at = -1;
  for (size_t i = 0; i < order.size() && failed_at < 0; ++i) {
    const int k = order[i];
    if (k == steps) {
      if (!scene_.check(at(1.0)).free) failed_at = 1.0;
    } else if (!scene_.check(at(static_cast<double>(k) / steps), resolution_ / 2).free) {
      for (int j = -5; j <= 5 && failed_at < 0; ++j) {
        const double fraction = (k + j / 10.0) / steps;
        if (!scene_.check(at(fraction)).free) failed_at = fraction;
      }
    }
  }
  if (failed_at >= 0 && last_valid) {
    last_valid->second = std::max(0.0, failed_at - 0.1 / steps);
    if (last_valid->first) si_->getStateSpace()->interpolate(s1, s2, last_valid->second, last_valid->first);
  }
  si_->freeState(probe);
  return failed_at < 0;
}

}  // namespace kautham
