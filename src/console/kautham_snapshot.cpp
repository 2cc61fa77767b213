// kautham_snapshot: replays a task file in its problem and writes, for chosen configurations, every
// shape where it stands (JSON), which flextamp.render turns into pictures.
//   kautham_snapshot PROBLEM.xml TASK.xml OUT.json [--frames N]
// Frames: the first configuration of every Transit/Transfer and the last one (the storyboard), then
// N configurations evenly spread over the whole task (the animation).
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
#include "pose.h"
#include "session.h"
#include "task_file.h"

namespace {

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

void write_frame(std::ostream& out, const kautham::Scene& scene, const std::string& label, bool& first) {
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
    kautham::Session session;
    session.open(argv[1], {});
    const kautham::Scene& scene = session.scene();
    const kautham::TaskFile task = kautham::read_task_file(argv[2]);
    for (const auto& [name, pose] : task.objects)
      session.set_obstacle_pose(name, kautham::pose_from_axis_angle(std::vector<double>(pose.begin(), pose.end()), "an <Object> pose"));
    size_t total = 0;
    for (const kautham::TaskSegment& s : task.segments) total += s.rows.size();
    const size_t stride = std::max<size_t>(1, total / std::max(1, frames));
    std::ostringstream storyboard, animation;
    bool first_story = true, first_frame = true;
    size_t count = 0;
    for (size_t k = 0; k < task.segments.size(); ++k) {
      const kautham::TaskSegment& s = task.segments[k];
      if (s.rows.empty()) continue;
      const bool carries = s.kind == "Transfer";
      session.set_robots_config(s.rows.front());
      if (carries) session.attach(s.robot, s.link, s.object);
      write_frame(storyboard, scene, std::to_string(k + 1) + ". " + s.kind + (carries ? " " + s.object : ""), first_story);
      for (size_t i = 0; i < s.rows.size(); ++i, ++count) {
        if (count % stride) continue;
        session.set_robots_config(s.rows[i]);
        write_frame(animation, scene, s.kind, first_frame);
      }
      session.set_robots_config(s.rows.back());
      if (carries) session.detach(s.object);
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
