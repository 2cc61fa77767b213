// The collision world of an open problem: robot links and obstacles as FCL objects, attachments
// and the pairs never checked. Checks are const and safe from several threads at once (OMPL's rule
// for validity checkers): each check places copies of the moving objects of its own. Changes
// (obstacles, attachments, the configuration) must not run while checks do.
#pragma once
#include <fcl/fcl.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "geometry.h"
#include "parametrisation.h"
#include "robot_model.h"

namespace kautham {

struct CollisionReport {
  bool free = true;
  int robot = -1;
  std::string robot_part;   // "robot/link" or the attached obstacle's name
  std::string other;        // obstacle name, or "robot/link" for self- and robot-robot collision
  std::string describe() const;
};

// How far the points of a link (and of what it carries) move at most over a motion: in all, and
// along each world axis.
struct Displacement {
  double length = 0;
  Eigen::Vector3d along_axes = Eigen::Vector3d::Zero();
  // [i]: the part of `length` due to the link's i nearest moving joints (walking up to the root):
  // how far it moves relative to a link of its robot that shares the other joints.
  std::vector<double> by_joints;
};

// An FCL object whose world AABB is the box around its rotated local one (FCL takes the box around
// the bounding sphere for a rotated mesh, which reaches far below a base resting on the floor), and
// what distances are measured on: its mesh, or the distance proxy of a primitive.
class PlacedObject : public fcl::CollisionObjectd {
 public:
  PlacedObject(const std::shared_ptr<fcl::CollisionGeometryd>& geometry, const std::shared_ptr<fcl::CollisionGeometryd>& proxy);
  // A copy shares the geometry without FCL's constructor, which writes the geometry's local box
  // (a data race with checks reading it on other threads).
  PlacedObject(const PlacedObject& other);
  void place(const Eigen::Isometry3d& pose);
  const fcl::CollisionObjectd& measured() const { return proxy_ ? *proxy_ : static_cast<const fcl::CollisionObjectd&>(*this); }
  // A lower bound of the distance to `other`: how far apart their local boxes, placed, are along
  // the best of the 15 separating axes of two boxes (0 when none separates them). A hundred times
  // cheaper than a distance query.
  double box_gap(const PlacedObject& other) const;

 private:
  std::unique_ptr<fcl::CollisionObjectd> proxy_;
  Eigen::Vector3d box_centre_, box_half_;  // the local box, its centre in the world
};

// How far along a motion a moving part (or a pair of them) is known clear, and where it is to be
// measured next. A distance certifies the motion on both sides of where it is measured, so the
// next measurement is aimed one step past the known-clear end: where the clearance changes slowly,
// half as many measurements as steps from the end. When its step back falls short of that end, the
// gap is measured from the end. An exact check (a pair in contact) certifies only ahead of it.
struct Coverage {
  double clear_until = 0, next = 0;
  // A measurement at t: clear for `fraction` of the motion ahead (and behind, when both_sides).
  // false: no progress (a collision, or no step).
  bool record(double t, double fraction, bool both_sides);
};

// Two things checked against each other on a motion: a moving part and a standing obstacle's FCL
// object, or (other null) a pair of moving parts by index.
struct PairKey {
  int part;
  const void* other;
  bool operator==(const PairKey& k) const { return part == k.part && other == k.other; }
};

// A motion being checked (CollisionWorld::free_until): the pairs in contact at its ends, how far
// each moving part is known clear of the standing obstacles and each pair of moving parts of each
// other, and the pairs whose boxes are known tight.
struct MotionProgress {
  std::vector<PairKey> contacts;
  std::vector<Coverage> parts, pairs;
  // Pairs whose boxes' gap was nearly their distance when last measured, with that gap: until the
  // gap doubles, it is taken for their distance (a carried can just above a table: a distance query
  // there costs hundreds of gaps and finds the same).
  std::vector<std::pair<PairKey, double>> tight_boxes;
  bool in_contact(const PairKey& k) const { return std::find(contacts.begin(), contacts.end(), k) != contacts.end(); }
  double clear_until() const;  // of the whole motion: every state before it is certified free
};

// A shape where it is now, for pictures.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d pose;
  std::string owner;   // robot or obstacle name
  bool robot = false;
  bool attached = false;
};

// Where an obstacle is and what carries it: what a Session checkpoint keeps of the world.
struct ObstaclePlacement {
  std::string name;
  Eigen::Isometry3d pose;  // when not carried
  int carrier = -1, link = -1;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // obstacle frame in the link frame, when carried
};

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  void add_robot(const std::string& name, RobotModel model);
  // rebuild_now false: many obstacles at once (a problem's), then rebuild() once, not once each.
  int add_obstacle(const std::string& name, RobotModel model, const Eigen::Isometry3d& pose, bool enabled, bool rebuild_now = true);
  void rebuild();  // the broadphase and the moving parts and pairs, after robots, obstacles or attachments change
  void remove_obstacle(int obstacle);  // refused while attached
  void set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose);  // refused while attached
  // The robots' configuration that attachments, the poses of carried obstacles and pictures refer to.
  void set_configuration(const std::vector<RobotState>& states);
  // At the configuration set last; the obstacle keeps its pose relative to the link.
  void attach(int robot, int link, int obstacle);
  void detach(int obstacle);  // left where the configuration set last puts it
  std::vector<ObstaclePlacement> placements() const;
  // Every obstacle back where `placements` says, carried as it says: the same obstacles, in the
  // same order, or Error (added or removed since).
  void restore(const std::vector<ObstaclePlacement>& placements);

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotModel& robot(int r) const { return robots_[r].model; }
  const std::string& robot_name(int r) const { return robots_[r].name; }
  int num_obstacles() const { return static_cast<int>(obstacles_.size()); }
  const std::string& obstacle_name(int o) const { return obstacles_[o].name; }
  const RobotModel& obstacle_model(int o) const { return obstacles_[o].model; }
  int obstacle_index(const std::string& name) const;  // -1 when absent
  Eigen::Isometry3d obstacle_pose(int obstacle) const;  // a carried one where its link holds it
  bool is_attached(int obstacle) const { return obstacles_[obstacle].carrier >= 0; }
  // Per link of the robot: radius of a ball about the link frame holding its geometry and what it carries.
  std::vector<double> link_radii(int robot) const;
  // Loads the meshes of models about to be added at once, on every core (see GeometryCache).
  void prefetch_geometry(const std::vector<const RobotModel*>& models) { geometry_.prefetch(models); }
  size_t meshes_loaded() const { return geometry_.meshes_loaded(); }
  // The box holding every part of an obstacle that is not carried and meets `near` (empty when
  // there is none).
  Eigen::AlignedBox3d obstacles_box(const Eigen::AlignedBox3d& near) const;

  // Every collision of the robots at `states`, what they carry included (the first pair found).
  CollisionReport check(const std::vector<RobotState>& states) const;
  // A new motion: nothing known clear yet; the pairs closer than `contact` at each of its ends
  // (a grasp, an object on its support, a base on the floor) may stay in contact along it.
  void begin_motion(const std::vector<RobotState>& start, const std::vector<RobotState>& end, double contact, MotionProgress& progress) const;
  // The robots at `states`, fraction t of the motion, when each link's points move at most
  // link_moves[robot][link] over the whole motion (MotionBound::link_displacements): what is due
  // at t is measured (see Coverage), and the fraction where something is due next is returned
  // (infinity: everything is clear to the end). A pair is clear for its distance over the sum of
  // its displacements (conservative advancement), or everywhere when its boxes cannot meet along
  // some axis. A pair in contact at an end and near is checked exactly instead, and clear for
  // `contact` over its displacement. -1 when that exact check finds a collision, when another pair
  // is closer than `contact`, or when nothing can progress.
  double free_until(const std::vector<RobotState>& states, double t, const std::vector<std::vector<Displacement>>& link_moves, double contact,
                    MotionProgress& progress) const;
  // The smallest distance between two things checked against each other at `states`, up to `cap`
  // (0 or less when some touch).
  double clearance(const std::vector<RobotState>& states, double cap) const;
  long checks_done() const { return checks_; }
  // The shapes of the robots at the configuration set last, and of every obstacle, carried ones
  // where their link holds them. Visual: the visual geometry (collision geometry where a link has
  // none). Collision: the collision geometry, in the colour of its link's first visual (a robot
  // description's visual meshes can hold far more triangles than a picture shows).
  enum class Drawn { Visual, Collision };
  std::vector<PlacedShape> placed_shapes(Drawn drawn = Drawn::Visual) const;

 private:
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    std::shared_ptr<fcl::CollisionGeometryd> proxy;  // distance_proxy of a primitive; nullptr for a mesh
    Eigen::Isometry3d offset;  // in the link frame (robots) or the obstacle frame (obstacles)
    int link = 0;
  };
  struct Robot {
    std::string name;
    RobotModel model;
    std::vector<Part> parts;
    std::vector<Eigen::Isometry3d> poses;  // link poses at the configuration set last
  };
  struct Obstacle {
    std::string name;
    RobotModel model;
    Eigen::Isometry3d pose;  // when not carried
    bool enabled = true;
    std::vector<Part> parts;
    std::vector<std::unique_ptr<PlacedObject>> objects;  // placed at pose, in the broadphase
    std::vector<Eigen::Isometry3d> link_frames;  // in the obstacle frame, its joints at zero
    double radius = 0;       // of all its geometry about its frame
    int carrier = -1, link = -1;
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // obstacle frame in the link frame
    std::vector<int> ignored_links;  // links of the carrier it is not checked against
  };
  // A part that moves with a robot link: the robot's own, or one of an obstacle it carries.
  struct Moving {
    int robot, link;
    int part;           // index into the robot's or the carried obstacle's parts
    int obstacle = -1;  // the carried obstacle; -1 for the robot's own part
  };
  struct Scratch;  // the moving parts placed for one check

  std::vector<Part> make_parts(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_frames);
  // Whether Kautham or our rigid-body rule leaves two parts of one robot unchecked (see the README).
  bool self_pair_skipped(const Robot& r, int link_a, int link_b) const;
  void place(Obstacle& o);
  void carry(Obstacle& o, int robot, int link, const Eigen::Isometry3d& offset);
  std::unique_ptr<Scratch> placed(const std::vector<RobotState>& states) const;
  void return_scratch(std::unique_ptr<Scratch> scratch) const;
  std::string name_of(const Moving& m) const;

  GeometryCache geometry_;
  std::vector<Robot> robots_;
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> broadphase_;  // obstacles not carried
  // Two moving parts checked against each other. On one robot, only the joints below their common
  // ancestor move one relative to the other: joints_a and joints_b count them (-1: two robots).
  struct MovingPair {
    int a, b;
    int joints_a = -1, joints_b = -1;
  };
  std::vector<Moving> moving_;            // checked against the standing obstacles, in this order
  std::vector<MovingPair> moving_pairs_;  // then these: self, carried-robot, robot-robot
  std::vector<std::unique_ptr<PlacedObject>> moving_objects_;  // one a moving part, made by rebuild: a scratch set copies them
  mutable std::atomic<long> checks_{0};
  mutable std::mutex scratch_mutex_;
  mutable std::vector<std::unique_ptr<Scratch>> idle_scratch_;
};

}  // namespace kautham
