// kautham_console: opens a Kautham problem, solves its query, prints figures and writes the path.
//   kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--out PATH.xml] [--dir DIR]...
// Exit status: 0 path found, 1 no path (in time, or the query is invalid), 2 problem error, 64 usage.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "error.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"

namespace {

void usage(FILE* out) {
  std::fprintf(out, "usage: kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--out PATH.xml] [--dir DIR]...\n"
                    "exit status: 0 path found, 1 no path, 2 problem error, 64 usage error\n");
}

// The path as a task file with one Transit (the format the TAMP client writes), written whole.
void write_path(const std::string& out, const std::string& problem, const kautham::Scene& scene,
                const std::vector<std::vector<double>>& controls) {
  std::ostringstream xml;
  xml << std::setprecision(9) << "<?xml version=\"1.0\"?>\n<Task name=\"" << std::filesystem::path(problem).filename().string()
      << "\">\n  <Transit>\n";
  std::vector<kautham::RobotState> states;
  for (const auto& c : controls) {
    scene.states_from_controls(c.data(), states);
    xml << "    <Conf>";
    const std::vector<double> row = scene.row(states);
    for (size_t i = 0; i < row.size(); ++i) xml << (i ? " " : "") << row[i];
    xml << "</Conf>\n";
  }
  xml << "  </Transit>\n</Task>\n";
  const std::string tmp = out + ".tmp";
  {
    std::ofstream f(tmp);
    f << xml.str();
    if (!f) throw kautham::Error(out + ": cannot write");
  }
  std::filesystem::rename(tmp, out);
}

}  // namespace

int main(int argc, char** argv) {
  std::string problem, planner, out;
  std::vector<std::string> dirs;
  double time = 0;
  long seed = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "kautham_console: %s needs a value\n", arg.c_str()); std::exit(64); }
      return argv[++i];
    };
    if (arg == "--planner") planner = value();
    else if (arg == "--time") time = std::atof(value().c_str());
    else if (arg == "--seed") seed = std::atol(value().c_str());
    else if (arg == "--out") out = value();
    else if (arg == "--dir") dirs.push_back(value());
    else if (arg == "-h" || arg == "--help") { usage(stdout); return 0; }
    else if (!arg.empty() && arg[0] == '-') { std::fprintf(stderr, "kautham_console: unknown option '%s'\n", arg.c_str()); usage(stderr); return 64; }
    else if (problem.empty()) problem = arg;
    else { usage(stderr); return 64; }
  }
  if (problem.empty()) { usage(stderr); return 64; }
  try {
    kautham::Scene scene(kautham::read_problem(problem, dirs));
    kautham::MotionPlanner motion(scene);
    if (seed >= 0) motion.set_seed(static_cast<unsigned long>(seed));
    if (!planner.empty()) motion.set_planner(planner);
    if (time > 0) motion.set_parameter("_Max Planning Time", std::to_string(time));
    if (scene.spec().queries.empty()) throw kautham::Error(problem, "<Queries>", "the problem has no query to solve");
    const kautham::Query& q = scene.spec().queries[0];
    const kautham::PlanOutcome result = motion.solve(q.init, q.goal);
    if (!result.solved) {
      std::fprintf(stderr, "kautham_console: %s: %s\n", problem.c_str(), result.message.c_str());
      return 1;
    }
    std::printf("planner: %s\nplanning time: %.4f s\nstates: %zu\npath length (control space): %.4f\ncollision checks: %ld\n",
                motion.planner().c_str(), result.planning_time, result.controls.size(), result.path_length, scene.checks_done());
    if (!out.empty()) {
      write_path(out, problem, scene, result.controls);
      std::printf("path written to %s\n", out.c_str());
    }
    return 0;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_console: error: %s\n", e.what());
    return 2;
  }
}
