// The independent re-check of planned paths used by the planning tests.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner.h"
#include "scene.h"

namespace kautham::test {

// Re-checks a path state by state and edge by edge in two ways: four times finer than the planner's
// own motion bound, and independently of that bound, by steps of at most 1/500 of every control's
// range (a few millimetres for the demo's robot).
inline void expect_collision_free(const Scene& scene, const PlanOutcome& path, double resolution) {
  ASSERT_FALSE(path.controls.empty());
  const int n = scene.num_controls();
  std::vector<double> probe(n);
  for (size_t k = 0; k < path.controls.size(); ++k) {
    const CollisionReport at_state = scene.check(path.controls[k].data());
    ASSERT_TRUE(at_state.free) << "state " << k << " of " << path.controls.size() << ": " << at_state.describe();
    if (k == 0) continue;
    const std::vector<double>& a = path.controls[k - 1];
    const std::vector<double>& b = path.controls[k];
    double largest = 0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
    const int by_bound = std::max(1, static_cast<int>(std::ceil(scene.max_displacement(a.data(), b.data()) / (resolution / 4))));
    const int by_control = std::max(1, static_cast<int>(std::ceil(largest * 500)));
    for (int steps : {by_bound, by_control})
      for (int s = 1; s < steps; ++s) {
        for (int i = 0; i < n; ++i) probe[i] = a[i] + (b[i] - a[i]) * s / steps;
        const CollisionReport c = scene.check(probe.data());
        ASSERT_TRUE(c.free) << "edge " << k << " step " << s << "/" << steps << ": " << c.describe();
      }
  }
}

}  // namespace kautham::test
