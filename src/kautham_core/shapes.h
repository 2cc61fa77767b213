// The collision geometry of an obstacle, or of a robot's link and the links below it, as the
// collision checks read it (collision shapes, visual ones where a link has none; meshes loaded as
// the checks load them): what a client computes grasps and placements from (GetShapes).
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry.h"
#include "scene.h"

namespace kautham {

struct FramedShape {
  std::string link;         // the link that holds it
  Shape shape;
  Eigen::Isometry3d pose;   // in the frame asked for (the obstacle's, or the named link's)
  TriangleMesh mesh;        // a mesh's triangles, scaled, in the shape's frame; empty for a primitive
};

// A joint below the named link: its child link, its axis in the named link's frame, its limits
// and its value at the configuration asked for.
struct FramedJoint {
  std::string link;
  JointType type = JointType::Fixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0, upper = 0, value = 0;
};

struct ShapeSet {
  std::vector<FramedShape> shapes;
  std::vector<FramedJoint> joints;
};

// Every shape of the obstacle in its own frame (its joints at zero).
ShapeSet obstacle_shapes(const Scene& scene, int obstacle);

// The shapes of `link` and of every link below it in the link's frame, with the robot's links at
// `link_poses` (RobotModel::forward), and the joints below it.
ShapeSet link_shapes(const Scene& scene, int robot, int link, const std::vector<Eigen::Isometry3d>& link_poses);

}  // namespace kautham
