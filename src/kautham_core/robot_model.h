// A robot (or a multi-link obstacle) as a tree of links from its URDF: joints, limits, shapes,
// and forward kinematics. Links are in URDF file order with the root first (Kautham's link indices).
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace kautham {

struct Shape {
  enum class Kind { Box, Cylinder, Sphere, Mesh } kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length; sphere: radius
  std::string mesh;                                 // resolved path
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector4f colour{0.5f, 0.5f, 0.5f, 1.0f};  // RGBA: a visual's URDF material, else grey
};

enum class JointType { Fixed, Revolute, Prismatic };

// A joint that moves with another (URDF <mimic>): its value is multiplier * the leader's value +
// offset, clamped to its own limits. A mimic of a mimic is resolved to the first leader of the chain
// (the factors composed), so a leader never mimics.
struct Mimic {
  int leader = -1;                 // index of the leader's joint value (its child link - 1); -1: no mimic
  std::string leader_joint;
  double multiplier = 1, offset = 0;  // in the problem's units (prismatic values scaled)
};

struct Link {
  std::string name;
  int parent = -1;                  // index of the parent link; -1 for the root
  std::string joint;                // name of the joint from the parent
  JointType type = JointType::Fixed;
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0, upper = 0;      // soft limits when the URDF gives them
  Mimic mimic;
  std::vector<Shape> shapes;        // collision geometry (visual when there is none)
  // Visual geometry, for pictures: the collision geometry when the link has no visual or a visual
  // mesh is missing (drawn_from_collision, with a warning).
  std::vector<Shape> visuals;
  bool drawn_from_collision = false;
};

class RobotModel {
 public:
  std::string name;
  std::vector<Link> links;          // [0] is the root
  // Number of joint values in a configuration: one per non-root link, fixed joints included.
  int num_joints() const { return static_cast<int>(links.size()) - 1; }
  int link_index(const std::string& link) const;  // -1 when absent
  // World pose of every link, parents computed before children (see order_).
  void forward(const Eigen::Isometry3d& root, const double* joints, std::vector<Eigen::Isometry3d>& poses) const;
  // Links rigidly joined (by fixed joints) to `link`, itself included.
  std::vector<int> rigid_group(int link) const;
  bool is_descendant(int link, int ancestor) const;
  std::vector<int> order;           // link indices, parents before children
  std::vector<std::string> warnings;  // what was read in a way the user should know of (file and line)
};

// Reads a URDF with urdfdom; mesh files are resolved next to the URDF, then along search_dirs.
// scale multiplies every length. Throws kautham::Error naming the file and the element.
RobotModel load_robot_model(const std::string& urdf_path, double scale, const std::vector<std::string>& search_dirs);

}  // namespace kautham
