#include "scene_publisher.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/package.h>
#include <sensor_msgs/JointState.h>
#include <tinyxml2.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "error.h"
#include "geometry.h"
#include "problem.h"

namespace flextamp_nodes {
namespace {

geometry_msgs::Pose pose_msg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose p;
  const Eigen::Quaterniond q(pose.linear());
  p.position.x = pose.translation().x();
  p.position.y = pose.translation().y();
  p.position.z = pose.translation().z();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  p.orientation.w = q.w();
  return p;
}

// The file RViz should load for a mesh the core reads: an STL as it is; any other format as an STL
// of the core's triangles in cache_dir (RViz reads no Open Inventor or VRML, and applies a COLLADA
// file's unit and up axis, which Kautham and the core ignore). The copy is named by the source's
// path, size and time, so a changed source is converted again. On failure, the source, logged.
std::string viewer_mesh(const std::string& path, const std::string& cache_dir) {
  namespace fs = std::filesystem;
  if (kautham::lower_extension(path) == ".stl") return path;
  try {
    std::error_code error;
    const auto size = fs::file_size(path, error);
    const auto time = fs::last_write_time(path, error).time_since_epoch().count();
    char name[32];
    std::snprintf(name, sizeof name, "-%016zx.stl", std::hash<std::string>{}(path + "|" + std::to_string(size) + "|" + std::to_string(time)));
    const fs::path copy = fs::path(cache_dir) / (fs::path(path).stem().string() + name);
    if (!fs::exists(copy)) {
      fs::create_directories(cache_dir);
      kautham::write_stl(kautham::load_mesh(path), copy.string());
    }
    return copy.string();
  } catch (const std::exception& e) {
    ROS_WARN("kautham_node: %s: RViz gets the file as it is: %s", path.c_str(), e.what());
    return path;
  }
}

void mesh_elements(tinyxml2::XMLElement* e, std::vector<tinyxml2::XMLElement*>& out) {
  for (; e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "mesh") out.push_back(e);
    mesh_elements(e->FirstChildElement(), out);
  }
}

// The links the core draws with their collision geometry (no <visual>, or a visual mesh missing,
// which the core warned of) get the same in RViz: their <visual> elements are copies of their
// <collision> ones.
void draw_from_collision(tinyxml2::XMLDocument& doc, const kautham::RobotModel& model) {
  for (tinyxml2::XMLElement* link = doc.RootElement()->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const int l = link->Attribute("name") ? model.link_index(link->Attribute("name")) : -1;
    if (l < 0 || !model.links[l].drawn_from_collision) continue;
    while (tinyxml2::XMLElement* visual = link->FirstChildElement("visual")) link->DeleteChild(visual);
    for (const tinyxml2::XMLElement* c = link->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      tinyxml2::XMLElement* visual = c->DeepClone(&doc)->ToElement();
      visual->SetName("visual");
      link->InsertEndChild(visual);
    }
  }
}

// The URDF text with every mesh named by a file:// URI of the file the core loads, as viewer_mesh
// gives it (RViz resolves neither names relative to the URDF nor our search directories).
std::string robot_description(const kautham::BodySpec& robot, const kautham::RobotModel& model, const std::vector<std::string>& search_dirs,
                              const std::string& cache_dir) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(robot.urdf.c_str()) != tinyxml2::XML_SUCCESS) throw kautham::Error(robot.urdf + ": cannot be read for robot_description");
  draw_from_collision(doc, model);
  std::vector<std::string> dirs{std::filesystem::path(robot.urdf).parent_path().string()};
  dirs.insert(dirs.end(), search_dirs.begin(), search_dirs.end());
  std::vector<tinyxml2::XMLElement*> meshes;
  mesh_elements(doc.RootElement(), meshes);
  for (tinyxml2::XMLElement* mesh : meshes)
    if (const char* file = mesh->Attribute("filename")) {
      try {
        mesh->SetAttribute("filename", ("file://" + viewer_mesh(kautham::resolve_file(file, dirs, robot.urdf), cache_dir)).c_str());
      } catch (const kautham::Error& e) {  // a mesh the core never needed: RViz draws the rest
        ROS_WARN("kautham_node: robot_description: %s", e.what());
      }
    }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

visualization_msgs::Marker marker_of(const kautham::PlacedShape& placed, int id, const std::string& cache_dir) {
  using visualization_msgs::Marker;
  Marker m;
  m.header.frame_id = "world";
  m.ns = placed.owner;
  m.id = id;
  m.action = Marker::ADD;
  m.pose = pose_msg(placed.pose);
  m.color.r = placed.shape.colour[0];
  m.color.g = placed.shape.colour[1];
  m.color.b = placed.shape.colour[2];
  m.color.a = placed.shape.colour[3];
  const Eigen::Vector3d& size = placed.shape.size;
  switch (placed.shape.kind) {
    case kautham::Shape::Kind::Box:
      m.type = Marker::CUBE;
      m.scale.x = size.x(), m.scale.y = size.y(), m.scale.z = size.z();
      break;
    case kautham::Shape::Kind::Cylinder:  // both along z
      m.type = Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * size[0], m.scale.z = size[1];
      break;
    case kautham::Shape::Kind::Sphere:
      m.type = Marker::SPHERE;
      m.scale.x = m.scale.y = m.scale.z = 2 * size[0];
      break;
    case kautham::Shape::Kind::Mesh:
      m.type = Marker::MESH_RESOURCE;
      m.mesh_resource = "file://" + viewer_mesh(placed.shape.mesh, cache_dir);
      m.scale.x = placed.shape.mesh_scale.x(), m.scale.y = placed.shape.mesh_scale.y(), m.scale.z = placed.shape.mesh_scale.z();
      break;
  }
  return m;
}

}  // namespace

std::string rviz_config(const std::string& file) {
  namespace fs = std::filesystem;
  if (fs::exists(file)) {
    if (!fs::is_regular_file(file)) throw kautham::Error("rvizfile '" + file + "' is not a regular file");
    return file;
  }
  const std::string ours = ros::package::getPath("flextamp") + "/rviz/flextamp.rviz";
  std::error_code error;
  fs::copy_file(ours, file, error);
  if (error) throw kautham::Error("rvizfile '" + file + "': cannot write " + ours + " there: " + error.message());
  return file;
}

ScenePublisher::ScenePublisher(ros::NodeHandle& private_nh, const kautham::Session& session, std::shared_mutex& session_mutex)
    : session_(session), scene_(private_nh.advertise<visualization_msgs::MarkerArray>("scene", 1, true)) {
  double rate = 10;
  private_nh.param("publish_rate", rate, 10.0);
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string ros_dir = ros_home ? ros_home : std::string(home ? home : "/tmp") + "/.ros";
  private_nh.param("mesh_cache_dir", mesh_cache_dir_, ros_dir + "/flextamp_meshes");
  if (rate > 0) timer_ = private_nh.createTimer(ros::Duration(1.0 / rate), [this, &session_mutex](const ros::TimerEvent&) {
      const std::shared_lock<std::shared_mutex> lock(session_mutex);
      publish_robots();
    });
}

std::string ScenePublisher::robot_namespace(int robot) const {
  const kautham::Scene& scene = session_.scene();
  return scene.num_robots() == 1 ? "" : scene.robot_name(robot);
}

void ScenePublisher::opened() {
  const kautham::Scene& scene = session_.scene();
  ros::NodeHandle root;
  joint_states_.clear();
  for (int r = 0; r < scene.num_robots(); ++r) {
    const kautham::BodySpec& spec = scene.spec().robots[r];
    const std::string ns = robot_namespace(r).empty() ? "" : "/" + robot_namespace(r);
    if (spec.scale != 1) ROS_WARN("kautham_node: robot %s has scale %g: robot_description is the URDF unscaled", scene.robot_name(r).c_str(), spec.scale);
    joint_states_.push_back(root.advertise<sensor_msgs::JointState>(ns + "/joint_states", 1));
    root.setParam(ns + "/robot_description", robot_description(spec, scene.robot(r), scene.spec().search_dirs, mesh_cache_dir_));
  }
}

void ScenePublisher::publish() noexcept {
  try {
    publish_scene();
    publish_robots();
  } catch (const std::exception& e) {  // a viewer's loss, never the planning session's
    ROS_ERROR("kautham_node: publishing for RViz: %s", e.what());
  }
}

void ScenePublisher::publish_scene() {
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.header.frame_id = "world";
  clear.pose.orientation.w = 1;  // RViz warns of a zero quaternion even here
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  if (session_.is_open()) {
    std::map<std::string, int> shapes_of;  // marker ids count within each obstacle's namespace
    for (const kautham::PlacedShape& placed : session_.scene().placed_shapes()) {
      if (placed.robot) continue;  // robots are drawn from robot_description
      markers.markers.push_back(marker_of(placed, shapes_of[placed.owner]++, mesh_cache_dir_));
    }
  }
  scene_.publish(markers);
}

void ScenePublisher::publish_robots() {
  if (!session_.is_open()) return;
  const kautham::Scene& scene = session_.scene();
  const std::vector<kautham::RobotState>& states = session_.robot_states();
  const ros::Time now = ros::Time::now();
  for (size_t r = 0; r < joint_states_.size() && r < states.size(); ++r) {
    const kautham::RobotModel& model = scene.robot(static_cast<int>(r));
    sensor_msgs::JointState joints;
    joints.header.stamp = now;
    for (size_t l = 1; l < model.links.size(); ++l)  // one value per non-root link: the joint into it
      if (model.links[l].type != kautham::JointType::Fixed) {
        joints.name.push_back(model.links[l].joint);
        joints.position.push_back(states[r].joints[l - 1]);
      }
    joint_states_[r].publish(joints);

    geometry_msgs::TransformStamped base;
    base.header.stamp = now;
    base.header.frame_id = "world";
    base.child_frame_id = model.links[0].name;
    const Eigen::Vector3d t = states[r].root.translation();
    const Eigen::Quaterniond q(states[r].root.linear());
    base.transform.translation.x = t.x();
    base.transform.translation.y = t.y();
    base.transform.translation.z = t.z();
    base.transform.rotation.x = q.x();
    base.transform.rotation.y = q.y();
    base.transform.rotation.z = q.z();
    base.transform.rotation.w = q.w();
    tf_.sendTransform(base);
  }
}

}  // namespace flextamp_nodes
