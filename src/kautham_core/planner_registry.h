// Kautham's geometric planner names and parameters, mapped to OMPL's. A planner is added by one
// line of the registry in planner_registry.cpp.
#pragma once
#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace kautham {

// Throws kautham::Error for a name Kautham has and flextamp does not (its research variants) or
// no one has, listing the supported names.
ompl::base::PlannerPtr make_planner(const std::string& name, const ompl::base::SpaceInformationPtr& si);
void check_planner_name(const std::string& name);
std::vector<std::string> supported_planners();
// What differs from Kautham when the planner runs ("" when nothing does).
std::string planner_difference(const std::string& name);

// The OMPL name of a Kautham planner parameter ("Goal Bias" -> goal_bias, MaxNearestNeighbors ->
// max_nearest_neighbors).
std::string ompl_parameter(const std::string& kautham);
// Kautham parameters with no OMPL counterpart (accepted with a warning).
bool is_kautham_only_parameter(const std::string& name);
// Parameters that only steer Kautham's GUI (accepted, no effect).
bool is_gui_only_parameter(const std::string& name);

}  // namespace kautham
