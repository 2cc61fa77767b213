#include "grasp.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "error.h"
#include "geometry.h"

namespace kautham {

namespace {

// The points whose box is the shape's box, in the shape's frame.
std::vector<Eigen::Vector3d> hull_points(const Shape& s) {
  if (s.kind == Shape::Kind::Mesh) {
    std::vector<Eigen::Vector3d> points;
    for (const fcl::Vector3d& v : load_mesh(s.mesh).vertices) points.push_back(v.cwiseProduct(s.mesh_scale));
    return points;
  }
  const Eigen::Vector3d half = s.kind == Shape::Kind::Box        ? 0.5 * s.size
                               : s.kind == Shape::Kind::Cylinder ? Eigen::Vector3d(s.size[0], s.size[0], 0.5 * s.size[1])
                                                                 : Eigen::Vector3d::Constant(s.size[0]);
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) corners.push_back(half.cwiseProduct(Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
  return corners;
}

}  // namespace

std::optional<Eigen::Vector3d> fingers_middle(const RobotModel& model, int link, const std::vector<Eigen::Isometry3d>& link_poses) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int fingers = 0, points = 0;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) {
    if (model.links[l].type != JointType::Prismatic || !model.is_descendant(l, link)) continue;
    ++fingers;
    for (const Shape& s : model.links[l].shapes) {
      // The centre of the shape's box: a finger mesh's vertices often lie far from its origin (at
      // the finger's joint), its pad at the other end.
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& point : hull_points(s)) box.extend(point);
      sum += link_poses[l] * s.origin * box.center(), ++points;
    }
    if (model.links[l].shapes.empty()) sum += link_poses[l].translation(), ++points;
  }
  if (fingers < 2) return std::nullopt;
  return sum / points;
}

Eigen::AlignedBox3d obstacle_extent(const Scene& scene, int obstacle) {
  const std::string& name = scene.obstacle_name(obstacle);
  const Eigen::Isometry3d to_obstacle = scene.obstacle_pose(obstacle).inverse();
  Eigen::AlignedBox3d box;
  for (const PlacedShape& p : scene.placed_shapes())
    if (!p.robot && p.owner == name)
      for (const Eigen::Vector3d& point : hull_points(p.shape)) box.extend(to_obstacle * p.pose * point);
  if (box.isEmpty()) throw Error("obstacle " + name + " has no geometry: a grasp of it cannot be checked");
  return box;
}

double gripper_gap(const Scene& scene, int robot, int link, int obstacle, const std::vector<Eigen::Isometry3d>& link_poses) {
  const Eigen::AlignedBox3d extent = obstacle_extent(scene, obstacle);
  const Eigen::Isometry3d object = scene.obstacle_pose(obstacle);
  const Eigen::Isometry3d to_object = object.inverse();
  const RobotModel& model = scene.robot(robot);
  if (const std::optional<Eigen::Vector3d> middle = fingers_middle(model, link, link_poses)) return extent.exteriorDistance(to_object * *middle);
  double gap = extent.exteriorDistance(to_object * link_poses[link].translation());
  Shape box;
  box.size = extent.sizes();
  fcl::CollisionObjectd extent_object(distance_proxy(box));
  extent_object.setTransform(object * Eigen::Translation3d(extent.center()));
  extent_object.computeAABB();
  GeometryCache meshes;
  for (int l = 0; l < static_cast<int>(model.links.size()) && gap > 0; ++l) {
    if (!model.is_descendant(l, link)) continue;  // the link itself included
    for (const Shape& s : model.links[l].shapes) {
      const Eigen::Isometry3d pose = link_poses[l] * s.origin;
      if (extent.contains(to_object * pose.translation())) return 0;  // a part inside: no surface to measure
      fcl::CollisionObjectd part(s.kind == Shape::Kind::Mesh ? meshes.geometry(s) : distance_proxy(s));
      part.setTransform(pose);
      part.computeAABB();
      gap = std::min(gap, std::max(0.0, lower_distance_bound(part, extent_object, gap, 0)));
    }
  }
  return gap;
}

}  // namespace kautham
