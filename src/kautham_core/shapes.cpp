#include "shapes.h"

namespace kautham {

namespace {

FramedShape framed(const Link& link, const Shape& shape, const Eigen::Isometry3d& link_in_frame) {
  FramedShape f{link.name, shape, link_in_frame * shape.origin, {}};
  if (shape.kind == Shape::Kind::Mesh) {
    f.mesh = load_mesh(shape.mesh);
    for (fcl::Vector3d& v : f.mesh.vertices) v = v.cwiseProduct(shape.mesh_scale);
  }
  return f;
}

}  // namespace

ShapeSet obstacle_shapes(const Scene& scene, int obstacle) {
  const RobotModel& model = scene.world().obstacle_model(obstacle);
  std::vector<Eigen::Isometry3d> frames;
  const std::vector<double> zeros(model.links.size(), 0.0);
  model.forward(Eigen::Isometry3d::Identity(), zeros.data(), frames);
  ShapeSet set;
  for (size_t l = 0; l < model.links.size(); ++l)
    for (const Shape& s : model.links[l].shapes) set.shapes.push_back(framed(model.links[l], s, frames[l]));
  return set;
}

ShapeSet link_shapes(const Scene& scene, int robot, int link, const std::vector<Eigen::Isometry3d>& link_poses) {
  const RobotModel& model = scene.robot(robot);
  const Eigen::Isometry3d to_link = link_poses[link].inverse();
  ShapeSet set;
  for (int l : model.order) {
    if (!model.is_descendant(l, link)) continue;
    const Link& m = model.links[l];
    for (const Shape& s : m.shapes) set.shapes.push_back(framed(m, s, to_link * link_poses[l]));
    if (l == link) continue;
    const Eigen::Isometry3d joint_frame = link_poses[m.parent] * m.joint_origin;
    const Eigen::Isometry3d moved = joint_frame.inverse() * link_poses[l];  // the joint's motion alone
    FramedJoint j{m.name, m.type, (to_link * joint_frame).linear() * m.axis, m.lower, m.upper, 0};
    if (m.type == JointType::Prismatic) {
      j.value = m.axis.dot(moved.translation()) / m.axis.squaredNorm();
    } else if (m.type == JointType::Revolute) {
      const Eigen::AngleAxisd turn(moved.linear());
      j.value = turn.axis().dot(m.axis) < 0 ? -turn.angle() : turn.angle();
    }
    set.joints.push_back(j);
  }
  return set;
}

}  // namespace kautham
