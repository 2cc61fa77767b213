#include "scene.h"

#include <algorithm>
#include <cmath>

#include "error.h"

namespace kautham {
namespace {

Eigen::Isometry3d home_isometry(const HomePose& h) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(h.x, h.y, h.z));
  t.rotate(Eigen::AngleAxisd(h.th, Eigen::Vector3d(h.wx, h.wy, h.wz).normalized()));
  return t;
}

void set_transform(fcl::CollisionObjectd& o, const Eigen::Isometry3d& t) {
  o.setTransform(t.linear(), t.translation());
  o.computeAABB();
}

struct BroadphaseHit {
  const fcl::CollisionObjectd* query = nullptr;
  const fcl::CollisionObjectd* other = nullptr;
};

bool stop_at_first_contact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* hit = static_cast<BroadphaseHit*>(data);
  if (hit->other) return true;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(a, b, request, result) > 0) hit->other = a == hit->query ? b : a;
  return hit->other != nullptr;
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

constexpr int kBaseParameters = 6;  // X Y Z X1 X2 X3

}  // namespace

std::string CollisionReport::describe() const {
  if (free) return "collision-free";
  return robot_part + " collides with " + other;
}

Scene::Scene(ProblemSpec spec) : spec_(std::move(spec)), manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {
  std::vector<double> offsets;
  for (const BodySpec& b : spec_.robots) {
    RobotEntry r;
    r.model = load_robot_model(b.urdf, b.scale, spec_.search_dirs);
    r.name = b.name.empty() ? r.model.name : b.name;
    for (const RobotEntry& other : robots_)
      if (other.name == r.name) throw Error(spec_.file, "line " + std::to_string(b.line), "two robots are named '" + r.name + "': give one a <KauthamName>");
    r.home = home_isometry(b.home);
    std::copy(b.limits, b.limits + 3, r.limits);
    build_parts(r.model, r.parts);
    r.first_parameter = static_cast<int>(parameter_names_.size());
    for (const char* base : {"X", "Y", "Z", "X1", "X2", "X3"}) {
      parameter_names_.push_back(r.name + "/" + base);
      // Orientation offsets default to 0: the base keeps its Home orientation.
      offsets.push_back(base[1] ? 0.0 : 0.5);
    }
    for (int i = 1; i < static_cast<int>(r.model.links.size()); ++i) {
      parameter_names_.push_back(r.name + "/" + r.model.links[i].name);
      offsets.push_back(0.5);
    }
    robots_.push_back(std::move(r));
  }
  default_offsets_ = Eigen::Map<Eigen::VectorXd>(offsets.data(), static_cast<int>(offsets.size()));
  for (const BodySpec& b : spec_.obstacles) {
    ObstacleEntry o = load_obstacle(b.urdf, b.name, b.scale, home_isometry(b.home));
    if (obstacle_index(o.name) >= 0)
      throw Error(spec_.file, "line " + std::to_string(b.line), "two obstacles are named '" + o.name + "': give one a <KauthamName>");
    o.enabled = b.collision_enabled;
    obstacles_.push_back(std::move(o));
  }
  if (spec_.robot_controls.empty()) {
    std::vector<int> controlled;
    for (const RobotEntry& r : robots_) {
      for (int a = 0; a < 3; ++a)
        if (r.limits[a].max > r.limits[a].min) controlled.push_back(r.first_parameter + a);
      for (int i = 1; i < static_cast<int>(r.model.links.size()); ++i)
        if (r.model.links[i].type != JointType::Fixed) controlled.push_back(r.first_parameter + kBaseParameters + i - 1);
    }
    controls_ = ControlSet::one_per_parameter(parameter_names_, controlled, default_offsets_);
  } else {
    controls_ = ControlSet::read(spec_.robot_controls, parameter_names_, default_offsets_);
  }
  for (int r = 0; r < num_robots(); ++r) {
    self_pairs_.push_back(self_pairs(r));
    compute_reach(r);
  }
  refresh_manager();

  // Queries in the RobotControl form, by control name; unnamed controls stay at 0.5.
  if (!spec_.named_robot_controls.empty()) {
    Query q;
    q.init.assign(num_controls(), 0.5);
    q.goal.assign(num_controls(), 0.5);
    for (const auto& [name, values] : spec_.named_robot_controls) {
      const std::vector<std::string>& names = controls_.names();
      auto matches = [&](const std::string& control) {
        return control == name || (name.size() > control.size() + 1 && name.compare(name.size() - control.size(), control.size(), control) == 0 &&
                                       name[name.size() - control.size() - 1] == '/');
      };
      auto it = std::find_if(names.begin(), names.end(), matches);
      if (it == names.end()) throw Error(spec_.file, "<RobotControl name=\"" + name + "\">", "no such control in " + (controls_.file().empty() ? std::string("the default controls") : controls_.file()));
      q.init[it - names.begin()] = values.first;
      q.goal[it - names.begin()] = values.second;
    }
    spec_.queries.push_back(q);
  }
  for (const Query& q : spec_.queries)
    if (q.init.size() != static_cast<size_t>(num_controls()) || q.goal.size() != static_cast<size_t>(num_controls()))
      throw Error(spec_.file, "<Query>", "Init and Goal need " + std::to_string(num_controls()) + " controls (one per control of " +
                                             (controls_.file().empty() ? std::string("the default controls") : controls_.file()) + "), given " +
                                             std::to_string(q.init.size()) + " and " + std::to_string(q.goal.size()));
  // Initial attachments hold at the first query's initial configuration.
  if (!spec_.initial_attachments.empty()) {
    std::vector<double> at = spec_.queries.empty() ? std::vector<double>(num_controls(), 0.5) : spec_.queries[0].init;
    check(at.data());
    for (const AttachSpec& a : spec_.initial_attachments) {
      int robot = -1;
      for (int r = 0; r < num_robots(); ++r)
        if (robots_[r].name == a.robot || std::to_string(r) == a.robot) robot = r;
      if (robot < 0) throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown robot '" + a.robot + "'");
      int link = robots_[robot].model.link_index(a.link);
      if (link < 0 && !a.link.empty() && std::all_of(a.link.begin(), a.link.end(), ::isdigit)) link = std::stoi(a.link);
      if (link < 0 || link >= static_cast<int>(robots_[robot].model.links.size()))
        throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown link '" + a.link + "' of robot '" + a.robot + "'");
      const int obstacle = obstacle_index(a.obstacle);
      if (obstacle < 0) throw Error(spec_.file, "<InitialAttachedObstacle>", "unknown obstacle '" + a.obstacle + "'");
      attach(robot, link, obstacle);
    }
  }
}

Scene::ObstacleEntry Scene::load_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose) {
  ObstacleEntry o;
  o.model = load_robot_model(urdf, scale, spec_.search_dirs);
  o.name = name.empty() ? o.model.name : name;
  o.pose = pose;
  build_parts(o.model, o.parts);
  std::vector<Eigen::Isometry3d> poses;
  const std::vector<double> zeros(o.model.links.size(), 0.0);
  o.model.forward(Eigen::Isometry3d::Identity(), zeros.data(), poses);
  for (Part& p : o.parts) {
    p.offset = poses[p.link] * p.offset;  // obstacles keep their joints at zero: parts in the obstacle frame
    o.radius = std::max(o.radius, p.offset.translation().norm() + bounding_radius(*p.object->collisionGeometry()));
  }
  place_obstacle(o);
  return o;
}

int Scene::add_obstacle(const std::string& urdf, const std::string& name, double scale, const Eigen::Isometry3d& pose) {
  if (!(scale > 0)) throw Error("obstacle '" + urdf + "': scale must be positive");
  const std::string path = resolve_file(urdf, spec_.search_dirs, "AddObstacle");
  ObstacleEntry o = load_obstacle(path, name, scale, pose);
  if (obstacle_index(o.name) >= 0) throw Error("an obstacle named '" + o.name + "' exists already");
  obstacles_.push_back(std::move(o));
  refresh_manager();
  return num_obstacles() - 1;
}

void Scene::remove_obstacle(int obstacle) {
  if (obstacles_[obstacle].attached_robot >= 0) throw Error("obstacle '" + obstacles_[obstacle].name + "' is attached: detach it first");
  obstacles_.erase(obstacles_.begin() + obstacle);
  refresh_manager();
}

int Scene::obstacle_index(const std::string& name) const {
  for (size_t i = 0; i < obstacles_.size(); ++i)
    if (obstacles_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Scene::build_parts(const RobotModel& model, std::vector<Part>& parts) {
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    for (const Shape& s : model.links[l].shapes) {
      Part p;
      p.object = std::make_unique<fcl::CollisionObjectd>(geometry_.geometry(s));
      p.offset = s.origin;
      p.link = l;
      parts.push_back(std::move(p));
    }
  build_padded(model, parts);
}

void Scene::build_padded(const RobotModel& model, std::vector<Part>& parts) {
  size_t i = 0;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    for (const Shape& s : model.links[l].shapes) parts[i++].padded = std::make_unique<fcl::CollisionObjectd>(geometry_.geometry(s, padding_));
}

void Scene::set_padding(double metres) {
  padding_ = metres;
  for (RobotEntry& r : robots_) build_padded(r.model, r.parts);
  for (ObstacleEntry& o : obstacles_) build_padded(o.model, o.parts);
}

void Scene::place_obstacle(ObstacleEntry& o) {
  for (Part& p : o.parts) set_transform(*p.object, o.pose * p.offset);
}

void Scene::refresh_manager() {
  manager_->clear();
  std::vector<fcl::CollisionObjectd*> objects;
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    ObstacleEntry& o = obstacles_[i];
    for (Part& p : o.parts) p.object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    if (!o.enabled || o.attached_robot >= 0) continue;
    for (Part& p : o.parts) objects.push_back(p.object.get());
  }
  manager_->registerObjects(objects);
  manager_->setup();
}

std::vector<std::pair<int, int>> Scene::self_pairs(int robot) const {
  const RobotEntry& r = robots_[robot];
  const RobotModel& m = r.model;
  auto group_top = [&](int link) {
    while (m.links[link].parent >= 0 && m.links[link].type == JointType::Fixed) link = m.links[link].parent;
    return link;
  };
  auto adjacent = [&](int a, int b) {  // same rigid body, or bodies joined by one moving joint
    const int ta = group_top(a), tb = group_top(b);
    if (ta == tb) return true;
    return (m.links[ta].parent >= 0 && group_top(m.links[ta].parent) == tb) ||
           (m.links[tb].parent >= 0 && group_top(m.links[tb].parent) == ta);
  };
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < r.parts.size(); ++i)
    for (size_t j = i + 1; j < r.parts.size(); ++j)
      if (!adjacent(r.parts[i].link, r.parts[j].link)) pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
  return pairs;
}

void Scene::compute_reach(int robot) {
  RobotEntry& r = robots_[robot];
  const RobotModel& m = r.model;
  const int n = static_cast<int>(m.links.size());
  std::vector<double> radius(n, 0.0);
  for (const Part& p : r.parts)
    radius[p.link] = std::max(radius[p.link], p.offset.translation().norm() + bounding_radius(*p.object->collisionGeometry()));
  for (const ObstacleEntry& o : obstacles_)
    if (o.attached_robot == robot)
      radius[o.attached_link] = std::max(radius[o.attached_link], o.attach_offset.translation().norm() + o.radius);
  // Length of the chain from link a's frame to link b's frame, whatever the joint values.
  auto step = [&](int l) {
    const Link& k = m.links[l];
    return k.joint_origin.translation().norm() + (k.type == JointType::Prismatic ? std::max(std::abs(k.lower), std::abs(k.upper)) : 0.0);
  };
  r.reach.assign(n, 0.0);
  for (int b = 0; b < n; ++b) {
    double chain = 0;
    for (int a = b; a >= 0; a = m.links[a].parent) {
      r.reach[a] = std::max(r.reach[a], chain + radius[b]);
      chain += step(a);
    }
  }
}

void Scene::set_controls_file(const std::string& path) {
  controls_ = ControlSet::read(path, parameter_names_, default_offsets_);
}

void Scene::states_from_controls(const double* controls, std::vector<RobotState>& states) const {
  states_from_parameters(controls_.parameters(controls), states);
}

void Scene::states_from_parameters(const Eigen::VectorXd& p, std::vector<RobotState>& states) const {
  states.resize(robots_.size());
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotEntry& r = robots_[i];
    const int k = r.first_parameter;
    Eigen::Vector3d position;
    for (int a = 0; a < 3; ++a) position[a] = r.limits[a].min + p[k + a] * (r.limits[a].max - r.limits[a].min);
    const double p1 = p[k + 3], p2 = p[k + 4], p3 = p[k + 5];
    const Eigen::Quaterniond q(std::sqrt(1 - p1) * std::cos(M_PI * p3), std::sqrt(p1) * std::sin(2 * M_PI * p2),
                               std::sqrt(p1) * std::cos(2 * M_PI * p2), std::sqrt(1 - p1) * std::sin(M_PI * p3));
    RobotState& s = states[i];
    s.root = r.home;
    s.root.translate(position);
    s.root.rotate(q.normalized());
    s.orientation = Eigen::Quaterniond(r.home.linear()) * q.normalized();
    s.joints.resize(r.model.links.size() - 1);
    for (size_t l = 1; l < r.model.links.size(); ++l) {
      const Link& link = r.model.links[l];
      s.joints[l - 1] = link.type == JointType::Fixed ? 0.0 : link.lower + p[k + kBaseParameters + l - 1] * (link.upper - link.lower);
    }
  }
}

Eigen::VectorXd Scene::parameters_from_states(const std::vector<RobotState>& states) const {
  Eigen::VectorXd p = default_offsets_;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotEntry& r = robots_[i];
    const int k = r.first_parameter;
    const Eigen::Isometry3d local = r.home.inverse() * states[i].root;
    for (int a = 0; a < 3; ++a) {
      const double range = r.limits[a].max - r.limits[a].min;
      p[k + a] = range > 0 ? std::clamp((local.translation()[a] - r.limits[a].min) / range, 0.0, 1.0) : 0.5;
    }
    Eigen::Quaterniond q(local.linear());
    if (q.z() < 0 || (q.z() == 0 && q.w() < 0)) q.coeffs() = -q.coeffs();
    const double p1 = std::clamp(q.x() * q.x() + q.y() * q.y(), 0.0, 1.0);
    const double two_pi = 2 * M_PI;
    p[k + 3] = p1;
    p[k + 4] = p1 > 1e-12 ? std::fmod(std::atan2(q.x(), q.y()) + two_pi, two_pi) / two_pi : 0.0;
    p[k + 5] = std::atan2(q.z(), q.w()) / M_PI;
    for (size_t l = 1; l < r.model.links.size(); ++l) {
      const Link& link = r.model.links[l];
      const double range = link.upper - link.lower;
      p[k + kBaseParameters + l - 1] = range > 0 ? std::clamp((states[i].joints[l - 1] - link.lower) / range, 0.0, 1.0) : 0.5;
    }
  }
  return p;
}

std::vector<double> Scene::row(const std::vector<RobotState>& states) const {
  std::vector<double> values;
  for (const RobotState& s : states) {
    const Eigen::Quaterniond& q = s.orientation;
    const Eigen::Vector3d t = s.root.translation();
    values.insert(values.end(), {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()});
    values.insert(values.end(), s.joints.begin(), s.joints.end());
  }
  return values;
}

std::vector<std::string> Scene::row_names() const {
  std::vector<std::string> names;
  for (const RobotEntry& r : robots_) {
    for (const char* base : {"x", "y", "z", "qx", "qy", "qz", "qw"}) names.push_back(r.name + "/" + base);
    for (size_t l = 1; l < r.model.links.size(); ++l) names.push_back(r.name + "/" + r.model.links[l].name);
  }
  return names;
}

void Scene::link_poses(const RobotState& state, int r, std::vector<Eigen::Isometry3d>& poses) const {
  robots_[r].model.forward(state.root, state.joints.data(), poses);
}

CollisionReport Scene::check(const double* controls, bool padded) {
  thread_local std::vector<RobotState> states;
  states_from_controls(controls, states);
  return check_states(states, padded);
}

std::vector<RobotState> Scene::states_from_row(const std::vector<double>& row) const {
  if (row.size() != row_names().size())
    throw Error("a configuration row has " + std::to_string(row_names().size()) + " values (see PathDofNames), given " + std::to_string(row.size()));
  std::vector<RobotState> states(robots_.size());
  size_t k = 0;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const Eigen::Quaterniond q(row[k + 6], row[k + 3], row[k + 4], row[k + 5]);
    if (q.norm() < 1e-9) throw Error("the quaternion of robot " + robots_[i].name + " in the row is zero");
    states[i].orientation = q.normalized();
    states[i].root = Eigen::Isometry3d::Identity();
    states[i].root.translate(Eigen::Vector3d(row[k], row[k + 1], row[k + 2]));
    states[i].root.rotate(states[i].orientation);
    k += 7;
    states[i].joints.assign(row.begin() + k, row.begin() + k + robots_[i].model.links.size() - 1);
    k += robots_[i].model.links.size() - 1;
  }
  return states;
}

CollisionReport Scene::check_states(const std::vector<RobotState>& states, bool padded) {
  ++checks_;
  // The moving geometry: exact, or grown by the padding.
  auto moving = [padded](const Part& p) -> fcl::CollisionObjectd& { return padded ? *p.padded : *p.object; };
  for (size_t i = 0; i < robots_.size(); ++i) {
    RobotEntry& r = robots_[i];
    r.model.forward(states[i].root, states[i].joints.data(), r.poses);
    for (Part& p : r.parts) set_transform(moving(p), r.poses[p.link] * p.offset);
  }
  for (ObstacleEntry& o : obstacles_)
    if (o.attached_robot >= 0) {
      o.pose = robots_[o.attached_robot].poses[o.attached_link] * o.attach_offset;
      for (Part& p : o.parts) set_transform(moving(p), o.pose * p.offset);
    }
  CollisionReport report;
  auto against_world = [&](fcl::CollisionObjectd* object) -> const fcl::CollisionObjectd* {
    BroadphaseHit hit;
    hit.query = object;
    manager_->collide(object, &hit, stop_at_first_contact);
    return hit.other;
  };
  auto obstacle_of = [&](const fcl::CollisionObjectd* o) { return obstacles_[reinterpret_cast<intptr_t>(o->getUserData())].name; };
  for (size_t i = 0; i < robots_.size(); ++i) {
    RobotEntry& r = robots_[i];
    for (Part& p : r.parts)
      if (const fcl::CollisionObjectd* other = against_world(&moving(p)))
        return {false, static_cast<int>(i), r.name + "/" + r.model.links[p.link].name, obstacle_of(other)};
    for (const auto& [a, b] : self_pairs_[i])
      if (collide(moving(r.parts[a]), moving(r.parts[b])))
        return {false, static_cast<int>(i), r.name + "/" + r.model.links[r.parts[a].link].name,
                r.name + "/" + r.model.links[r.parts[b].link].name};
  }
  for (const ObstacleEntry& o : obstacles_) {
    if (o.attached_robot < 0 || !o.enabled) continue;
    for (const Part& p : o.parts) {
      if (const fcl::CollisionObjectd* other = against_world(&moving(p)))
        return {false, o.attached_robot, o.name + " (attached)", obstacle_of(other)};
      for (size_t i = 0; i < robots_.size(); ++i)
        for (const Part& rp : robots_[i].parts) {
          if (static_cast<int>(i) == o.attached_robot &&
              std::find(o.ignored_links.begin(), o.ignored_links.end(), rp.link) != o.ignored_links.end())
            continue;
          if (collide(moving(p), moving(rp)))
            return {false, o.attached_robot, o.name + " (attached)", robots_[i].name + "/" + robots_[i].model.links[rp.link].name};
        }
    }
  }
  for (size_t i = 0; i < robots_.size(); ++i)
    for (size_t j = i + 1; j < robots_.size(); ++j)
      for (const Part& a : robots_[i].parts)
        for (const Part& b : robots_[j].parts)
          if (collide(moving(a), moving(b)))
            return {false, static_cast<int>(i), robots_[i].name + "/" + robots_[i].model.links[a.link].name,
                    robots_[j].name + "/" + robots_[j].model.links[b.link].name};
  return report;
}

double Scene::max_displacement(const double* from, const double* to) const {
  const int n = num_controls();
  const Eigen::VectorXd dc = Eigen::Map<const Eigen::VectorXd>(to, n) - Eigen::Map<const Eigen::VectorXd>(from, n);
  const Eigen::VectorXd dp = (controls_.matrix() * dc).cwiseAbs();  // clamping only shortens motions
  double worst = 0;
  for (const RobotEntry& r : robots_) {
    const int k = r.first_parameter;
    double translation = 0;
    for (int a = 0; a < 3; ++a) translation += dp[k + a] * (r.limits[a].max - r.limits[a].min);
    // Exact for a yaw-only base (X1 = 0: yaw = 2 pi X3); a bound of the same form otherwise.
    const double rotation = 2 * M_PI * (dp[k + 3] + dp[k + 4] + dp[k + 5]);
    double d = translation + rotation * r.reach[0];
    for (size_t l = 1; l < r.model.links.size(); ++l) {
      const Link& link = r.model.links[l];
      const double dq = dp[k + kBaseParameters + l - 1] * (link.upper - link.lower);
      if (link.type == JointType::Revolute) d += dq * r.reach[l];
      else if (link.type == JointType::Prismatic) d += dq;
    }
    worst = std::max(worst, d);
  }
  return worst;
}

void Scene::set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose) {
  ObstacleEntry& o = obstacles_[obstacle];
  if (o.attached_robot >= 0) throw Error("obstacle '" + o.name + "' is attached to a robot: detach it before moving it");
  o.pose = pose;
  place_obstacle(o);
  manager_->update();
}

std::vector<PlacedShape> Scene::placed_shapes() const {
  std::vector<PlacedShape> out;
  for (const RobotEntry& r : robots_) {
    if (r.poses.empty()) continue;
    for (size_t l = 0; l < r.model.links.size(); ++l) {
      const Link& link = r.model.links[l];
      for (const Shape& shape : link.visuals.empty() ? link.shapes : link.visuals)
        out.push_back({shape, r.poses[l] * shape.origin, r.name, true, false});
    }
  }
  for (const ObstacleEntry& o : obstacles_) {
    size_t part = 0;  // parts follow the links' shapes in order
    for (const Link& link : o.model.links)
      for (const Shape& shape : link.shapes) out.push_back({shape, o.pose * o.parts[part++].offset, o.name, false, o.attached_robot >= 0});
  }
  return out;
}

void Scene::set_robot_home(int robot, const Eigen::Isometry3d& home) { robots_[robot].home = home; }

void Scene::attach(int robot, int link, int obstacle) {
  ObstacleEntry& o = obstacles_[obstacle];
  if (o.attached_robot >= 0) throw Error("obstacle '" + o.name + "' is already attached");
  RobotEntry& r = robots_[robot];
  if (r.poses.empty()) {
    const std::vector<double> mid(num_controls(), 0.5);
    check(mid.data());
  }
  o.attached_robot = robot;
  o.attached_link = link;
  o.attach_offset = r.poses[link].inverse() * o.pose;
  // Not checked against the body it hangs from, nor what hangs below it (the gripper's fingers).
  o.ignored_links = r.model.rigid_group(link);
  for (int l = 0; l < static_cast<int>(r.model.links.size()); ++l)
    if (r.model.is_descendant(l, link) && std::find(o.ignored_links.begin(), o.ignored_links.end(), l) == o.ignored_links.end())
      o.ignored_links.push_back(l);
  refresh_manager();
  compute_reach(robot);
}

void Scene::detach(int obstacle) {
  ObstacleEntry& o = obstacles_[obstacle];
  if (o.attached_robot < 0) throw Error("obstacle '" + o.name + "' is not attached");
  const int robot = o.attached_robot;
  o.pose = robots_[robot].poses[o.attached_link] * o.attach_offset;
  o.attached_robot = o.attached_link = -1;
  o.ignored_links.clear();
  place_obstacle(o);
  refresh_manager();
  compute_reach(robot);
}

}  // namespace kautham
