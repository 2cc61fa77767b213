#include "problem.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <map>

#include "error.h"
#include "pose.h"
#include "xml_input.h"

namespace kautham {
namespace fs = std::filesystem;

namespace {
// Whether something is at the path; a name the system refuses (a component over 255 bytes, say)
// is not there.
bool exists(const std::string& path) {
  std::error_code error;
  return fs::exists(path, error) && !error;
}
// The folder of ROS package `name` on ROS_PACKAGE_PATH (each entry a package or a tree holding
// packages, three levels down at most, as catkin workspaces lay them out), or empty.
std::string ros_package_dir(const std::string& name) {
  const char* path = std::getenv("ROS_PACKAGE_PATH");
  if (!path || name.empty()) return "";
  // Crawled once per package and path (a robot's meshes are many files of one package).
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::string> known;
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(std::string(path), name);
  if (auto it = known.find(key); it != known.end()) return it->second;
  std::string& dir = known[key];
  std::string entries = path;
  for (size_t start = 0; start <= entries.size();) {
    const size_t end = std::min(entries.find(':', start), entries.size());
    const fs::path root = entries.substr(start, end - start);
    start = end + 1;
    std::error_code error;
    if (root.empty() || !fs::is_directory(root, error)) continue;
    if (root.filename() == name && exists((root / "package.xml").string())) return dir = root.string();
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (it.depth() >= 3 || !it->is_directory(error) || it->path().filename().string().rfind('.', 0) == 0) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->path().filename() == name && exists((it->path() / "package.xml").string())) return dir = it->path().string();
    }
  }
  return dir;
}
}  // namespace

std::string resolve_file(const std::string& name, const std::vector<std::string>& dirs, const std::string& referrer) {
  std::string stripped = name;
  const std::string package = "package://";
  if (stripped.rfind(package, 0) == 0) {  // package://pkg/path: searched as pkg/path, then path
    stripped = stripped.substr(package.size());
  } else if (stripped.rfind("file://", 0) == 0) {
    stripped = stripped.substr(7);
  }
  if (fs::path(stripped).is_absolute()) {
    if (exists(stripped)) {
      require_regular_file(stripped);
      return stripped;
    }
  } else {
    std::vector<std::string> candidates{stripped};
    const size_t slash = stripped.find('/');
    const bool in_package = name.rfind(package, 0) == 0 && slash != std::string::npos;
    if (in_package) candidates.push_back(stripped.substr(slash + 1));
    auto found_in = [&](const std::vector<std::string>& roots) -> std::string {
      for (const std::string& dir : roots)
        for (const std::string& c : candidates) {
          const fs::path p = fs::path(dir) / c;
          if (exists(p.string())) {
            require_regular_file(p.string());
            std::error_code error;
            const fs::path canonical = fs::weakly_canonical(p, error);
            return (error ? p : canonical).string();
          }
        }
      return "";
    };
    if (std::string found = found_in(dirs); !found.empty()) return found;
    // Then the package where ROS has it, as a robot description's meshes are found there.
    if (in_package)
      if (const std::string root = ros_package_dir(stripped.substr(0, slash)); !root.empty())
        if (std::string found = found_in({root}); !found.empty()) return found;
  }
  std::string searched;
  for (const std::string& d : dirs) searched += (searched.empty() ? "" : ", ") + d;
  if (name.rfind(package, 0) == 0) searched += std::string(searched.empty() ? "" : ", ") + "and the packages on ROS_PACKAGE_PATH";
  throw Error(referrer + ": file '" + excerpt(name, 200) + "' not found" + (fs::path(stripped).is_absolute() ? "" : " (searched " + searched + ")"));
}

namespace {

BodySpec read_body(const tinyxml2::XMLElement* e, const char* file_attribute, const std::string& file,
                   const std::vector<std::string>& dirs, std::vector<std::string>& warnings) {
  BodySpec body;
  body.line = e->GetLineNum();
  const char* urdf = e->Attribute(file_attribute);
  if (!urdf) throw Error(file, where(e), std::string("missing attribute '") + file_attribute + "' (the URDF file)");
  const std::string name(urdf);
  if (name.size() < 5 || name.substr(name.size() - 5) != ".urdf")
    throw Error(file, where(e), "'" + excerpt(name, 200) + "': robots and obstacles must be URDF files (.urdf)");
  body.urdf = resolve_file(name, dirs, file + ": " + where(e));
  body.scale = number_attribute(e, "scale", file, false, 1);
  if (!(body.scale > 0)) throw Error(file, where(e), "scale must be positive");
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "Limits") {
      const char* axis = c->Attribute("name");
      const std::string a = axis ? axis : "";
      const int i = a == "X" ? 0 : a == "Y" ? 1 : a == "Z" ? 2 : -1;
      if (i < 0) throw Error(file, where(c), "name must be X, Y or Z, found '" + excerpt(a) + "'");
      body.limits[i] = {number_attribute(c, "min", file, true), number_attribute(c, "max", file, true), true};
      if (body.limits[i].min > body.limits[i].max) throw Error(file, where(c), "min is greater than max");
    } else if (tag == "Home") {
      HomePose& h = body.home;
      h.x = number_attribute(c, "X", file, false);
      h.y = number_attribute(c, "Y", file, false);
      h.z = number_attribute(c, "Z", file, false);
      h.wx = number_attribute(c, "WX", file, false);
      h.wy = number_attribute(c, "WY", file, false);
      h.wz = number_attribute(c, "WZ", file, false, 1);
      h.th = number_attribute(c, "TH", file, false);
      if (zero_axis(h.wx, h.wy, h.wz)) {  // Kautham's own files (its UR5 demos): no rotation, where a pose refuses it
        if (h.th != 0) warnings.push_back(file + ": " + where(c) + ": rotation axis (WX, WY, WZ) is zero: TH is ignored (no rotation, as in Kautham)");
        h = {h.x, h.y, h.z, 0, 0, 1, 0};
      }
    } else if (tag == "KauthamName") {
      const char* n = c->Attribute("name");
      if (!n || !*n) throw Error(file, where(c), "missing attribute 'name'");
      body.name = n;
    } else if (tag == "Collision") {
      const char* enabled = c->Attribute("enabled");
      const std::string v = enabled ? enabled : "";
      if (v != "true" && v != "false") throw Error(file, where(c), "enabled must be 'true' or 'false'");
      body.collision_enabled = v == "true";
    } else if (tag == "InvKinematic") {
      body.ik_link = c->Attribute("name") ? c->Attribute("name") : "";
    }  // ViewLink, WeightSE3: GUI and planner hints without effect here
  }
  return body;
}

PlannerSpec read_planner_element(const tinyxml2::XMLElement* planner, const std::string& path) {
  PlannerSpec spec;
  const tinyxml2::XMLElement* params = planner->FirstChildElement("Parameters");
  if (!params) throw Error(path, where(planner), "missing <Parameters>");
  const tinyxml2::XMLElement* name = params->FirstChildElement("Name");
  if (!name || text_of(name).empty()) throw Error(path, where(params), "missing <Name> of the planner");
  spec.name = text_of(name);
  for (const tinyxml2::XMLElement* p = params->FirstChildElement("Parameter"); p; p = p->NextSiblingElement("Parameter")) {
    const char* n = p->Attribute("name");
    if (!n) throw Error(path, where(p), "missing attribute 'name'");
    spec.parameters[n] = text_of(p);
  }
  return spec;
}

void read_query(const tinyxml2::XMLElement* q, const std::string& file, ProblemSpec& spec) {
  Query query;
  for (const tinyxml2::XMLElement* c = q->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "Init") query.init = parse_numbers(text_of(c), file, where(c));
    else if (tag == "Goal") query.goal = parse_numbers(text_of(c), file, where(c));
    else if (tag == "InitObs") query.init_obstacles = parse_numbers(text_of(c), file, where(c));
    else if (tag == "RobotControl" || tag == "ObstacleControl") {
      const char* name = c->Attribute("name");
      if (!name) throw Error(file, where(c), "missing attribute 'name'");
      NamedControl control{name, 0.5, 0.5, c->GetLineNum()};
      if (tag == "RobotControl") {
        control.init = number_attribute(c, "init", file, true);
        control.goal = number_attribute(c, "goal", file, true);
        query.named_robot_controls.push_back(control);
      } else {
        control.init = control.goal = number_attribute(c, "default", file, false, 0.5);
        query.named_obstacle_controls.push_back(control);
      }
    } else {
      throw Error(file, where(c), "unknown element in <Query>: expected Init, Goal, InitObs, RobotControl or ObstacleControl");
    }
  }
  if (!query.named_robot_controls.empty() && (!query.init.empty() || !query.goal.empty()))
    throw Error(file, where(q), "a query gives its robot controls either as <Init>/<Goal> or as <RobotControl>, not both");
  spec.queries.push_back(std::move(query));
}

ProblemSpec read_document(const tinyxml2::XMLDocument& doc, const std::string& path, const fs::path& dir, const std::vector<std::string>& caller_dirs) {
  ProblemSpec spec;
  spec.file = path;
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "Problem")
    throw Error(path, "", "expected the root element <Problem>");
  spec.name = root->Attribute("name") ? root->Attribute("name") : "";
  spec.search_dirs = caller_dirs;
  spec.search_dirs.push_back(dir.string());
  spec.search_dirs.push_back((dir / ".." / ".." / "models").lexically_normal().string());

  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "Robot") spec.robots.push_back(read_body(e, "robot", path, spec.search_dirs, spec.warnings));
    else if (tag == "Obstacle") spec.obstacles.push_back(read_body(e, "obstacle", path, spec.search_dirs, spec.warnings));
    else if (tag == "Controls") {
      if (const char* r = e->Attribute("robot"); r && *r) spec.robot_controls = resolve_file(r, spec.search_dirs, path + ": " + where(e));
      if (const char* o = e->Attribute("obstacle"); o && *o) spec.obstacle_controls = resolve_file(o, spec.search_dirs, path + ": " + where(e));
    } else if (tag == "InitialAttachedObstacle") {
      AttachSpec a;
      for (const char* name : {"robot", "link", "obstacle"})
        if (!e->Attribute(name)) throw Error(path, where(e), std::string("missing attribute '") + name + "'");
      a.robot = e->Attribute("robot");
      a.link = e->Attribute("link");
      a.obstacle = e->Attribute("obstacle");
      spec.initial_attachments.push_back(a);
    } else if (tag == "Planner") {
      if (e->FirstChildElement("Parameters")) {
        const PlannerSpec planner = read_planner_element(e, path);
        spec.planner = planner.name;
        spec.planner_parameters = planner.parameters;
      }
      if (const tinyxml2::XMLElement* queries = e->FirstChildElement("Queries"))
        for (const tinyxml2::XMLElement* q = queries->FirstChildElement("Query"); q; q = q->NextSiblingElement("Query"))
          read_query(q, path, spec);
    } else {
      throw Error(path, where(e), "unknown element: expected Robot, Obstacle, Controls, Planner or InitialAttachedObstacle");
    }
  }
  if (spec.robots.empty()) throw Error(path, "", "the problem has no <Robot>");
  return spec;
}

}  // namespace

ProblemSpec read_problem(const std::string& path, const std::vector<std::string>& caller_dirs) {
  tinyxml2::XMLDocument doc;
  if (!exists(path)) throw Error(excerpt(path, 200), "", "cannot open problem file");
  require_regular_file(path);
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  return read_document(doc, path, (error ? fs::path(path) : absolute).parent_path(), caller_dirs);
}

ProblemSpec read_problem_text(const std::string& xml, const std::vector<std::string>& caller_dirs) {
  const std::string name = "(problem text)";
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(name, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  return read_document(doc, name, fs::current_path(), caller_dirs);
}

PlannerSpec read_planner(const std::string& file_or_xml, const std::vector<std::string>& dirs) {
  tinyxml2::XMLDocument doc;
  const bool text = file_or_xml.find('<') != std::string::npos;
  const std::string path = text ? "(planner text)" : resolve_file(file_or_xml, dirs, "planner");
  if ((text ? doc.Parse(file_or_xml.c_str(), file_or_xml.size()) : doc.LoadFile(path.c_str())) != tinyxml2::XML_SUCCESS)
    throw Error(path, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* planner = root && std::string(root->Name()) == "Problem" ? root->FirstChildElement("Planner") : root;
  if (!planner || std::string(planner->Name()) != "Planner") throw Error(path, "", "expected a <Planner> element");
  return read_planner_element(planner, path);
}

}  // namespace kautham
