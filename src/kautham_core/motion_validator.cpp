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
}  // namespace

int intervals_between(const Scene& scene, const double* from, const double* to, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(scene.max_displacement(from, to) / resolution)));
}

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const { return walk(s1, s2, nullptr); }

bool SweptMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const {
  return walk(s1, s2, &last_valid);
}

double first_collision_on_segment(const Scene& scene, const double* from, const double* to, double resolution, bool from_start, bool screened) {
  const bool end_free = scene.check(to).free;
  if (!end_free && !from_start) return 1.0;
  const int n = scene.num_controls();
  thread_local std::vector<double> probe;
  auto at = [&](double t) {
    for (int i = 0; i < n; ++i) probe[i] = from[i] + (to[i] - from[i]) * t;
    return probe.data();
  };
  probe.resize(n);
  // Most motions a planner tries cross an obstacle: a few exact checks by bisection find most of
  // those before the motion is certified.
  if (!from_start && !screened)
    for (const double t : {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875})
      if (!scene.check(at(t)).free) return t;
  thread_local std::vector<RobotState> states, end_states;
  thread_local std::vector<std::vector<Displacement>> link_moves;
  thread_local MotionProgress progress;
  scene.link_displacements(from, to, link_moves);
  const double contact = resolution * kContactOfResolution;
  scene.states_from_controls(from, states);
  scene.states_from_controls(to, end_states);
  scene.world().begin_motion(states, end_states, contact, progress);
  // Measured where something is due next, until all is clear to the end; a measurement ahead of
  // what is known clear may send the next one back (see Coverage). What is before the first
  // collision: the last state measured inside what is known clear and free itself (the end of what
  // is known clear may touch; a pair in contact may touch between its exact checks).
  thread_local std::vector<double> measured;
  measured.clear();
  auto last_free = [&] {
    std::sort(measured.begin(), measured.end(), std::greater<double>());
    for (const double t : measured)
      if (t <= progress.clear_until() && scene.check(at(t)).free) return t;
    return 0.0;
  };
  for (double t = 0; t <= 1;) {
    measured.push_back(t);
    scene.states_from_controls(at(t), states);
    t = scene.world().free_until(states, t, link_moves, contact, progress);
    if (t < 0) return from_start ? last_free() : measured.back();  // a collision, or no progress: refused
  }
  return end_free ? -1 : (from_start ? last_free() : 1.0);
}

// OMPL's valid_ and invalid_ counters are not kept: they would be a data race under a parallel planner.
bool SweptMotionValidator::walk(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* last_valid) const {
  const double failed_at = first_collision_on_segment(scene_, values(s1), values(s2), resolution_, last_valid != nullptr, screened_);
  if (failed_at >= 0 && last_valid) {
    last_valid->second = failed_at;
    if (last_valid->first) si_->getStateSpace()->interpolate(s1, s2, failed_at, last_valid->first);
  }
  return failed_at < 0;
}

}  // namespace kautham
