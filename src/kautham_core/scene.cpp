#include "scene.h"

#include <algorithm>
#include <cmath>

#include "error.h"
#include "pose.h"

namespace kautham {
namespace {

Eigen::Isometry3d home_pose(const HomePose& h) { return pose_from_axis_angle(h.x, h.y, h.z, h.wx, h.wy, h.wz, h.th); }

std::string control_file_name(const ControlSet& controls) {
  return controls.file().empty() ? std::string("the default controls") : controls.file();
}

}  // namespace

Scene::Scene(ProblemSpec spec) : spec_(std::move(spec)) {
  for (const BodySpec& b : spec_.robots) {
    RobotModel model = load_robot_model(b.urdf, b.scale, spec_.search_dirs);
    const std::string name = b.name.empty() ? model.name : b.name;
    for (int r = 0; r < num_robots(); ++r)
      if (robot_name(r) == name) throw Error(spec_.file, "line " + std::to_string(b.line), "two robots are named '" + name + "': give one a <KauthamName>");
    parametrisation_.add_robot(name, home_pose(b.home), b.limits, model);
    rows_.add_robot(name, model);
    world_.add_robot(name, std::move(model));
  }
  for (const BodySpec& b : spec_.obstacles) {
    RobotModel model = load_robot_model(b.urdf, b.scale, spec_.search_dirs);
    std::string name = b.name.empty() ? model.name : b.name;
    // Kautham keeps one obstacle per name (the later ones vanish); here every one stays, renamed.
    if (obstacle_index(name) >= 0) {
      int k = 2;
      while (obstacle_index(name + "_" + std::to_string(k)) >= 0) ++k;
      const std::string renamed = name + "_" + std::to_string(k);
      spec_.warnings.push_back(spec_.file + ": line " + std::to_string(b.line) + ": a second obstacle named '" + name + "' is named '" +
                               renamed + "' (give it a <KauthamName> to choose)");
      name = renamed;
    }
    world_.add_obstacle(name, std::move(model), home_pose(b.home), b.collision_enabled);
  }
  parametrisation_.set_controls(spec_.robot_controls.empty() ? parametrisation_.default_controls()
                                                             : parametrisation_.read_controls(spec_.robot_controls));
  resolve_named_query();
  for (const Query& q : spec_.queries)
    if (q.init.size() != static_cast<size_t>(num_controls()) || q.goal.size() != static_cast<size_t>(num_controls()))
      throw Error(spec_.file, "<Query>", "Init and Goal need " + std::to_string(num_controls()) + " controls (one per control of " +
                                             control_file_name(controls()) + "), given " + std::to_string(q.init.size()) + " and " +
                                             std::to_string(q.goal.size()));
  set_configuration(states_at(spec_.queries.empty() ? std::vector<double>(num_controls(), 0.5) : spec_.queries[0].init));
  attach_initial_obstacles();
  bound_.update(world_);
}

// A query in the RobotControl form, by control name; unnamed controls stay at 0.5.
void Scene::resolve_named_query() {
  if (spec_.named_robot_controls.empty()) return;
  Query q;
  q.init.assign(num_controls(), 0.5);
  q.goal.assign(num_controls(), 0.5);
  const std::vector<std::string>& names = controls().names();
  for (const auto& [name, values] : spec_.named_robot_controls) {
    auto matches = [&name = name](const std::string& control) {  // "robot/control" or "control"
      return control == name || (name.size() > control.size() + 1 && name.compare(name.size() - control.size(), control.size(), control) == 0 &&
                                 name[name.size() - control.size() - 1] == '/');
    };
    auto it = std::find_if(names.begin(), names.end(), matches);
    if (it == names.end()) throw Error(spec_.file, "<RobotControl name=\"" + name + "\">", "no such control in " + control_file_name(controls()));
    q.init[it - names.begin()] = values.first;
    q.goal[it - names.begin()] = values.second;
  }
  spec_.queries.push_back(q);
}

// Initial attachments hold at the first query's initial configuration.
void Scene::attach_initial_obstacles() {
  for (const AttachSpec& a : spec_.initial_attachments) {
    int robot = -1;
    for (int r = 0; r < num_robots(); ++r)
      if (robot_name(r) == a.robot || std::to_string(r) == a.robot) robot = r;
    if (robot < 0) throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown robot '" + a.robot + "'");
    int link = this->robot(robot).link_index(a.link);
    if (link < 0 && !a.link.empty() && a.link.size() < 6 && std::all_of(a.link.begin(), a.link.end(), ::isdigit)) link = std::stoi(a.link);
    if (link < 0 || link >= static_cast<int>(this->robot(robot).links.size()))
      throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown link '" + a.link + "' of robot '" + a.robot + "'");
    const int obstacle = obstacle_index(a.obstacle);
    if (obstacle < 0) throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown obstacle '" + a.obstacle + "'");
    world_.attach(robot, link, obstacle);
  }
}

std::vector<RobotState> Scene::states_at(const std::vector<double>& controls) const {
  std::vector<RobotState> states;
  parametrisation_.states(controls.data(), states);
  return states;
}

CollisionReport Scene::check(const double* controls, double padding) const {
  thread_local std::vector<RobotState> states;
  parametrisation_.states(controls, states);
  return world_.check(states, padding);
}

int Scene::add_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose) {
  if (!(scale > 0) || !std::isfinite(scale)) throw Error("obstacle '" + urdf + "': scale must be a positive finite number");
  RobotModel model = load_robot_model(resolve_file(urdf, spec_.search_dirs, "obstacle"), scale, spec_.search_dirs);
  const std::string obstacle = name.empty() ? model.name : name;
  return world_.add_obstacle(obstacle, std::move(model), pose, true);
}

void Scene::remove_obstacle(int obstacle) { world_.remove_obstacle(obstacle); }

void Scene::attach(int robot, int link, int obstacle) {
  world_.attach(robot, link, obstacle);
  bound_.update(world_);
}

void Scene::detach(int obstacle) {
  world_.detach(obstacle);
  bound_.update(world_);
}

}  // namespace kautham
