// OMPL's motion check for the scene: a segment is cut so that no robot point moves more than the
// resolution between two checked states (Scene::max_displacement), and the states between are
// checked with the robots grown by half the resolution, so that no obstacle is jumped over.
#pragma once
#include <ompl/base/MotionValidator.h>

#include "scene.h"

namespace kautham {

// Intervals a motion is cut into so that no robot point moves more than `resolution` in one.
int intervals_between(const Scene& scene, const double* from, const double* to, double resolution);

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
