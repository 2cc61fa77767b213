// kautham_snapshot: replays a task file in its problem and writes, for chosen configurations, every
// shape where it stands (JSON), which flextamp.render turns into pictures.
//   kautham_snapshot PROBLEM.xml TASK.xml OUT.json [--frames N] [--dir DIR]...
// Frames: the first configuration of every Transit/Transfer and the last one (the storyboard), then
// N configurations evenly spread over the whole task (the animation). The shapes are the collision
// geometry the core checks, each in its link's URDF colour; a mesh's vertices (joined where equal)
// and triangles are written once, in its own frame and scale, and a frame gives each shape's pose
// and the index of its mesh. --dir: where the problem's relative and package:// files are searched
// first, as kautham_console's.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "geometry.h"
#include "pose.h"
#include "session.h"
#include "task_file.h"

namespace {

// Each mesh (file and scale) as JSON once: "vertices" x y z ..., "triangles" i j k ...
class Meshes {
 public:
  int index(const kautham::Shape& s) {
    const auto key = std::make_pair(s.mesh, std::array<double, 3>{s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z()});
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const kautham::TriangleMesh m = kautham::load_mesh(s.mesh);
    std::map<std::array<double, 3>, int> joined;  // assimp and STL repeat a vertex per triangle
    std::vector<int> number(m.vertices.size());
    std::ostringstream vertices, triangles;
    vertices.precision(7);
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      const Eigen::Vector3d p = m.vertices[v].cwiseProduct(s.mesh_scale);
      const auto [at, added] = joined.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(joined.size()));
      number[v] = at->second;
      if (added) vertices << (at->second ? ", " : "") << p.x() << ", " << p.y() << ", " << p.z();
    }
    for (size_t t = 0; t < m.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) triangles << (t || k ? ", " : "") << number[m.triangles[t][k]];
    json_ << (index_.empty() ? "" : ",\n") << "{\"file\": \"" << escaped(s.mesh) << "\", \"vertices\": [" << vertices.str()
          << "], \"triangles\": [" << triangles.str() << "]}";
    return index_[key] = static_cast<int>(index_.size());
  }
  std::string json() const { return json_.str(); }

  static std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
      if (c == '"' || c == '\\') out += '\\';
      if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    return out;
  }

 private:
  std::map<std::pair<std::string, std::array<double, 3>>, int> index_;
  std::ostringstream json_;
};

void write_frame(std::ostream& out, const kautham::Scene& scene, Meshes& meshes, const std::string& label, bool& first) {
  out << (first ? "" : ",\n") << "{\"label\": \"" << Meshes::escaped(label) << "\", \"shapes\": [";
  first = false;
  bool first_shape = true;
  for (const kautham::PlacedShape& p : scene.placed_shapes(kautham::CollisionWorld::Drawn::Collision)) {
    static const char* kinds[] = {"box", "cylinder", "sphere", "mesh"};
    const Eigen::Quaterniond q(p.pose.linear());
    const Eigen::Vector3d t = p.pose.translation();
    const Eigen::Vector4f& c = p.shape.colour;
    out << (first_shape ? "" : ", ") << "{\"kind\": \"" << kinds[static_cast<int>(p.shape.kind)] << "\", \"owner\": \""
        << Meshes::escaped(p.owner) << "\", \"robot\": " << (p.robot ? "true" : "false") << ", \"attached\": " << (p.attached ? "true" : "false")
        << ", \"size\": [" << p.shape.size[0] << ", " << p.shape.size[1] << ", " << p.shape.size[2] << "], \"position\": [" << t.x()
        << ", " << t.y() << ", " << t.z() << "], \"quaternion\": [" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w() << "]"
        << ", \"colour\": [" << c[0] << ", " << c[1] << ", " << c[2] << ", " << c[3] << "]";
    if (p.shape.kind == kautham::Shape::Kind::Mesh) out << ", \"mesh\": " << meshes.index(p.shape);
    out << "}";
    first_shape = false;
  }
  out << "]}";
}

int usage() {
  std::fprintf(stderr, "usage: kautham_snapshot PROBLEM.xml TASK.xml OUT.json [--frames N] [--dir DIR]...\n");
  return 64;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  int frames = 40;
  std::vector<std::string> dirs;
  for (int i = 4; i < argc; i += 2) {
    const std::string option = argv[i];
    if (i + 1 >= argc || (option != "--frames" && option != "--dir")) return usage();
    if (option == "--frames") frames = std::atoi(argv[i + 1]);
    else dirs.push_back(argv[i + 1]);
  }
  try {
    kautham::Session session;
    session.open(argv[1], dirs);
    const kautham::Scene& scene = session.scene();
    const kautham::TaskFile task = kautham::read_task_file(argv[2]);
    for (const auto& [name, pose] : task.objects)
      session.set_obstacle_pose(name, kautham::pose_from_axis_angle(std::vector<double>(pose.begin(), pose.end()), "an <Object> pose"));
    size_t total = 0;
    for (const kautham::TaskSegment& s : task.segments) total += s.rows.size();
    const size_t stride = std::max<size_t>(1, total / std::max(1, frames));
    std::ostringstream storyboard, animation;
    Meshes meshes;
    bool first_story = true, first_frame = true;
    size_t count = 0;
    for (size_t k = 0; k < task.segments.size(); ++k) {
      const kautham::TaskSegment& s = task.segments[k];
      if (s.rows.empty()) continue;
      const bool carries = s.kind == "Transfer";
      session.set_robots_config(s.rows.front());
      if (carries) session.attach(s.robot, s.link, s.object);
      write_frame(storyboard, scene, meshes, std::to_string(k + 1) + ". " + s.kind + (carries ? " " + s.object : ""), first_story);
      for (size_t i = 0; i < s.rows.size(); ++i, ++count) {
        if (count % stride) continue;
        session.set_robots_config(s.rows[i]);
        write_frame(animation, scene, meshes, s.kind, first_frame);
      }
      session.set_robots_config(s.rows.back());
      if (carries) session.detach(s.object);
    }
    write_frame(storyboard, scene, meshes, "end", first_story);
    const std::string tmp = std::string(argv[3]) + ".tmp";  // written whole, then renamed
    {
      std::ofstream out(tmp);
      out << "{\"meshes\": [" << meshes.json() << "],\n\"storyboard\": [" << storyboard.str() << "],\n\"animation\": [" << animation.str() << "]}\n";
      if (!out.flush()) throw kautham::Error(std::string(argv[3]) + ": cannot be written");
    }
    std::filesystem::rename(tmp, argv[3]);
    return 0;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_snapshot: error: %s\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "kautham_snapshot: error: %s\n", e.what());
    return 2;
  }
}
