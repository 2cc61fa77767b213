// kautham_snapshot: replays a task file in its problem and writes, for chosen configurations, every
// shape where it stands (JSON), which flextamp.render turns into pictures.
//   kautham_snapshot PROBLEM.xml TASK.xml OUT.json [--frames N]
// Frames: the first configuration of every Transit/Transfer and the last one (the storyboard), then
// N configurations evenly spread over the whole task (the animation).
#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "geometry.h"
#include "problem.h"
#include "scene.h"

namespace {

struct Segment {
  std::string kind, object;
  int robot = 0, link = 0;
  std::vector<std::vector<double>> rows;
};

std::vector<double> numbers(const char* text) {
  std::vector<double> v;
  std::istringstream in(text ? text : "");
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// Mesh triangles in the world, each mesh file read once (assimp, or Coin3D for .iv/.wrl).
std::string triangles(const kautham::PlacedShape& p) {
  static std::map<std::string, kautham::TriangleMesh> meshes;
  auto it = meshes.find(p.shape.mesh);
  if (it == meshes.end()) it = meshes.emplace(p.shape.mesh, kautham::load_mesh(p.shape.mesh)).first;
  std::ostringstream out;
  out << ", \"triangles\": [";
  const kautham::TriangleMesh& m = it->second;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    out << (t ? ", " : "") << "[";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = p.pose * m.vertices[m.triangles[t][k]].cwiseProduct(p.shape.mesh_scale);
      out << (k ? ", " : "") << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    }
    out << "]";
  }
  out << "]";
  return out.str();
}

void write_frame(std::ostream& out, kautham::Scene& scene, const std::string& label, bool& first) {
  out << (first ? "" : ",\n") << "{\"label\": \"" << label << "\", \"shapes\": [";
  first = false;
  bool first_shape = true;
  for (const kautham::PlacedShape& p : scene.placed_shapes()) {
    static const char* kinds[] = {"box", "cylinder", "sphere", "mesh"};
    const Eigen::Quaterniond q(p.pose.linear());
    const Eigen::Vector3d t = p.pose.translation();
    out << (first_shape ? "" : ", ") << "{\"kind\": \"" << kinds[static_cast<int>(p.shape.kind)] << "\", \"owner\": \"" << p.owner
        << "\", \"robot\": " << (p.robot ? "true" : "false") << ", \"attached\": " << (p.attached ? "true" : "false")
        << ", \"size\": [" << p.shape.size[0] << ", " << p.shape.size[1] << ", " << p.shape.size[2] << "], \"position\": [" << t.x()
        << ", " << t.y() << ", " << t.z() << "], \"quaternion\": [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]"
        << (p.shape.kind == kautham::Shape::Kind::Mesh ? triangles(p) : "") << "}";
    first_shape = false;
  }
  out << "]}";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: kautham_snapshot PROBLEM.xml TASK.xml OUT.json [--frames N]\n");
    return 64;
  }
  const int frames = argc > 5 && std::string(argv[4]) == "--frames" ? std::atoi(argv[5]) : 40;
  try {
    kautham::Scene scene(kautham::read_problem(argv[1]));
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(argv[2]) != tinyxml2::XML_SUCCESS) throw kautham::Error(argv[2], "", "cannot read the task file");
    const tinyxml2::XMLElement* task = doc.RootElement();
    std::vector<Segment> segments;
    for (const tinyxml2::XMLElement* e = task->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "Initialstate") {
        for (const tinyxml2::XMLElement* o = e->FirstChildElement("Object"); o; o = o->NextSiblingElement("Object")) {
          const std::vector<double> p = numbers(o->GetText());
          const int index = scene.obstacle_index(o->Attribute("object") ? o->Attribute("object") : "");
          if (index < 0 || p.size() != 7) throw kautham::Error(argv[2], "line " + std::to_string(o->GetLineNum()), "bad <Object>");
          Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
          pose.translate(Eigen::Vector3d(p[0], p[1], p[2]));
          const Eigen::Vector3d axis(p[3], p[4], p[5]);
          if (axis.norm() > 1e-12) pose.rotate(Eigen::AngleAxisd(p[6], axis.normalized()));
          scene.set_obstacle_pose(index, pose);
        }
      } else if (tag == "Transit" || tag == "Transfer") {
        Segment s;
        s.kind = tag;
        s.object = e->Attribute("object") ? e->Attribute("object") : "";
        s.robot = e->IntAttribute("robot", 0);
        s.link = e->IntAttribute("link", 0);
        for (const tinyxml2::XMLElement* c = e->FirstChildElement("Conf"); c; c = c->NextSiblingElement("Conf")) s.rows.push_back(numbers(c->GetText()));
        if (!s.rows.empty()) segments.push_back(std::move(s));
      }
    }
    size_t total = 0;
    for (const Segment& s : segments) total += s.rows.size();
    const size_t stride = std::max<size_t>(1, total / std::max(1, frames));
    std::ostringstream storyboard, animation;
    bool first_story = true, first_frame = true;
    size_t count = 0;
    for (size_t k = 0; k < segments.size(); ++k) {
      const Segment& s = segments[k];
      const int obstacle = s.kind == "Transfer" ? scene.obstacle_index(s.object) : -1;
      scene.check_states(scene.states_from_row(s.rows.front()));
      if (obstacle >= 0) scene.attach(s.robot, s.link, obstacle);
      write_frame(storyboard, scene, std::to_string(k + 1) + ". " + s.kind + (obstacle >= 0 ? " " + s.object : ""), first_story);
      for (size_t i = 0; i < s.rows.size(); ++i, ++count) {
        if (count % stride) continue;
        scene.check_states(scene.states_from_row(s.rows[i]));
        write_frame(animation, scene, s.kind, first_frame);
      }
      scene.check_states(scene.states_from_row(s.rows.back()));
      if (obstacle >= 0) scene.detach(obstacle);
    }
    write_frame(storyboard, scene, "end", first_story);
    std::ofstream out(argv[3]);
    out << "{\"storyboard\": [" << storyboard.str() << "],\n\"animation\": [" << animation.str() << "]}\n";
    return out ? 0 : 2;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_snapshot: error: %s\n", e.what());
    return 2;
  }
}
