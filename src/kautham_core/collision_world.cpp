#include "collision_world.h"

#include <algorithm>

#include "error.h"

namespace kautham {
namespace {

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

// A moving part of one check, grown by the padding; a mesh cannot be grown, so it is checked for
// coming closer than `margin` (the padding) instead.
struct Moving {
  std::unique_ptr<fcl::CollisionObjectd> object;
  double margin = 0;
};
using Objects = std::vector<Moving>;

bool closer_than(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double margin) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  return fcl::distance(&a, &b, request, result) < margin;  // negative when they collide
}

bool intersect(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

bool collide(const Moving& a, const Moving& b) {
  const double margin = a.margin + b.margin;
  if (margin == 0) return intersect(*a.object, *b.object);
  fcl::AABBd box = a.object->getAABB();
  box.expand(fcl::Vector3d::Constant(margin));
  return box.overlap(b.object->getAABB()) && closer_than(*a.object, *b.object, margin);
}

}  // namespace

// The moving objects of one check: the robots' parts and the carried obstacles' parts, grown by
// `padding`. Kept for reuse by later checks with the same padding.
struct CollisionWorld::Scratch {
  double padding = 0;
  std::vector<std::vector<Eigen::Isometry3d>> poses;  // per robot, per link
  std::vector<Objects> robot_objects;                 // per robot, per part
  std::vector<Objects> carried_objects;               // per obstacle, per part; empty when not carried
  // The obstacles that stand still, their primitives grown by the padding (nullptr for a mesh):
  // a robot mesh, which cannot be grown itself, is checked against these instead.
  std::vector<std::vector<std::unique_ptr<fcl::CollisionObjectd>>> grown_obstacles;
};

std::string CollisionReport::describe() const {
  if (free) return "collision-free";
  return robot_part + " collides with " + other;
}

CollisionWorld::CollisionWorld() : broadphase_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {}
CollisionWorld::~CollisionWorld() = default;

// Parts in the link frame (robots: no frames given) or in the body frame (obstacles: each link's frame).
std::vector<CollisionWorld::Part> CollisionWorld::make_parts(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_frames) {
  std::vector<Part> parts;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    for (const Shape& s : model.links[l].shapes)
      parts.push_back({geometry_.geometry(s), s, link_frames.empty() ? s.origin : link_frames[l] * s.origin, l});
  return parts;
}

void CollisionWorld::add_robot(const std::string& name, RobotModel model) {
  Robot r;
  r.name = name;
  r.model = std::move(model);
  r.parts = make_parts(r.model, {});
  r.self_pairs = self_pairs(r);
  robots_.push_back(std::move(r));
  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.clear();
}

int CollisionWorld::add_obstacle(const std::string& name, RobotModel model, const Eigen::Isometry3d& pose, bool enabled) {
  if (obstacle_index(name) >= 0) throw Error("an obstacle named '" + name + "' exists already");
  Obstacle o;
  o.name = name;
  o.model = std::move(model);
  o.pose = pose;
  o.enabled = enabled;
  const std::vector<double> zeros(o.model.links.size(), 0.0);  // obstacles keep their joints at zero
  o.model.forward(Eigen::Isometry3d::Identity(), zeros.data(), o.link_frames);
  o.parts = make_parts(o.model, o.link_frames);
  for (const Part& p : o.parts) {
    o.objects.push_back(std::make_unique<fcl::CollisionObjectd>(p.geometry));
    o.radius = std::max(o.radius, p.offset.translation().norm() + bounding_radius(*p.geometry));
  }
  place(o);
  obstacles_.push_back(std::move(o));
  rebuild_broadphase();
  return num_obstacles() - 1;
}

void CollisionWorld::remove_obstacle(int obstacle) {
  if (is_attached(obstacle)) throw Error("obstacle '" + obstacles_[obstacle].name + "' is attached: detach it first");
  obstacles_.erase(obstacles_.begin() + obstacle);
  rebuild_broadphase();
}

int CollisionWorld::obstacle_index(const std::string& name) const {
  for (size_t i = 0; i < obstacles_.size(); ++i)
    if (obstacles_[i].name == name) return static_cast<int>(i);
  return -1;
}

void CollisionWorld::place(Obstacle& o) {
  for (size_t k = 0; k < o.parts.size(); ++k) set_transform(*o.objects[k], o.pose * o.parts[k].offset);
}

void CollisionWorld::set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose) {
  Obstacle& o = obstacles_[obstacle];
  if (o.carrier >= 0) throw Error("obstacle '" + o.name + "' is attached to a robot: detach it before moving it");
  o.pose = pose;
  place(o);
  broadphase_->update();
  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.clear();  // their grown obstacles stood at the old pose
}

Eigen::Isometry3d CollisionWorld::obstacle_pose(int obstacle) const {
  const Obstacle& o = obstacles_[obstacle];
  return o.carrier >= 0 ? robots_[o.carrier].poses[o.link] * o.offset : o.pose;
}

void CollisionWorld::rebuild_broadphase() {
  broadphase_->clear();
  std::vector<fcl::CollisionObjectd*> objects;
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    Obstacle& o = obstacles_[i];
    for (auto& object : o.objects) object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    if (!o.enabled || o.carrier >= 0) continue;
    for (auto& object : o.objects) objects.push_back(object.get());
  }
  broadphase_->registerObjects(objects);
  broadphase_->setup();
  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.clear();  // the carried objects changed
}

void CollisionWorld::set_configuration(const std::vector<RobotState>& states) {
  if (states.size() != robots_.size()) throw Error("a configuration of " + std::to_string(states.size()) + " robots, the problem has " + std::to_string(robots_.size()));
  for (size_t i = 0; i < robots_.size(); ++i) robots_[i].model.forward(states[i].root, states[i].joints.data(), robots_[i].poses);
}

void CollisionWorld::attach(int robot, int link, int obstacle) {
  Obstacle& o = obstacles_[obstacle];
  if (o.carrier >= 0) throw Error("obstacle '" + o.name + "' is already attached");
  const Robot& r = robots_[robot];
  if (r.poses.empty()) throw Error("the robots have no configuration yet");
  o.carrier = robot;
  o.link = link;
  o.offset = r.poses[link].inverse() * o.pose;
  // Not checked against the body it hangs from, nor what hangs below it (the gripper's fingers).
  o.ignored_links = r.model.rigid_group(link);
  for (int l = 0; l < static_cast<int>(r.model.links.size()); ++l)
    if (r.model.is_descendant(l, link) && std::find(o.ignored_links.begin(), o.ignored_links.end(), l) == o.ignored_links.end())
      o.ignored_links.push_back(l);
  rebuild_broadphase();
}

void CollisionWorld::detach(int obstacle) {
  Obstacle& o = obstacles_[obstacle];
  if (o.carrier < 0) throw Error("obstacle '" + o.name + "' is not attached");
  o.pose = obstacle_pose(obstacle);
  o.carrier = o.link = -1;
  o.ignored_links.clear();
  place(o);
  rebuild_broadphase();
}

Eigen::AlignedBox3d CollisionWorld::obstacles_box() const {
  Eigen::AlignedBox3d box;
  for (const Obstacle& o : obstacles_)
    if (o.carrier < 0)
      for (const auto& object : o.objects) {
        box.extend(object->getAABB().min_);
        box.extend(object->getAABB().max_);
      }
  return box;
}

std::vector<double> CollisionWorld::link_radii(int robot) const {
  const Robot& r = robots_[robot];
  std::vector<double> radius(r.model.links.size(), 0.0);
  for (const Part& p : r.parts) radius[p.link] = std::max(radius[p.link], p.offset.translation().norm() + bounding_radius(*p.geometry));
  for (const Obstacle& o : obstacles_)
    if (o.carrier == robot) radius[o.link] = std::max(radius[o.link], o.offset.translation().norm() + o.radius);
  return radius;
}

std::vector<std::pair<int, int>> CollisionWorld::self_pairs(const Robot& r) const {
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

std::unique_ptr<CollisionWorld::Scratch> CollisionWorld::take_scratch(double padding) const {
  {
    std::lock_guard<std::mutex> lock(scratch_mutex_);
    for (auto it = idle_scratch_.begin(); it != idle_scratch_.end(); ++it)
      if ((*it)->padding == padding) {
        std::unique_ptr<Scratch> s = std::move(*it);
        idle_scratch_.erase(it);
        return s;
      }
  }
  auto s = std::make_unique<Scratch>();
  s->padding = padding;
  auto moving = [padding](const Part& p) {
    std::shared_ptr<fcl::CollisionGeometryd> grown = padding > 0 ? primitive_geometry(p.shape, padding) : nullptr;
    return Moving{std::make_unique<fcl::CollisionObjectd>(grown ? grown : p.geometry), grown || padding == 0 ? 0.0 : padding};
  };
  s->poses.resize(robots_.size());
  for (const Robot& r : robots_) {
    s->robot_objects.emplace_back();
    for (const Part& p : r.parts) s->robot_objects.back().push_back(moving(p));
  }
  for (const Obstacle& o : obstacles_) {
    s->carried_objects.emplace_back();
    s->grown_obstacles.emplace_back();
    if (o.carrier >= 0)
      for (const Part& p : o.parts) s->carried_objects.back().push_back(moving(p));
    else if (padding > 0)
      for (const Part& p : o.parts) {
        std::unique_ptr<fcl::CollisionObjectd> grown;
        if (auto geometry = primitive_geometry(p.shape, padding)) {
          grown = std::make_unique<fcl::CollisionObjectd>(geometry);
          set_transform(*grown, o.pose * p.offset);
        }
        s->grown_obstacles.back().push_back(std::move(grown));
      }
  }
  return s;
}

void CollisionWorld::return_scratch(std::unique_ptr<Scratch> scratch) const {
  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.push_back(std::move(scratch));
}

CollisionReport CollisionWorld::check(const std::vector<RobotState>& states, double padding) const {
  if (states.size() != robots_.size()) throw Error("a configuration of " + std::to_string(states.size()) + " robots, the problem has " + std::to_string(robots_.size()));
  checks_.fetch_add(1, std::memory_order_relaxed);
  std::unique_ptr<Scratch> s = take_scratch(padding);
  for (size_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    r.model.forward(states[i].root, states[i].joints.data(), s->poses[i]);
    for (size_t k = 0; k < r.parts.size(); ++k) set_transform(*s->robot_objects[i][k].object, s->poses[i][r.parts[k].link] * r.parts[k].offset);
  }
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    if (o.carrier < 0) continue;
    const Eigen::Isometry3d pose = s->poses[o.carrier][o.link] * o.offset;
    for (size_t k = 0; k < o.parts.size(); ++k) set_transform(*s->carried_objects[i][k].object, pose * o.parts[k].offset);
  }
  auto against_world = [&](const Moving& part) -> const fcl::CollisionObjectd* {
    if (part.margin > 0) {  // a mesh: against the grown obstacles, or measured against a mesh obstacle
      fcl::AABBd reach = part.object->getAABB();
      reach.expand(fcl::Vector3d::Constant(part.margin));
      for (size_t i = 0; i < obstacles_.size(); ++i) {
        const Obstacle& o = obstacles_[i];
        if (!o.enabled || o.carrier >= 0) continue;
        for (size_t k = 0; k < o.objects.size(); ++k) {
          if (!reach.overlap(o.objects[k]->getAABB())) continue;
          const fcl::CollisionObjectd* grown = s->grown_obstacles[i][k].get();
          if (grown ? intersect(*part.object, *grown) : closer_than(*part.object, *o.objects[k], part.margin)) return o.objects[k].get();
        }
      }
      return nullptr;
    }
    BroadphaseHit hit;
    hit.query = part.object.get();
    broadphase_->collide(part.object.get(), &hit, stop_at_first_contact);
    return hit.other;
  };
  auto obstacle_of = [&](const fcl::CollisionObjectd* o) { return obstacles_[reinterpret_cast<intptr_t>(o->getUserData())].name; };
  auto link_name = [&](size_t robot, int link) { return robots_[robot].name + "/" + robots_[robot].model.links[link].name; };
  CollisionReport report;
  auto found = [&](int robot, std::string part, std::string other) {
    report = {false, robot, std::move(part), std::move(other)};
    return true;
  };
  auto first_collision = [&]() {
    for (size_t i = 0; i < robots_.size(); ++i) {
      const Robot& r = robots_[i];
      const Objects& objects = s->robot_objects[i];
      for (size_t k = 0; k < r.parts.size(); ++k)
        if (const fcl::CollisionObjectd* other = against_world(objects[k]))
          return found(static_cast<int>(i), link_name(i, r.parts[k].link), obstacle_of(other));
      for (const auto& [a, b] : r.self_pairs)
        if (collide(objects[a], objects[b])) return found(static_cast<int>(i), link_name(i, r.parts[a].link), link_name(i, r.parts[b].link));
    }
    for (size_t o = 0; o < obstacles_.size(); ++o) {
      const Obstacle& carried = obstacles_[o];
      if (carried.carrier < 0 || !carried.enabled) continue;
      for (const Moving& object : s->carried_objects[o]) {
        if (const fcl::CollisionObjectd* other = against_world(object))
          return found(carried.carrier, carried.name + " (attached)", obstacle_of(other));
        for (size_t i = 0; i < robots_.size(); ++i)
          for (size_t k = 0; k < robots_[i].parts.size(); ++k) {
            const int link = robots_[i].parts[k].link;
            if (static_cast<int>(i) == carried.carrier &&
                std::find(carried.ignored_links.begin(), carried.ignored_links.end(), link) != carried.ignored_links.end())
              continue;
            if (collide(object, s->robot_objects[i][k])) return found(carried.carrier, carried.name + " (attached)", link_name(i, link));
          }
      }
    }
    for (size_t i = 0; i < robots_.size(); ++i)
      for (size_t j = i + 1; j < robots_.size(); ++j)
        for (size_t a = 0; a < robots_[i].parts.size(); ++a)
          for (size_t b = 0; b < robots_[j].parts.size(); ++b)
            if (collide(s->robot_objects[i][a], s->robot_objects[j][b]))
              return found(static_cast<int>(i), link_name(i, robots_[i].parts[a].link), link_name(j, robots_[j].parts[b].link));
    return false;
  };
  first_collision();
  return_scratch(std::move(s));
  return report;
}

std::vector<PlacedShape> CollisionWorld::placed_shapes() const {
  std::vector<PlacedShape> out;
  for (const Robot& r : robots_) {
    if (r.poses.empty()) continue;
    for (size_t l = 0; l < r.model.links.size(); ++l) {
      const Link& link = r.model.links[l];
      for (const Shape& shape : link.visuals.empty() ? link.shapes : link.visuals)
        out.push_back({shape, r.poses[l] * shape.origin, r.name, true, false});
    }
  }
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const Eigen::Isometry3d pose = obstacle_pose(static_cast<int>(i));
    for (size_t l = 0; l < o.model.links.size(); ++l) {
      const Link& link = o.model.links[l];
      for (const Shape& shape : link.visuals.empty() ? link.shapes : link.visuals)
        out.push_back({shape, pose * o.link_frames[l] * shape.origin, o.name, false, o.carrier >= 0});
    }
  }
  return out;
}

}  // namespace kautham
