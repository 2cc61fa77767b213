// What the motion-core reader fuzzer runs on one input, shared with the regression test that
// replays src/kautham_core/fuzz/regressions/. kautham::Error is the expected outcome for bad input;
// anything else (a crash, a sanitizer report, another exception, a hang) is a bug.
//
// The input is a set of files. The text before the first line starting "@@ " is the problem file
// (problem.xml); each line "@@ NAME" starts a file called NAME (letters, digits, '.', '_', '-' and
// '/'; no "..", no leading '/'; else "partN"), whose contents run to the next "@@ " line:
//
//   <Problem> ... <Robot robot="models/r.urdf"/> ... <Controls robot="r.cntr"/> ... </Problem>
//   @@ models/r.urdf
//   <robot name="r"> ... <mesh filename="m.stl"/> ... </robot>
//   @@ models/m.stl
//   solid m ...
//   @@ r.cntr
//   <ControlSet> ... </ControlSet>
//
// The files are written to a fresh folder, then: read_problem (and read_problem_text) of the
// problem, Scene construction (URDFs, meshes, control sets, queries, attachments), MotionPlanner
// (planner name and parameters), a collision check at the first query, the GetPath row round
// trip, and on every file: read_task_file, read_planner, and ControlSet::parse through the
// scene's parametrisations.
#pragma once
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"
#include "task_file.h"
#include <tinyxml2.h>

namespace kautham::fuzz {

struct Part {
  std::string name, text;
};

inline bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64 || n[0] == '/' || n[0] == '.' || n.find("..") != std::string::npos || n.back() == '/') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/')) return false;
  return true;
}

inline std::vector<Part> split(const std::string& input) {
  std::vector<Part> parts{{"problem.xml", ""}};
  for (size_t pos = 0; pos < input.size();) {
    size_t eol = input.find('\n', pos);
    eol = eol == std::string::npos ? input.size() : eol + 1;  // past the line's '\n'
    const std::string line = input.substr(pos, eol - pos);
    pos = eol;
    if (line.rfind("@@ ", 0) != 0 || parts.size() >= 16) {
      parts.back().text += line;
      continue;
    }
    std::string name = line.substr(3, line.back() == '\n' ? line.size() - 4 : std::string::npos);
    bool taken = name == "problem.xml";
    for (const Part& p : parts) taken |= p.name == name;
    if (!valid_name(name) || taken) name = "part" + std::to_string(parts.size());
    parts.push_back({name, ""});
  }
  return parts;
}

// Writes the parts under dir (emptied first). Returns false when the file system refuses a name
// (a part named like a folder another part needs): such inputs are skipped.
inline bool write_parts(const std::filesystem::path& dir, const std::vector<Part>& parts) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  for (const Part& p : parts) {
    const fs::path file = dir / p.name;
    fs::create_directories(file.parent_path(), ec);
    std::ofstream out(file, std::ios::binary);
    if (!out) return false;
    out.write(p.text.data(), static_cast<std::streamsize>(p.text.size()));
    if (!out) return false;
  }
  return true;
}

template <class F>
void expect_only_errors(F&& f) {
  try {
    f();
  } catch (const kautham::Error&) {
  }
}


// Runs every reader on the input; returns true when a Scene was built.
inline bool run_readers(const std::string& input, const std::filesystem::path& dir) {
  const std::vector<Part> parts = split(input);
  if (!write_parts(dir, parts)) return false;
  const std::vector<std::string> dirs{dir.string()};
  for (const Part& p : parts) {
    const std::string path = (dir / p.name).string();
    expect_only_errors([&] { read_task_file(path); });
    expect_only_errors([&] { read_planner(p.name, dirs); });
    if (p.text.find('<') != std::string::npos) expect_only_errors([&] { read_planner(p.text, dirs); });
  }
  expect_only_errors([&] { read_problem_text(parts[0].text, dirs); });
  bool built = false;
  expect_only_errors([&] {
    Scene scene(read_problem((dir / "problem.xml").string(), dirs));
    built = true;
    expect_only_errors([&] {
      MotionPlanner planner(scene);
      for (const auto& parameter : scene.spec().planner_parameters)
        expect_only_errors([&] { planner.set_parameter(parameter.first, parameter.second, true); });
    });
    std::vector<double> controls(scene.num_controls(), 0.5);
    if (const Query* q = scene.robot_query()) controls = q->init;
    const std::vector<RobotState> states = scene.states_at(controls);
    scene.check(controls.data());
    scene.clearance(controls.data(), 0.01);
    scene.extent();
    const std::vector<double> goal(scene.num_controls(), 1.0);
    scene.max_displacement(controls.data(), goal.data());
    scene.parametrisation().controls_for(states);
    expect_only_errors([&] { scene.states_from_row(scene.row(states)); });
    for (const Part& p : parts) {
      if (p.text.find("ControlSet") == std::string::npos) continue;
      expect_only_errors([&] {
        ControlSet c = scene.parametrisation().parse_controls(p.text);
        std::vector<double> mid(c.size(), 0.5);
        c.parameters(mid.data());
      });
      expect_only_errors([&] { scene.obstacle_parametrisation().parse_controls(p.text); });
    }
  });
  return built;
}

}  // namespace kautham::fuzz
