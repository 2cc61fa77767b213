#include "scene.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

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
  std::vector<RobotModel> robot_models, obstacle_models;
  std::vector<const RobotModel*> all_models;
  for (const BodySpec& b : spec_.robots) robot_models.push_back(load_robot_model(b.urdf, b.scale, spec_.search_dirs));
  for (const BodySpec& b : spec_.obstacles) obstacle_models.push_back(load_robot_model(b.urdf, b.scale, spec_.search_dirs));
  for (const auto* models : {&robot_models, &obstacle_models})
    for (const RobotModel& m : *models) all_models.push_back(&m);
  world_.prefetch_geometry(all_models);
  for (size_t i = 0; i < spec_.robots.size(); ++i) {
    const BodySpec& b = spec_.robots[i];
    RobotModel& model = robot_models[i];
    spec_.warnings.insert(spec_.warnings.end(), model.warnings.begin(), model.warnings.end());
    const std::string name = b.name.empty() ? model.name : b.name;
    for (int r = 0; r < num_robots(); ++r)
      if (robot_name(r) == name) throw Error(spec_.file, "line " + std::to_string(b.line), "two robots are named '" + name + "': give one a <KauthamName>");
    parametrisation_.add_robot(name, home_pose(b.home), b.limits, model);
    rows_.add_robot(name, model);
    world_.add_robot(name, std::move(model));
  }
  std::unordered_set<std::string> taken;                 // obstacle names so far
  std::unordered_map<std::string, int> next_copy;         // name -> the first suffix not yet tried
  for (size_t i = 0; i < spec_.obstacles.size(); ++i) {
    const BodySpec& b = spec_.obstacles[i];
    RobotModel& model = obstacle_models[i];
    spec_.warnings.insert(spec_.warnings.end(), model.warnings.begin(), model.warnings.end());
    std::string name = b.name.empty() ? model.name : b.name;
    // Kautham keeps one obstacle per name (the later ones vanish); here every one stays, renamed.
    // Hashed, each suffix tried once per name: 20,000 copies are renamed in linear time.
    if (taken.count(name)) {
      int& k = next_copy.emplace(name, 2).first->second;
      while (taken.count(name + "_" + std::to_string(k))) ++k;
      const std::string renamed = name + "_" + std::to_string(k++);
      spec_.warnings.push_back(spec_.file + ": line " + std::to_string(b.line) + ": a second obstacle named '" + name + "' is named '" +
                               renamed + "' (give it a <KauthamName> to choose)");
      name = renamed;
    }
    taken.insert(name);
    obstacle_dofs_.add_robot(name, home_pose(b.home), b.limits, model);
    world_.add_obstacle(name, std::move(model), home_pose(b.home), b.collision_enabled, false);
  }
  world_.rebuild();
  parametrisation_.set_controls(spec_.robot_controls.empty() ? parametrisation_.default_controls()
                                                             : parametrisation_.read_controls(spec_.robot_controls));
  for (std::string& w : parametrisation_.mimic_conflicts(controls())) spec_.warnings.push_back(std::move(w));
  obstacle_dofs_.set_controls(spec_.obstacle_controls.empty() ? obstacle_dofs_.no_controls() : obstacle_dofs_.read_controls(spec_.obstacle_controls));
  resolve_queries();
  // Obstacles where the first query's obstacle controls put them (those their control set moves).
  const Query* first = spec_.queries.empty() ? nullptr : &spec_.queries[0];
  if (obstacle_controls().size() > 0)
    place_obstacles(first && !first->init_obstacles.empty() ? first->init_obstacles : std::vector<double>(obstacle_controls().size(), 0.5));
  const Query* query = robot_query();
  set_configuration(states_at(query ? query->init : std::vector<double>(num_controls(), 0.5)));
  attach_initial_obstacles();
  bound_.update(world_);
}

namespace {
// Control values given by name, the others at 0.5.
std::vector<double> by_name(const std::vector<NamedControl>& named, const ControlSet& controls, bool goal, const std::string& file) {
  std::vector<double> values(controls.size(), 0.5);
  const std::vector<std::string>& names = controls.names();
  for (const NamedControl& n : named) {
    auto matches = [&n](const std::string& control) {  // "robot/control" or "control"
      return control == n.name || (n.name.size() > control.size() + 1 && n.name.compare(n.name.size() - control.size(), control.size(), control) == 0 &&
                                   n.name[n.name.size() - control.size() - 1] == '/');
    };
    auto it = std::find_if(names.begin(), names.end(), matches);
    if (it == names.end())
      throw Error(file, "line " + std::to_string(n.line), "no control '" + n.name + "' in " + control_file_name(controls));
    values[it - names.begin()] = goal ? n.goal : n.init;
  }
  return values;
}
}  // namespace

// Queries in the RobotControl/ObstacleControl form become vectors; every vector is checked.
void Scene::resolve_queries() {
  for (Query& q : spec_.queries) {
    if (!q.named_robot_controls.empty()) {
      q.init = by_name(q.named_robot_controls, controls(), false, spec_.file);
      q.goal = by_name(q.named_robot_controls, controls(), true, spec_.file);
    }
    if (!q.named_obstacle_controls.empty()) q.init_obstacles = by_name(q.named_obstacle_controls, obstacle_controls(), false, spec_.file);
    if ((!q.init.empty() || !q.goal.empty()) &&
        (q.init.size() != static_cast<size_t>(num_controls()) || q.goal.size() != static_cast<size_t>(num_controls())))
      throw Error(spec_.file, "<Query>", "Init and Goal need " + std::to_string(num_controls()) + " controls (one per control of " +
                                             control_file_name(controls()) + "), given " + std::to_string(q.init.size()) + " and " +
                                             std::to_string(q.goal.size()));
    if (!q.init_obstacles.empty() && q.init_obstacles.size() != static_cast<size_t>(obstacle_controls().size()))
      throw Error(spec_.file, "<Query>", "InitObs needs " + std::to_string(obstacle_controls().size()) + " values (one per control of " +
                                             control_file_name(obstacle_controls()) + "), given " + std::to_string(q.init_obstacles.size()));
  }
}

const Query* Scene::robot_query() const {
  for (const Query& q : spec_.queries)
    if (!q.init.empty()) return &q;
  return nullptr;
}

void Scene::place_obstacles(const std::vector<double>& values) {
  if (values.size() != static_cast<size_t>(obstacle_controls().size()))
    throw Error("the obstacle controls are " + std::to_string(obstacle_controls().size()) + " (" + control_file_name(obstacle_controls()) +
                "), given " + std::to_string(values.size()));
  std::vector<RobotState> states;
  obstacle_dofs_.states(values.data(), states);
  for (int i = 0; i < obstacle_dofs_.num_robots(); ++i) {
    const int obstacle = obstacle_index(obstacle_dofs_.robot(i).name);
    if (obstacle_dofs_.base_moves(i) && obstacle >= 0 && !world_.is_attached(obstacle)) world_.set_obstacle_pose(obstacle, states[i].root);
  }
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

double Scene::extent() const {
  Eigen::AlignedBox3d reach;
  for (int r = 0; r < num_robots(); ++r) {
    const RobotDofs& dofs = parametrisation_.robot(r);
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(bound_.reach(r));
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) p[a] = (corner >> a) & 1 ? dofs.base_max[a] : dofs.base_min[a];
      const Eigen::Vector3d world = dofs.home * p;
      reach.extend(world - grow);
      reach.extend(world + grow);
    }
  }
  // An obstacle no robot can reach does not widen the scene (1 km away, it made the resolution
  // coarse enough that an arm found no path).
  Eigen::AlignedBox3d box = world_.obstacles_box(reach);
  if (!reach.isEmpty()) box.extend(reach);
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

CollisionReport Scene::check(const double* controls) const {
  thread_local std::vector<RobotState> states;
  parametrisation_.states(controls, states);
  return world_.check(states);
}

double Scene::clearance(const double* controls, double cap) const {
  thread_local std::vector<RobotState> states;
  parametrisation_.states(controls, states);
  return world_.clearance(states, cap);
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
