#include "collision_world.h"

#include <algorithm>
#include <limits>

#include "error.h"

namespace kautham {

PlacedObject::PlacedObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const std::shared_ptr<fcl::CollisionGeometryd>& proxy)
    : fcl::CollisionObjectd(geometry), proxy_(proxy ? std::make_unique<fcl::CollisionObjectd>(proxy) : nullptr) {}

PlacedObject::PlacedObject(const PlacedObject& other)
    : fcl::CollisionObjectd(other), proxy_(other.proxy_ ? std::make_unique<fcl::CollisionObjectd>(*other.proxy_) : nullptr),
      box_centre_(other.box_centre_), box_half_(other.box_half_) {}

void PlacedObject::place(const Eigen::Isometry3d& pose) {
  setTransform(pose.linear(), pose.translation());
  if (proxy_) proxy_->setTransform(pose.linear(), pose.translation());
  const fcl::AABBd& local = collisionGeometry()->aabb_local;
  box_centre_ = pose * local.center();
  box_half_ = 0.5 * (local.max_ - local.min_);
  if (collisionGeometry()->getObjectType() != fcl::OT_BVH) return computeAABB();  // exact for primitives
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * box_half_;
  aabb.min_ = box_centre_ - half;
  aabb.max_ = box_centre_ + half;
}

double PlacedObject::box_gap(const PlacedObject& other) const {
  // In this box's frame (Gottschalk's separating-axis test): the other box's axes are the columns
  // of c, its centre is at t.
  const Eigen::Matrix3d c = getRotation().transpose() * other.getRotation();
  const Eigen::Matrix3d reach_c = c.cwiseAbs();
  const Eigen::Vector3d t = getRotation().transpose() * (other.box_centre_ - box_centre_);
  const Eigen::Vector3d &a = box_half_, &b = other.box_half_;
  double gap = 0;
  for (int i = 0; i < 3; ++i) {
    gap = std::max(gap, std::abs(t[i]) - a[i] - reach_c.row(i).dot(b));   // this box's axis i
    gap = std::max(gap, std::abs(c.col(i).dot(t)) - reach_c.col(i).dot(a) - b[i]);  // the other's axis i
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {  // axis i of this box across axis j of the other
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i).cross(c.col(j));
      const double norm = axis.norm();
      if (norm < 1e-9) continue;
      const double reach = axis.cwiseAbs().dot(a) + (c.transpose() * axis).cwiseAbs().dot(b);
      gap = std::max(gap, (std::abs(axis.dot(t)) - reach) / norm);
    }
  return gap;
}

namespace {

bool intersect(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, &b, request, result) > 0;
}

// How much a distance measured for the motion check may fall short of the true one (see
// lower_distance_bound): at 1 (half the distance), steps half as long, and queries between meshes
// near each other 1.2x to 9x cheaper in the answers' certification than at 0.25 (measured side by
// side, docs/benchmarks.md).
constexpr double kDistanceSlack = 1;
// Where a pair's distance decides more than a step: whether it is in contact, or refused as too
// near. Rare, so measured closely.
constexpr double kContactSlack = 0.25;
// A pair in contact at an end of the motion is checked exactly while its boxes are this many contact
// distances apart or nearer: a few exact checks cost less than measuring a distance that small.
constexpr double kContactBand = 8;

// A lower bound of their distance, at most `cap`: `cap` when they are at least that far apart; their
// boxes' gap when it is at least 1/64 of that and at least `floor` (good enough: a distance query
// costs a hundred gaps, and steps of 1/64 are few), else their distance (of their meshes or
// distance proxies: a lower bound within `slack`, see lower_distance_bound). 0 or less when they
// touch. Every object checked is a PlacedObject.
double distance_within(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double cap, double floor = 0,
                       double slack = kDistanceSlack, bool* measured = nullptr) {
  if (measured) *measured = false;
  if (a.getAABB().distance(b.getAABB()) >= cap) return cap;
  const auto& placed_a = static_cast<const PlacedObject&>(a);
  const auto& placed_b = static_cast<const PlacedObject&>(b);
  const double gap = placed_a.box_gap(placed_b);
  if (gap >= cap) return cap;
  if (gap >= cap / 64 && gap >= floor) return gap;
  if (measured) *measured = true;
  return std::min(cap, std::max(gap, lower_distance_bound(placed_a.measured(), placed_b.measured(), cap, slack)));
}

// distance_within for a pair on a motion, taking the boxes' gap for the distance while the pair's
// boxes are known tight (see MotionProgress::tight_boxes).
double distance_on_motion(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double cap, double floor, const PairKey& key,
                          MotionProgress& progress) {
  constexpr double kTight = 1.5;  // a distance at most this many gaps: the boxes are tight
  auto known = std::find_if(progress.tight_boxes.begin(), progress.tight_boxes.end(), [&](const auto& entry) { return entry.first == key; });
  const double gap = static_cast<const PlacedObject&>(a).box_gap(static_cast<const PlacedObject&>(b));
  if (known != progress.tight_boxes.end() && gap >= floor && gap <= 2 * known->second) return std::min(cap, gap);
  bool measured;
  const double d = distance_within(a, b, cap, floor, kDistanceSlack, &measured);
  if (!measured) return d;
  if (d >= cap || d > kTight * gap) {
    if (known != progress.tight_boxes.end()) progress.tight_boxes.erase(known);
  } else if (known != progress.tight_boxes.end()) {
    known->second = gap;
  } else {
    progress.tight_boxes.push_back({key, gap});
  }
  return d;
}

struct BroadphaseHit {
  const fcl::CollisionObjectd* query = nullptr;
  const fcl::CollisionObjectd* other = nullptr;
};

bool stop_at_first_contact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* hit = static_cast<BroadphaseHit*>(data);
  if (!hit->other && intersect(*a, *b)) hit->other = a == hit->query ? b : a;
  return hit->other != nullptr;
}

// How far a pair is clear of each other from where it is measured: a fraction of the motion, and
// whether behind as well as ahead.
struct Advance {
  double fraction;
  bool both_sides;
};

// The fraction of a motion a pair may travel before it can touch (see free_until), given how
// far the pair closes in at most over the whole motion and whether it may stay in contact. `within`
// is the fraction that matters (the best one found so far): a pair that cannot touch sooner gives it
// back. A fraction of -1: they collide, or come closer than `contact` without leave to.
Advance pair_fraction(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, const Displacement& moves, const PairKey& key,
                      MotionProgress& progress, double contact, double within) {
  const bool in_contact = progress.in_contact(key);
  const double closing = moves.length;
  if (closing <= 0) return {within, true};  // they keep their distance on this motion: free as at its start
  const Eigen::Vector3d reach = within * moves.along_axes;
  const fcl::AABBd &box_a = a.getAABB(), &box_b = b.getAABB();
  for (int e = 0; e < 3; ++e)  // their boxes cannot meet along this axis (a base on the floor moving level)
    if (box_a.min_[e] - reach[e] > box_b.max_[e] || box_b.min_[e] - reach[e] > box_a.max_[e]) return {within, true};
  // A pair in contact is checked exactly, a contact step at a time, while its boxes are near: the
  // distance of two surfaces that nearly touch visits most pairs of their triangles.
  auto exact_step = [&]() -> Advance { return {intersect(a, b) ? -1 : std::min(within, contact / closing), false}; };
  if (in_contact && static_cast<const PlacedObject&>(a).box_gap(static_cast<const PlacedObject&>(b)) < kContactBand * contact) return exact_step();
  const double d = distance_on_motion(a, b, within * closing, contact, key, progress);
  if (d >= within * closing) return {within, true};
  if (!in_contact) {
    if (d >= contact) return {d / closing, true};
    const bool too_near = distance_within(a, b, contact, 0, kContactSlack) < contact;  // the bound was loose, or they are that near
    return {too_near ? -1 : contact / closing, true};
  }
  if (d >= contact) return {d / closing, true};
  return exact_step();
}

struct AdvanceQuery {
  const fcl::CollisionObjectd* query;
  int part;
  MotionProgress* progress;
  const Displacement* moves;
  double contact;
  Advance advance;  // the least over the obstacles met so far
};

// Broadphase distance callback: `dist` is how near an obstacle must be to matter (FCL prunes farther ones).
bool advance_against(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& dist) {
  auto* q = static_cast<AdvanceQuery*>(data);
  const fcl::CollisionObjectd* other = a == q->query ? b : a;
  const Advance pair = pair_fraction(*q->query, *other, *q->moves, {q->part, other}, *q->progress, q->contact, q->advance.fraction);
  q->advance = {std::min(q->advance.fraction, pair.fraction), q->advance.both_sides && pair.both_sides};
  if (q->advance.fraction < 0) return true;
  dist = q->advance.fraction * q->moves->length;
  return false;
}

struct ContactQuery {
  const fcl::CollisionObjectd* query;
  int part;
  double contact;
  MotionProgress* progress;
};

bool contacts_of(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& dist) {
  auto* q = static_cast<ContactQuery*>(data);
  const fcl::CollisionObjectd* other = a == q->query ? b : a;
  if (distance_within(*q->query, *other, q->contact, 0, kContactSlack) < q->contact && !q->progress->in_contact({q->part, other}))
    q->progress->contacts.push_back({q->part, other});
  dist = q->contact;
  return false;
}

struct ClearanceQuery {
  const fcl::CollisionObjectd* query;
  double distance;
};

bool clearance_against(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& dist) {
  auto* q = static_cast<ClearanceQuery*>(data);
  q->distance = distance_within(*q->query, *(a == q->query ? b : a), q->distance, q->distance, 0);
  dist = q->distance;
  return q->distance <= 0;
}

}  // namespace

// The moving parts placed for one check, in the order of moving_. Kept for reuse by later checks.
struct CollisionWorld::Scratch {
  std::vector<std::vector<Eigen::Isometry3d>> poses;  // per robot, per link
  std::vector<std::unique_ptr<PlacedObject>> objects;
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
      parts.push_back({geometry_.geometry(s), distance_proxy(s), link_frames.empty() ? s.origin : link_frames[l] * s.origin, l});
  return parts;
}

void CollisionWorld::add_robot(const std::string& name, RobotModel model) {
  Robot r;
  r.name = name;
  r.model = std::move(model);
  r.parts = make_parts(r.model, {});
  robots_.push_back(std::move(r));
  rebuild();
}

int CollisionWorld::add_obstacle(const std::string& name, RobotModel model, const Eigen::Isometry3d& pose, bool enabled, bool rebuild_now) {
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
    o.objects.push_back(std::make_unique<PlacedObject>(p.geometry, p.proxy));
    o.radius = std::max(o.radius, p.offset.translation().norm() + bounding_radius(*p.geometry));
  }
  place(o);
  obstacles_.push_back(std::move(o));
  if (rebuild_now) rebuild();
  return num_obstacles() - 1;
}

void CollisionWorld::remove_obstacle(int obstacle) {
  if (is_attached(obstacle)) throw Error("obstacle '" + obstacles_[obstacle].name + "' is attached: detach it first");
  obstacles_.erase(obstacles_.begin() + obstacle);
  rebuild();
}

int CollisionWorld::obstacle_index(const std::string& name) const {
  for (size_t i = 0; i < obstacles_.size(); ++i)
    if (obstacles_[i].name == name) return static_cast<int>(i);
  return -1;
}

void CollisionWorld::place(Obstacle& o) {
  for (size_t k = 0; k < o.parts.size(); ++k) o.objects[k]->place(o.pose * o.parts[k].offset);
}

void CollisionWorld::set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose) {
  Obstacle& o = obstacles_[obstacle];
  if (o.carrier >= 0) throw Error("obstacle '" + o.name + "' is attached to a robot: detach it before moving it");
  o.pose = pose;
  place(o);
  broadphase_->update();
}

Eigen::Isometry3d CollisionWorld::obstacle_pose(int obstacle) const {
  const Obstacle& o = obstacles_[obstacle];
  return o.carrier >= 0 ? robots_[o.carrier].poses[o.link] * o.offset : o.pose;
}

bool CollisionWorld::self_pair_skipped(const Robot& r, int a, int b) const {
  const RobotModel& m = r.model;
  if (a > b) std::swap(a, b);
  // Kautham: neighbours in link order, and a link with its parent.
  if (b == a + 1 || m.links[b].parent == a || m.links[a].parent == b) return true;
  // Ours: one rigid body (links joined by fixed joints), or bodies joined by one moving joint.
  auto group_top = [&](int link) {
    while (m.links[link].parent >= 0 && m.links[link].type == JointType::Fixed) link = m.links[link].parent;
    return link;
  };
  const int ta = group_top(a), tb = group_top(b);
  return ta == tb || (m.links[ta].parent >= 0 && group_top(m.links[ta].parent) == tb) ||
         (m.links[tb].parent >= 0 && group_top(m.links[tb].parent) == ta);
}

namespace {
// Moving joints on the way up from `link` to `ancestor` (excluded).
int joints_between(const RobotModel& m, int link, int ancestor) {
  int joints = 0;
  for (; link != ancestor; link = m.links[link].parent) joints += m.links[link].type != JointType::Fixed;
  return joints;
}

int common_ancestor(const RobotModel& m, int a, int b) {
  for (int x = a; x >= 0; x = m.links[x].parent)
    for (int y = b; y >= 0; y = m.links[y].parent)
      if (x == y) return x;
  return 0;
}
}  // namespace

void CollisionWorld::rebuild() {
  broadphase_->clear();
  std::vector<fcl::CollisionObjectd*> standing;
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    Obstacle& o = obstacles_[i];
    for (auto& object : o.objects) object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    if (!o.enabled || o.carrier >= 0) continue;
    for (auto& object : o.objects) standing.push_back(object.get());
  }
  broadphase_->registerObjects(standing);
  broadphase_->setup();

  moving_.clear();
  moving_pairs_.clear();
  std::vector<int> first_part;  // per robot, its first entry in moving_
  for (int r = 0; r < num_robots(); ++r) {
    first_part.push_back(static_cast<int>(moving_.size()));
    for (int k = 0; k < static_cast<int>(robots_[r].parts.size()); ++k) moving_.push_back({r, robots_[r].parts[k].link, k});
  }
  auto same_robot_pair = [&](int a, int b) {
    const RobotModel& m = robots_[moving_[a].robot].model;
    const int la = moving_[a].link, lb = moving_[b].link, top = common_ancestor(m, la, lb);
    moving_pairs_.push_back({a, b, joints_between(m, la, top), joints_between(m, lb, top)});
  };
  for (int r = 0; r < num_robots(); ++r) {
    const Robot& robot = robots_[r];
    for (size_t a = 0; a < robot.parts.size(); ++a)
      for (size_t b = a + 1; b < robot.parts.size(); ++b)
        if (!self_pair_skipped(robot, robot.parts[a].link, robot.parts[b].link)) same_robot_pair(first_part[r] + a, first_part[r] + b);
  }
  for (int i = 0; i < num_obstacles(); ++i) {
    const Obstacle& o = obstacles_[i];
    if (o.carrier < 0 || !o.enabled) continue;
    for (int k = 0; k < static_cast<int>(o.parts.size()); ++k) {
      const int carried = static_cast<int>(moving_.size());
      moving_.push_back({o.carrier, o.link, k, i});
      for (int r = 0; r < num_robots(); ++r)
        for (size_t p = 0; p < robots_[r].parts.size(); ++p)
          if (r != o.carrier) moving_pairs_.push_back({carried, first_part[r] + static_cast<int>(p)});
          else if (std::find(o.ignored_links.begin(), o.ignored_links.end(), robots_[r].parts[p].link) == o.ignored_links.end())
            same_robot_pair(carried, first_part[r] + static_cast<int>(p));
    }
  }
  for (int r = 0; r < num_robots(); ++r)
    for (int s = r + 1; s < num_robots(); ++s)
      for (size_t a = 0; a < robots_[r].parts.size(); ++a)
        for (size_t b = 0; b < robots_[s].parts.size(); ++b) moving_pairs_.push_back({first_part[r] + static_cast<int>(a), first_part[s] + static_cast<int>(b)});

  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.clear();  // made for the moving parts before
  moving_objects_.clear();
  for (const Moving& m : moving_) {
    const Part& part = m.obstacle < 0 ? robots_[m.robot].parts[m.part] : obstacles_[m.obstacle].parts[m.part];
    moving_objects_.push_back(std::make_unique<PlacedObject>(part.geometry, part.proxy));
  }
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
  carry(o, robot, link, r.poses[link].inverse() * o.pose);
  rebuild();
}

void CollisionWorld::carry(Obstacle& o, int robot, int link, const Eigen::Isometry3d& offset) {
  const RobotModel& m = robots_[robot].model;
  o.carrier = robot;
  o.link = link;
  o.offset = offset;
  // Not checked against the body it hangs from, nor what hangs below it (the gripper's fingers).
  o.ignored_links = m.rigid_group(link);
  for (int l = 0; l < static_cast<int>(m.links.size()); ++l)
    if (m.is_descendant(l, link) && std::find(o.ignored_links.begin(), o.ignored_links.end(), l) == o.ignored_links.end())
      o.ignored_links.push_back(l);
}

std::vector<ObstaclePlacement> CollisionWorld::placements() const {
  std::vector<ObstaclePlacement> out;
  out.reserve(obstacles_.size());
  for (const Obstacle& o : obstacles_) out.push_back({o.name, o.pose, o.carrier, o.link, o.offset});
  return out;
}

void CollisionWorld::restore(const std::vector<ObstaclePlacement>& placements) {
  bool same = placements.size() == obstacles_.size();
  for (size_t i = 0; same && i < placements.size(); ++i) same = placements[i].name == obstacles_[i].name;
  if (!same) throw Error("obstacles were added or removed since the checkpoint: it cannot be restored");
  for (size_t i = 0; i < placements.size(); ++i) {
    const ObstaclePlacement& p = placements[i];
    Obstacle& o = obstacles_[i];
    o.pose = p.pose;
    if (p.carrier >= 0) {
      carry(o, p.carrier, p.link, p.offset);
    } else {
      o.carrier = o.link = -1;
      o.ignored_links.clear();
      place(o);
    }
  }
  rebuild();
}

void CollisionWorld::detach(int obstacle) {
  Obstacle& o = obstacles_[obstacle];
  if (o.carrier < 0) throw Error("obstacle '" + o.name + "' is not attached");
  o.pose = obstacle_pose(obstacle);
  o.carrier = o.link = -1;
  o.ignored_links.clear();
  place(o);
  rebuild();
}

Eigen::AlignedBox3d CollisionWorld::obstacles_box(const Eigen::AlignedBox3d& near) const {
  Eigen::AlignedBox3d box;
  for (const Obstacle& o : obstacles_)
    if (o.carrier < 0)
      for (const auto& object : o.objects) {
        const Eigen::AlignedBox3d part(object->getAABB().min_, object->getAABB().max_);
        if (part.intersects(near)) box.extend(part);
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

// The moving parts where `states` put them, in a scratch set of this check's own.
std::unique_ptr<CollisionWorld::Scratch> CollisionWorld::placed(const std::vector<RobotState>& states) const {
  if (states.size() != robots_.size()) throw Error("a configuration of " + std::to_string(states.size()) + " robots, the problem has " + std::to_string(robots_.size()));
  checks_.fetch_add(1, std::memory_order_relaxed);
  std::unique_ptr<Scratch> s;
  {
    std::lock_guard<std::mutex> lock(scratch_mutex_);
    if (!idle_scratch_.empty()) {
      s = std::move(idle_scratch_.back());
      idle_scratch_.pop_back();
    }
  }
  auto part_of = [&](const Moving& m) -> const Part& { return m.obstacle < 0 ? robots_[m.robot].parts[m.part] : obstacles_[m.obstacle].parts[m.part]; };
  if (!s) {
    s = std::make_unique<Scratch>();
    s->poses.resize(robots_.size());
    for (const auto& object : moving_objects_) s->objects.push_back(std::make_unique<PlacedObject>(*object));
  }
  for (size_t i = 0; i < robots_.size(); ++i) robots_[i].model.forward(states[i].root, states[i].joints.data(), s->poses[i]);
  for (size_t k = 0; k < moving_.size(); ++k) {
    const Moving& m = moving_[k];
    const Eigen::Isometry3d& link = s->poses[m.robot][m.link];
    s->objects[k]->place(m.obstacle < 0 ? link * part_of(m).offset : link * obstacles_[m.obstacle].offset * part_of(m).offset);
  }
  return s;
}

void CollisionWorld::return_scratch(std::unique_ptr<Scratch> scratch) const {
  std::lock_guard<std::mutex> lock(scratch_mutex_);
  idle_scratch_.push_back(std::move(scratch));
}

std::string CollisionWorld::name_of(const Moving& m) const {
  if (m.obstacle >= 0) return obstacles_[m.obstacle].name + " (attached)";
  return robots_[m.robot].name + "/" + robots_[m.robot].model.links[m.link].name;
}

CollisionReport CollisionWorld::check(const std::vector<RobotState>& states) const {
  std::unique_ptr<Scratch> s = placed(states);
  CollisionReport report;
  for (size_t k = 0; k < moving_.size() && report.free; ++k) {
    BroadphaseHit hit;
    hit.query = s->objects[k].get();
    broadphase_->collide(s->objects[k].get(), &hit, stop_at_first_contact);
    if (hit.other) report = {false, moving_[k].robot, name_of(moving_[k]), obstacles_[reinterpret_cast<intptr_t>(hit.other->getUserData())].name};
  }
  for (size_t p = 0; p < moving_pairs_.size() && report.free; ++p) {
    const int a = moving_pairs_[p].a, b = moving_pairs_[p].b;
    if (intersect(*s->objects[a], *s->objects[b])) report = {false, moving_[a].robot, name_of(moving_[a]), name_of(moving_[b])};
  }
  return_scratch(std::move(s));
  return report;
}

void CollisionWorld::begin_motion(const std::vector<RobotState>& start, const std::vector<RobotState>& end, double contact,
                                  MotionProgress& progress) const {
  progress.contacts.clear();
  progress.tight_boxes.clear();
  progress.parts.assign(moving_.size(), Coverage{});
  progress.pairs.assign(moving_pairs_.size(), Coverage{});
  for (const std::vector<RobotState>* states : {&start, &end}) {
    std::unique_ptr<Scratch> s = placed(*states);
    for (size_t k = 0; k < moving_.size(); ++k) {
      ContactQuery q{s->objects[k].get(), static_cast<int>(k), contact, &progress};
      broadphase_->distance(s->objects[k].get(), &q, contacts_of);
    }
    for (size_t p = 0; p < moving_pairs_.size(); ++p)
      if (distance_within(*s->objects[moving_pairs_[p].a], *s->objects[moving_pairs_[p].b], contact) < contact &&
          !progress.in_contact({static_cast<int>(p), nullptr}))
        progress.contacts.push_back({static_cast<int>(p), nullptr});
    return_scratch(std::move(s));
  }
}

bool Coverage::record(double t, double fraction, bool both_sides) {
  constexpr double kAim = 0.7;  // of the last step: a shorter aim misses the known-clear end less often (kitchen arm: 38 -> 33 states a motion)
  if (fraction <= 0) return false;
  if ((both_sides ? t - fraction : t) <= clear_until) {
    clear_until = std::max(clear_until, t + fraction);
    next = both_sides ? clear_until + kAim * fraction : clear_until;
  } else {
    next = clear_until;
  }
  next = clear_until >= 1 ? std::numeric_limits<double>::infinity() : std::min(next, 1.0);
  return true;
}

double MotionProgress::clear_until() const {
  double until = 1;
  for (const std::vector<Coverage>* all : {&parts, &pairs})
    for (const Coverage& c : *all) until = std::min(until, c.clear_until);
  return until;
}

double CollisionWorld::free_until(const std::vector<RobotState>& states, double t, const std::vector<std::vector<Displacement>>& link_moves,
                                  double contact, MotionProgress& progress) const {
  std::unique_ptr<Scratch> s = placed(states);
  auto moves = [&](int k) -> const Displacement& { return link_moves[moving_[k].robot][moving_[k].link]; };
  double next = std::numeric_limits<double>::infinity();
  bool progressing = true;
  for (size_t k = 0; k < moving_.size() && progressing; ++k) {
    Coverage& c = progress.parts[k];
    if (c.next <= t) {
      AdvanceQuery q{s->objects[k].get(), static_cast<int>(k), &progress, &moves(k), contact, {std::max(1 - t, t - c.clear_until), true}};
      if (moves(k).length > 0) broadphase_->distance(s->objects[k].get(), &q, advance_against);  // else it stands still: free as at its start
      progressing = c.record(t, q.advance.fraction, q.advance.both_sides);
    }
    next = std::min(next, c.next);
  }
  for (size_t p = 0; p < moving_pairs_.size() && progressing; ++p) {
    Coverage& c = progress.pairs[p];
    if (c.next <= t) {
      const MovingPair& pair = moving_pairs_[p];
      const Displacement &a = moves(pair.a), &b = moves(pair.b);
      Displacement both{a.length + b.length, a.along_axes + b.along_axes, {}};
      if (pair.joints_a >= 0) {
        both.length = a.by_joints[pair.joints_a] + b.by_joints[pair.joints_b];
        both.along_axes.setConstant(both.length);
      }
      const Advance advance =
          pair_fraction(*s->objects[pair.a], *s->objects[pair.b], both, {static_cast<int>(p), nullptr}, progress, contact, std::max(1 - t, t - c.clear_until));
      progressing = c.record(t, advance.fraction, advance.both_sides);
    }
    next = std::min(next, c.next);
  }
  return_scratch(std::move(s));
  return progressing ? next : -1;
}

double CollisionWorld::clearance(const std::vector<RobotState>& states, double cap) const {
  std::unique_ptr<Scratch> s = placed(states);
  double distance = cap;
  for (size_t k = 0; k < moving_.size() && distance > 0; ++k) {
    ClearanceQuery q{s->objects[k].get(), distance};
    broadphase_->distance(s->objects[k].get(), &q, clearance_against);
    distance = q.distance;
  }
  for (size_t p = 0; p < moving_pairs_.size() && distance > 0; ++p)
    distance = distance_within(*s->objects[moving_pairs_[p].a], *s->objects[moving_pairs_[p].b], distance, distance, 0);
  return_scratch(std::move(s));
  return distance;
}

std::vector<PlacedShape> CollisionWorld::placed_shapes(Drawn drawn) const {
  auto shapes_of = [drawn](const Link& link) {
    if (drawn == Drawn::Visual) return link.visuals;  // the collision geometry where there is no visual (RobotModel)
    std::vector<Shape> shapes = link.shapes;
    if (!link.visuals.empty())
      for (Shape& s : shapes) s.colour = link.visuals.front().colour;
    return shapes;
  };
  std::vector<PlacedShape> out;
  for (const Robot& r : robots_) {
    if (r.poses.empty()) continue;
    for (size_t l = 0; l < r.model.links.size(); ++l)
      for (const Shape& shape : shapes_of(r.model.links[l])) out.push_back({shape, r.poses[l] * shape.origin, r.name, true, false});
  }
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const Eigen::Isometry3d pose = obstacle_pose(static_cast<int>(i));
    for (size_t l = 0; l < o.model.links.size(); ++l)
      for (const Shape& shape : shapes_of(o.model.links[l]))
        out.push_back({shape, pose * o.link_frames[l] * shape.origin, o.name, false, o.carrier >= 0});
  }
  return out;
}

}  // namespace kautham
