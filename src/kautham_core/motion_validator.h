// OMPL's motion check for the scene, by conservative advancement: at a state of the motion, the
// distance of every pair checked against each other, over how fast the pair can close in
// (MotionBound::link_displacements), is a stretch of the motion on which the pair cannot touch; the
// check jumps the shortest such stretch (a pair whose boxes cannot meet along some axis is skipped:
// a base on the floor moving level). So every state of an accepted motion is certified free,
// whatever the obstacles' thickness, with a few distance queries per motion.
// Contact: a pair closer than the contact distance (resolution / 32) refuses the motion, unless it
// is that close at the motion's start or end (a grasp, an object on its support, a base on the
// floor): such a pair may stay in contact; while that close it is checked exactly at every contact
// distance of its displacement, so it never goes deeper than that into what it touches.
#pragma once
#include <ompl/base/MotionValidator.h>

#include "scene.h"

namespace kautham {

// The contact distance, as a fraction of the motion resolution.
constexpr double kContactOfResolution = 1.0 / 32;

// Intervals a motion is cut into so that no robot point moves more than `resolution` in one.
int intervals_between(const Scene& scene, const double* from, const double* to, double resolution);

// -1 when the straight motion between two control vectors is free (`from` is taken as free).
// Otherwise a fraction f in [0, 1]: from_start, the motion is free from 0 to f (OMPL's last valid
// state); else a place where it is not (the end state is checked first: sooner). `screened`: the
// motion passed Kautham's discrete check already, so exact checks between its ends would find
// nothing: it is certified at once.
double first_collision_on_segment(const Scene& scene, const double* from, const double* to, double resolution, bool from_start,
                                  bool screened = false);

class SweptMotionValidator : public ompl::base::MotionValidator {
 public:
  // screened: every motion it is given passed Kautham's discrete check (see first_collision_on_segment).
  SweptMotionValidator(const ompl::base::SpaceInformationPtr& si, const Scene& scene, double resolution, bool screened = false)
      : ompl::base::MotionValidator(si), scene_(scene), resolution_(resolution), screened_(screened) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2, std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  bool walk(const ompl::base::State* s1, const ompl::base::State* s2, std::pair<ompl::base::State*, double>* last_valid) const;
  const Scene& scene_;
  double resolution_;
  bool screened_;
};

}  // namespace kautham
