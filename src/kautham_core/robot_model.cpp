#include "robot_model.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <console_bridge/console.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <set>

#include "error.h"
#include "problem.h"
#include "xml_input.h"

namespace kautham {

int RobotModel::link_index(const std::string& link) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link) return static_cast<int>(i);
  return -1;
}

void RobotModel::forward(const Eigen::Isometry3d& root, const double* joints, std::vector<Eigen::Isometry3d>& poses) const {
  poses.resize(links.size());
  for (int i : order) {
    const Link& l = links[i];
    if (l.parent < 0) { poses[i] = root; continue; }
    Eigen::Isometry3d t = poses[l.parent] * l.joint_origin;
    const double q = joints[i - 1];
    if (l.type == JointType::Revolute) t.rotate(Eigen::AngleAxisd(q, l.axis));
    else if (l.type == JointType::Prismatic) t.translate(l.axis * q);
    poses[i] = t;
  }
}

std::vector<int> RobotModel::rigid_group(int link) const {
  int top = link;
  while (links[top].parent >= 0 && links[top].type == JointType::Fixed) top = links[top].parent;
  std::vector<int> group{top};
  for (size_t k = 0; k < group.size(); ++k)
    for (size_t i = 0; i < links.size(); ++i)
      if (links[i].parent == group[k] && links[i].type == JointType::Fixed) group.push_back(static_cast<int>(i));
  return group;
}

bool RobotModel::is_descendant(int link, int ancestor) const {
  for (int l = link; l >= 0; l = links[l].parent)
    if (l == ancestor) return true;
  return false;
}

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p, double scale) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z) * scale);
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return t;
}

// What the URDF file itself says of its links, to check urdfdom's reading against: their order
// (urdfdom keeps them in a map) and how many geometry elements each has.
struct LinkElements {
  std::string name;
  int line = 0;
  size_t collisions = 0, visuals = 0;
};

std::vector<LinkElements> links_as_written(const tinyxml2::XMLDocument& doc, const std::string& path) {
  std::vector<LinkElements> links;
  // urdfdom reads the first <robot> element: so do we, and nothing else may stand beside it.
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot" || robot->NextSiblingElement())
    throw Error(path, "", "expected one root element <robot>");
  for (const tinyxml2::XMLElement* l = robot ? robot->FirstChildElement("link") : nullptr; l; l = l->NextSiblingElement("link")) {
    if (!l->Attribute("name")) continue;
    LinkElements link{l->Attribute("name"), l->GetLineNum()};
    for (const tinyxml2::XMLElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) link.collisions += c->FirstChildElement("geometry") != nullptr;
    for (const tinyxml2::XMLElement* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) link.visuals += v->FirstChildElement("geometry") != nullptr;
    links.push_back(link);
  }
  // Joints must make a tree: urdfdom accepts a cycle (a link its own parent) and then leaks the
  // model it built; such a file is refused before urdfdom reads it.
  std::map<std::string, std::string> parent_of;
  for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* parent = j->FirstChildElement("parent");
    const tinyxml2::XMLElement* child = j->FirstChildElement("child");
    if (!parent || !child || !parent->Attribute("link") || !child->Attribute("link")) continue;  // urdfdom says what is missing
    if (!parent_of.emplace(child->Attribute("link"), parent->Attribute("link")).second)
      throw Error(path, "line " + std::to_string(j->GetLineNum()) + ", <joint>", "link '" + excerpt(child->Attribute("link")) + "' is the child of two joints");
  }
  // Each link is walked up once: a walk ends at a root or at a link an earlier walk found to
  // reach one (a chain of 10,000 links is not walked 10,000 times).
  std::set<std::string> reaches_root;
  for (const auto& [child, parent] : parent_of) {
    std::vector<std::string> walked;
    std::set<std::string> on_walk;
    for (std::string link = child; !reaches_root.count(link);) {
      if (!on_walk.insert(link).second) throw Error(path, "", "the joints make a cycle through link '" + excerpt(link) + "'");
      walked.push_back(link);
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second;
    }
    reaches_root.insert(walked.begin(), walked.end());
  }
  return links;
}

// urdfdom refuses a <visual> whose <material> has no name (a <color> only); Kautham reads such
// files, and a visual's material never changes what is checked: it is named here, with a warning.
// True when the document changed.
bool name_unnamed_materials(tinyxml2::XMLDocument& doc, const std::string& path, std::vector<std::string>& warnings) {
  bool changed = false;
  for (tinyxml2::XMLElement* l = doc.RootElement()->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    for (tinyxml2::XMLElement* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      for (tinyxml2::XMLElement* m = v->FirstChildElement("material"); m; m = m->NextSiblingElement("material"))
        if (!m->Attribute("name")) {
          const std::string line = std::to_string(m->GetLineNum());
          m->SetAttribute("name", ("unnamed_material_line_" + line).c_str());
          warnings.push_back(path + ": line " + line + ": a <visual> <material> without a name (read as Kautham does; the material is cosmetic)");
          changed = true;
        }
  return changed;
}

// urdfdom says why it refuses a file or drops an element through console_bridge, which prints to
// stderr: its messages are kept here, to be given with the error.
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  UrdfdomMessages() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + excerpt(text, 160);
  }
  std::string because() const { return text_.empty() ? "" : " (urdfdom: " + text_ + ")"; }

 private:
  static std::mutex& mutex() {  // console_bridge's handler is process-wide
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string text_;
};

Shape to_shape(const urdf::Geometry& g, const urdf::Pose& origin, double scale, const std::vector<std::string>& dirs,
               const std::string& where) {
  Shape s;
  s.origin = to_isometry(origin, scale);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      s.kind = Shape::Kind::Box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z) * scale;
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      s.kind = Shape::Kind::Cylinder;
      s.size = Eigen::Vector3d(c.radius * scale, c.length * scale, 0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.kind = Shape::Kind::Sphere;
      s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(g).radius * scale, 0, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      s.kind = Shape::Kind::Mesh;
      s.mesh = resolve_file(m.filename, dirs, where);
      s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z) * scale;
      break;
    }
  }
  for (int i = 0; i < 3; ++i)
    if (s.kind != Shape::Kind::Mesh && !(s.size[i] >= 0 && std::isfinite(s.size[i])))
      throw Error(where + ": geometry sizes must be non-negative numbers");
  return s;
}

// A prismatic joint's values are lengths, scaled with the model; a revolute one's are angles.
double unit_scale(const Link& link, double scale) { return link.type == JointType::Prismatic ? scale : 1.0; }

// The <mimic> elements of the URDF's joints, each resolved to the first leader of its chain:
// q_follower = multiplier * q_leader + offset, composed along the chain. A mimic whose range over
// its leader's limits leaves its own limits is read with a warning (it stops at them).
void read_mimics(const urdf::ModelInterface& urdf, const std::string& path, double scale, RobotModel& model) {
  std::map<std::string, int> link_of_joint;
  for (size_t l = 1; l < model.links.size(); ++l) link_of_joint[model.links[l].joint] = static_cast<int>(l);
  std::map<int, Mimic> written;  // by follower link, as the URDF writes it, in the problem's units
  for (size_t l = 1; l < model.links.size(); ++l) {
    Link& follower = model.links[l];
    const urdf::JointConstSharedPtr joint = urdf.getJoint(follower.joint);
    if (!joint || !joint->mimic) continue;
    const std::string jwhere = path + ": <joint name=\"" + excerpt(follower.joint) + "\">";
    const auto leader = link_of_joint.find(joint->mimic->joint_name);
    if (leader == link_of_joint.end() || leader->second == static_cast<int>(l))
      throw Error(jwhere + ": <mimic joint=\"" + excerpt(joint->mimic->joint_name) + "\">: " +
                  (leader == link_of_joint.end() ? "no joint of that name" : "a joint cannot mimic itself"));
    if (follower.type == JointType::Fixed) {
      model.warnings.push_back(jwhere + ": a fixed joint's <mimic> has no effect");
      continue;
    }
    const double follower_unit = unit_scale(follower, scale);
    written[static_cast<int>(l)] = {leader->second - 1, joint->mimic->joint_name,
                                    joint->mimic->multiplier * follower_unit / unit_scale(model.links[leader->second], scale),
                                    joint->mimic->offset * follower_unit};
  }
  for (const auto& [l, first] : written) {
    Mimic m = first;
    std::set<int> chain{l};
    for (auto up = written.find(m.leader + 1); up != written.end(); up = written.find(m.leader + 1)) {
      if (!chain.insert(up->first).second)
        throw Error(path + ": <joint name=\"" + excerpt(model.links[l].joint) + "\">: its <mimic> chain comes back to itself through '" +
                    excerpt(model.links[up->first].joint) + "'");
      // q = m (m' q'' + o') + o
      m.offset += m.multiplier * up->second.offset;
      m.multiplier *= up->second.multiplier;
      m.leader = up->second.leader;
      m.leader_joint = up->second.leader_joint;
    }
    Link& follower = model.links[l];
    const Link& leader = model.links[m.leader + 1];
    const double a = m.multiplier * leader.lower + m.offset, b = m.multiplier * leader.upper + m.offset;
    const double margin = 1e-9 * (1 + std::abs(follower.lower) + std::abs(follower.upper));
    if (std::min(a, b) < follower.lower - margin || std::max(a, b) > follower.upper + margin)
      model.warnings.push_back(path + ": <joint name=\"" + excerpt(follower.joint) + "\">: its <mimic> of '" + excerpt(m.leader_joint) +
                               "' (" + std::to_string(m.multiplier) + " x + " + std::to_string(m.offset) + ") spans [" + std::to_string(std::min(a, b)) +
                               ", " + std::to_string(std::max(a, b)) + "] over that joint's limits, beyond its own [" + std::to_string(follower.lower) +
                               ", " + std::to_string(follower.upper) + "]: it stops at them");
    follower.mimic = m;
  }
}

}  // namespace

RobotModel load_robot_model(const std::string& path, double scale, const std::vector<std::string>& search_dirs) {
  std::string text = read_text_file(path);
  // urdfdom would refuse the macros as unknown elements, or read a robot without them.
  const bool xacro_name = path.size() >= 6 && std::equal(path.end() - 6, path.end(), ".xacro", [](char a, char b) { return std::tolower(a) == b; });
  if (xacro_name || text.find("<xacro:") != std::string::npos)
    throw Error(path, "", std::string(xacro_name ? "is a xacro file" : "holds xacro macros (<xacro:...>)") +
                              ", not a URDF: expand it first (rosrun xacro xacro " + path + " > robot.urdf) and name the URDF it writes");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw Error(path, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  const std::vector<LinkElements> written = links_as_written(doc, path);
  RobotModel model;
  if (name_unnamed_materials(doc, path, model.warnings)) {
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    text = printer.CStr();
  }
  urdf::ModelInterfaceSharedPtr urdf;
  UrdfdomMessages messages;
  try {
    urdf = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    throw Error(path, "", "invalid URDF: " + excerpt(e.what(), 160) + messages.because());
  }
  if (!urdf || !urdf->getRoot()) throw Error(path, "", "invalid URDF" + messages.because());
  // urdfdom drops a geometry it cannot read (a negative radius, a NaN length) and goes on.
  for (const LinkElements& l : written) {
    const urdf::LinkConstSharedPtr link = urdf->getLink(l.name);
    if (!link) continue;
    if (link->collision_array.size() < l.collisions || link->visual_array.size() < l.visuals)
      throw Error(path, "line " + std::to_string(l.line) + ", <link name=\"" + excerpt(l.name) + "\">",
                  "a <collision> or <visual> element has invalid geometry" + messages.because());
  }
  model.name = urdf->getName();
  std::vector<std::string> dirs{std::filesystem::absolute(path).parent_path().string()};
  dirs.insert(dirs.end(), search_dirs.begin(), search_dirs.end());

  std::vector<std::string> names{urdf->getRoot()->name};
  for (const LinkElements& l : written)
    if (l.name != names[0]) names.push_back(l.name);
  std::map<std::string, int> index;
  for (size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i);
  std::vector<std::string> without_visual;  // links with collision geometry and no <visual>
  for (const std::string& n : names) {
    urdf::LinkConstSharedPtr l = urdf->getLink(n);
    if (!l) throw Error(path, "<link name=\"" + excerpt(n) + "\">", "urdfdom did not read this link");
    Link link;
    link.name = n;
    const std::string where = path + ": <link name=\"" + n + "\">";
    std::string missing_visual;  // why visual meshes were not found
    for (const auto& v : l->visual_array)
      if (v && v->geometry) {
        try {
          link.visuals.push_back(to_shape(*v->geometry, v->origin, scale, dirs, where + ", <visual>"));
        } catch (const Error& e) {
          if (v->geometry->type != urdf::Geometry::MESH) throw;  // a visual of invalid size stays an error
          missing_visual += (missing_visual.empty() ? "" : "; ") + std::string(e.what());
          continue;
        }
        if (v->material) link.visuals.back().colour = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
      }
    if (!l->collision_array.empty()) {
      for (const auto& c : l->collision_array)
        if (c && c->geometry) link.shapes.push_back(to_shape(*c->geometry, c->origin, scale, dirs, where + ", <collision>"));
      // The geometry checked is there: what cannot be drawn is drawn as the collision geometry.
      if (!missing_visual.empty()) {
        model.warnings.push_back(missing_visual + ": the link is drawn with its collision geometry");
        link.drawn_from_collision = true;
      } else if (l->visual_array.empty()) {
        without_visual.push_back(n);
        link.drawn_from_collision = true;
      }
      if (link.drawn_from_collision) link.visuals = link.shapes;
    } else {
      // Without a <collision>, the visual is what is checked: a missing mesh is an error.
      if (!missing_visual.empty()) throw Error(missing_visual + " (the link has no <collision>: its visual geometry is what is checked)");
      link.shapes = link.visuals;
    }
    if (urdf::JointConstSharedPtr j = l->parent_joint) {
      link.parent = index.at(j->parent_link_name);
      link.joint = j->name;
      link.joint_origin = to_isometry(j->parent_to_joint_origin_transform, scale);
      link.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      const std::string jwhere = path + ": <joint name=\"" + j->name + "\">";
      switch (j->type) {
        case urdf::Joint::FIXED: link.type = JointType::Fixed; break;
        case urdf::Joint::REVOLUTE: link.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: link.type = JointType::Revolute; break;
        case urdf::Joint::PRISMATIC: link.type = JointType::Prismatic; break;
        default: throw Error(jwhere + ": joint type not supported (fixed, revolute, continuous, prismatic are)");
      }
      if (link.type != JointType::Fixed) {
        if (link.axis.norm() < 1e-9) throw Error(jwhere + ": zero axis");
        link.axis.normalize();
        if (j->type == urdf::Joint::CONTINUOUS) { link.lower = -M_PI; link.upper = M_PI; }
        else if (j->limits) { link.lower = j->limits->lower; link.upper = j->limits->upper; }
        if (j->safety) { link.lower = j->safety->soft_lower_limit; link.upper = j->safety->soft_upper_limit; }
        if (link.type == JointType::Prismatic) { link.lower *= scale; link.upper *= scale; }
        if (link.lower > link.upper) throw Error(jwhere + ": lower limit above upper limit");
      }
    }
    model.links.push_back(std::move(link));
  }
  if (!without_visual.empty()) {
    std::string links;
    for (const std::string& n : without_visual) links += (links.empty() ? "'" : ", '") + excerpt(n) + "'";
    model.warnings.push_back(path + ": link" + (without_visual.size() > 1 ? "s " : " ") + links +
                             " ha" + (without_visual.size() > 1 ? "ve" : "s") + " collision geometry and no <visual>: drawn with the collision geometry");
  }
  read_mimics(*urdf, path, scale, model);
  // Parents before children, for forward kinematics.
  std::function<void(int)> visit = [&](int i) {
    model.order.push_back(i);
    for (size_t c = 0; c < model.links.size(); ++c)
      if (model.links[c].parent == i) visit(static_cast<int>(c));
  };
  visit(0);
  // Links no chain of joints joins to the root (urdfdom accepts a cycle of joints beside it).
  if (model.order.size() != model.links.size()) throw Error(path, "", "the joints do not join every link to the root link (a cycle of joints?)");
  return model;
}

}  // namespace kautham
