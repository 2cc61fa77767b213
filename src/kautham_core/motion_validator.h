// OMPL's motion check for the scene: a segment is cut into intervals in which no robot point moves
// more than the resolution (Scene::max_displacement), and each interval's middle is checked with
// the robots grown by half of that, which covers the whole interval: no obstacle is jumped over.
#pragma once
#include <ompl/base/MotionValidator.h>

#include "scene.h"

namespace kautham {

// Intervals a motion is cut into so that no robot point moves more than `resolution` in one.
int intervals_between(const Scene& scene, const double* from, const double* to, double resolution);

// -1 when the straight motion between two control vectors is free (`from` is taken as free).
// Otherwise a fraction f in [0, 1]: from_start, the motion is free from 0 to f (OMPL's last valid
// state); else any place where it is not (the end state first, then bisection: sooner).
double first_collision_on_segment(const Scene& scene, const double* from, const double* to, double resolution, bool from_start);

class SweptMotionValidator : public ompl::base::MotionValidator {
 public:
  SweptMotionValidator(const ompl::base::SpaceInformationPtr& si, const Scene& scene, double resolution)
      : ompl::base::MotionValidator(si), scene_(scene), resolution_(resolution) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2, std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  bool walk(const ompl::base::State* s1, const ompl::base::State* s2, std::pair<ompl::base::State*, double>* last_valid) const;
  const Scene& scene_;
  double resolution_;
};

}  // namespace kautham
