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
#ifdef KAUTHAM_FUZZ_CAMPAIGN
#include <tinyxml.h>
#endif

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

// Findings already reported (regressions/), which a campaign may step over to look for others
// (KAUTHAM_FUZZ_SKIP_KNOWN=1). Remove a predicate when its finding is fixed. Only in the fuzzer
// (run_fuzz.sh defines KAUTHAM_FUZZ_CAMPAIGN and links TinyXML 1); the regression test runs all.
#ifdef KAUTHAM_FUZZ_CAMPAIGN
inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
inline bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
// A URDF (as tinyxml2 reads it) whose joints make a cycle, a link its own parent included.
inline bool urdf_joint_cycle(const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) return false;
  std::map<std::string, std::string> parent;
  for (const tinyxml2::XMLElement* r = doc.FirstChildElement("robot"); r; r = r->NextSiblingElement("robot"))
    for (const tinyxml2::XMLElement* j = r->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const tinyxml2::XMLElement* p = j->FirstChildElement("parent");
      const tinyxml2::XMLElement* c = j->FirstChildElement("child");
      if (p && c && p->Attribute("link") && c->Attribute("link")) parent[c->Attribute("link")] = p->Attribute("link");
    }
  for (const auto& entry : parent) {
    std::string l = entry.first;
    for (size_t steps = 0; steps <= parent.size(); ++steps) {
      auto it = parent.find(l);
      if (it == parent.end()) break;
      l = it->second;
      if (l == entry.first) return true;
    }
  }
  return false;
}
// The link names of a URDF as the core reads them (tinyxml2, root element) and as urdfdom does
// (TinyXML 1, first <robot> element), when both parse it.
inline bool urdf_parsers_disagree(const std::string& text) {
  tinyxml2::XMLDocument doc2;
  TiXmlDocument doc1;
  doc1.Parse(text.c_str());
  if (doc2.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || doc1.Error()) return false;
  std::vector<std::string> names2, names1;
  const tinyxml2::XMLElement* root2 = doc2.RootElement();
  for (const tinyxml2::XMLElement* l = root2 ? root2->FirstChildElement("link") : nullptr; l; l = l->NextSiblingElement("link"))
    if (l->Attribute("name")) names2.push_back(l->Attribute("name"));
  const TiXmlElement* root1 = doc1.FirstChildElement("robot");
  for (const TiXmlElement* l = root1 ? root1->FirstChildElement("link") : nullptr; l; l = l->NextSiblingElement("link"))
    if (l->Attribute("name")) names1.push_back(l->Attribute("name"));
  return names1 != names2;
}
inline bool known_finding(const std::vector<Part>& parts) {
  static const bool skip = [] {
    const char* v = std::getenv("KAUTHAM_FUZZ_SKIP_KNOWN");
    return v && *v && std::string(v) != "0";
  }();
  if (!skip) return false;
  for (const Part& p : parts) {
    const std::string head = lower(p.text.substr(0, 200)), name = lower(p.name);
    // ply_header_without_end_header: assimp 5.2's PLY reader never returns on a header without
    // "end_header" (and takes as PLY a file no importer claims by extension with "ply" in its head).
    if (ends_with(name, "ply") || head.find("ply") != std::string::npos) return true;
    // crash-8780890c..., off_fewer_faces_than_header: assimp 5.2 aborts (ai_assert in its
    // Triangulate step) on an OFF file with fewer faces than its header says.
    if (ends_with(name, ".off") || lower(p.text.substr(0, 4)) == "off\n" || lower(p.text.substr(0, 4)) == "off ") return true;
    // leak-0ea9d57c..., stl_ascii_error_leaks: assimp 5.2's ASCII STL reader leaks 2.4 KB on a
    // malformed file (a line that is none of its keywords).
    if (ends_with(name, ".stl") || head.rfind("solid", 0) == 0) {
      std::istringstream lines(p.text);
      std::string word, line;
      while (std::getline(lines, line)) {
        std::istringstream words(line);
        if (!(words >> word)) continue;
        static const char* const keywords[] = {"solid", "facet", "outer", "vertex", "endloop", "endfacet", "endsolid"};
        if (std::none_of(std::begin(keywords), std::end(keywords), [&](const char* k) { return word == k; })) return true;
      }
    }
    // iv_file_node_reads_dev_zero: Coin reads the files that File / Inline nodes name, any file.
    if ((head.rfind("#inventor", 0) == 0 || head.rfind("#vrml", 0) == 0) &&
        (p.text.find("File") != std::string::npos || p.text.find("Inline") != std::string::npos))
      return true;
    // urdf_joint_self_loop, urdf_joint_cycle_beside_root, leak-a610bf8f...: a joint cycle hangs the Scene.
    if (p.text.find("joint") != std::string::npos && urdf_joint_cycle(p.text)) return true;
    // urdf_links_outside_robot_element, urdf_parsers_disagree_on_declaration, crash-301dbf89...:
    // load_robot_model takes the link names from tinyxml2's root element, urdfdom (TinyXML 1) from
    // the first <robot>; where they differ, a name urdfdom does not have is dereferenced.
    if (p.text.find("robot") != std::string::npos && urdf_parsers_disagree(p.text)) return true;
    // dae_index_not_a_number, oom-12b5f57e...: assimp 5.2's COLLADA reader grows without bound
    // (5 GB in 15 s) on a <p> index list holding something else than numbers.
    if (p.text.find("COLLADA") != std::string::npos)
      for (size_t open = p.text.find("<p>"); open != std::string::npos; open = p.text.find("<p>", open + 3)) {
        const size_t close = p.text.find("</p>", open);
        for (size_t i = open + 3; i < std::min(close, p.text.size()); ++i)
          if (!std::isdigit(static_cast<unsigned char>(p.text[i])) && !std::isspace(static_cast<unsigned char>(p.text[i]))) return true;
      }
    // crash-46768883..., urdf_name_too_long: a file name with a component over 255 bytes makes
    // std::filesystem::exists throw filesystem_error (ENAMETOOLONG) out of resolve_file.
    for (size_t open = p.text.find("=\""); open != std::string::npos; open = p.text.find("=\"", open + 2)) {
      const size_t close = p.text.find('"', open + 2);
      size_t component = 0;
      for (size_t i = open + 2; i < (close == std::string::npos ? p.text.size() : close); ++i)
        if ((component = p.text[i] == '/' ? 0 : component + 1) > 250) return true;
      if (close == std::string::npos) break;
      open = close - 1;
    }
    // task_index_out_of_int_range: robot= / link= of a <Transfer> narrowed to int.
    if (p.text.find("Transfer") != std::string::npos) {
      tinyxml2::XMLDocument doc;
      if (doc.Parse(p.text.c_str(), p.text.size()) == tinyxml2::XML_SUCCESS && doc.RootElement())
        for (const tinyxml2::XMLElement* e = doc.RootElement()->FirstChildElement("Transfer"); e; e = e->NextSiblingElement("Transfer"))
          for (const char* a : {"robot", "link"})
            if (const char* v = e->Attribute(a); v && !(std::abs(std::strtod(v, nullptr)) < 2147483647.0)) return true;
    }
  }
  return false;
}
#else
inline bool known_finding(const std::vector<Part>&) { return false; }
#endif

// Runs every reader on the input; returns true when a Scene was built.
inline bool run_readers(const std::string& input, const std::filesystem::path& dir) {
  const std::vector<Part> parts = split(input);
  if (known_finding(parts)) return false;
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
    scene.check(controls.data(), 0.01);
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
