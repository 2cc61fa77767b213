// The collision world of an open problem: robot links and obstacles as FCL objects, attachments
// and the pairs never checked. Checks are const and safe from several threads at once (OMPL's rule
// for validity checkers): each check places copies of the moving objects of its own. Changes
// (obstacles, attachments, the configuration) must not run while checks do.
#pragma once
#include <fcl/fcl.h>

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

// A shape where it is now, for pictures.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d pose;
  std::string owner;   // robot or obstacle name
  bool robot = false;
  bool attached = false;
};

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  void add_robot(const std::string& name, RobotModel model);
  int add_obstacle(const std::string& name, RobotModel model, const Eigen::Isometry3d& pose, bool enabled);
  void remove_obstacle(int obstacle);  // refused while attached
  void set_obstacle_pose(int obstacle, const Eigen::Isometry3d& pose);  // refused while attached
  // The robots' configuration that attachments, the poses of carried obstacles and pictures refer to.
  void set_configuration(const std::vector<RobotState>& states);
  // At the configuration set last; the obstacle keeps its pose relative to the link.
  void attach(int robot, int link, int obstacle);
  void detach(int obstacle);  // left where the configuration set last puts it

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotModel& robot(int r) const { return robots_[r].model; }
  const std::string& robot_name(int r) const { return robots_[r].name; }
  int num_obstacles() const { return static_cast<int>(obstacles_.size()); }
  const std::string& obstacle_name(int o) const { return obstacles_[o].name; }
  int obstacle_index(const std::string& name) const;  // -1 when absent
  Eigen::Isometry3d obstacle_pose(int obstacle) const;  // a carried one where its link holds it
  bool is_attached(int obstacle) const { return obstacles_[obstacle].carrier >= 0; }
  // Per link of the robot: radius of a ball about the link frame holding its geometry and what it carries.
  std::vector<double> link_radii(int robot) const;
  size_t meshes_loaded() const { return geometry_.meshes_loaded(); }
  // The box holding every obstacle that is not carried (empty when there is none).
  Eigen::AlignedBox3d obstacles_box() const;

  // Every collision of the robots at `states`, what they carry included. padding > 0 grows the
  // robots' and carried primitives by that much on every side; their meshes, which cannot be grown,
  // collide when closer than that (a distance query).
  CollisionReport check(const std::vector<RobotState>& states, double padding = 0) const;
  long checks_done() const { return checks_; }
  // Visual geometry (collision geometry where a link has none) of the robots at the configuration
  // set last, and of every obstacle, carried ones where their link holds them.
  std::vector<PlacedShape> placed_shapes() const;

 private:
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Shape shape;               // what the geometry was made from, to grow it
    Eigen::Isometry3d offset;  // in the link frame (robots) or the obstacle frame (obstacles)
    int link = 0;
  };
  struct Robot {
    std::string name;
    RobotModel model;
    std::vector<Part> parts;
    std::vector<std::pair<int, int>> self_pairs;  // part indices checked against each other
    std::vector<Eigen::Isometry3d> poses;         // link poses at the configuration set last
  };
  struct Obstacle {
    std::string name;
    RobotModel model;
    Eigen::Isometry3d pose;  // when not carried
    bool enabled = true;
    std::vector<Part> parts;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // placed at pose, in the broadphase
    std::vector<Eigen::Isometry3d> link_frames;  // in the obstacle frame, its joints at zero
    double radius = 0;       // of all its geometry about its frame
    int carrier = -1, link = -1;
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // obstacle frame in the link frame
    std::vector<int> ignored_links;  // links of the carrier it is not checked against
  };
  struct Scratch;  // the moving objects of one check

  std::vector<Part> make_parts(const RobotModel& model, const std::vector<Eigen::Isometry3d>& link_frames);
  std::vector<std::pair<int, int>> self_pairs(const Robot& r) const;
  void place(Obstacle& o);
  void rebuild_broadphase();
  std::unique_ptr<Scratch> take_scratch(double padding) const;
  void return_scratch(std::unique_ptr<Scratch> scratch) const;

  GeometryCache geometry_;
  std::vector<Robot> robots_;
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> broadphase_;  // obstacles not carried
  mutable std::atomic<long> checks_{0};
  mutable std::mutex scratch_mutex_;
  mutable std::vector<std::unique_ptr<Scratch>> idle_scratch_;
};

}  // namespace kautham
