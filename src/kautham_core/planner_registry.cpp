#include "planner_registry.h"

#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <map>

#include "error.h"

namespace kautham {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Factory = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);
template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

struct Entry {
  Factory make;
  const char* difference;  // from Kautham's planner of that name; "" when none
};

const std::map<std::string, Entry>& registry() {
  static const std::map<std::string, Entry> planners = {
      {"omplDefault", {make<og::RRTConnect>, ""}},  // Kautham's default is RRT-Connect
      {"omplRRTConnect", {make<og::RRTConnect>, ""}},
      {"omplRRT", {make<og::RRT>, ""}},
      {"omplRRTStar", {make<og::RRTstar>, ""}},
      {"omplRRTStarPMD", {make<og::RRTstar>, "runs as omplRRTStar: its sampling along principal motion directions (coupled controls) is not available"}},
      {"omplPRM", {make<og::PRM>, ""}},
      {"omplLazyPRM", {make<og::LazyPRM>, ""}},
      {"omplKPIECE", {make<og::KPIECE1>, ""}},
      {"omplBKPIECE", {make<og::BKPIECE1>, ""}},
      {"omplSBL", {make<og::SBL>, ""}},
      {"omplEST", {make<og::EST>, ""}},
      {"omplProjEST", {make<og::ProjEST>, ""}},
      {"omplLazyRRT", {make<og::LazyRRT>, ""}},
      {"omplTRRT", {make<og::TRRT>, ""}},
      {"omplBiTRRT", {make<og::BiTRRT>, ""}},
      {"omplpRRT", {make<og::pRRT>, ""}},
  };
  return planners;
}

// Kautham's own research variants, which have no OMPL planner.
bool is_research_only(const std::string& name) {
  for (const char* n : {"omplTSRRT", "omplTRRTConnect", "omplLazyTRRT", "omplRRTConnectEUROC"})
    if (name == n) return true;
  return name.rfind("omplFOS", 0) == 0;
}

std::string supported_list() {
  std::string known;
  for (const std::string& n : supported_planners()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

}  // namespace

std::vector<std::string> supported_planners() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

void check_planner_name(const std::string& name) {
  if (registry().count(name)) return;
  if (is_research_only(name))
    throw Error("planner '" + name + "' is one of Kautham's research variants, which flextamp does not offer (supported: " + supported_list() + ")");
  throw Error("unknown planner '" + name + "' (known: " + supported_list() + ")");
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  check_planner_name(name);
  return registry().at(name).make(si);
}

std::string planner_difference(const std::string& name) {
  auto it = registry().find(name);
  return it == registry().end() ? "" : it->second.difference;
}

std::string ompl_parameter(const std::string& kautham) {
  static const std::map<std::string, std::string> named = {{"MaxNearestNeighbors", "max_nearest_neighbors"}};
  if (auto it = named.find(kautham); it != named.end()) return it->second;
  std::string n;
  for (char c : kautham) n += c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

bool is_kautham_only_parameter(const std::string& name) {
  for (const char* n : {"DistanceThreshold", "MinGrowTime", "MinExpandTime", "BounceSteps"})
    if (name == n) return true;
  return false;
}

bool is_gui_only_parameter(const std::string& name) {
  return name == "_Speed Factor" || name == "_Path Drawn (0/1)" || name == "_Cspace Drawn" || name == "_Cspace Drawn (0/1)";
}

}  // namespace kautham
