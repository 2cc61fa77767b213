// kautham_console: opens a Kautham problem, solves its query, prints figures and writes the path;
// or, with -b, runs a Kautham benchmark file (several planners on one problem, OMPL's Benchmark)
// and writes OMPL's benchmark logs; or, with --controls-of, prints the controls of joint values
// (controls_of.h), and with --list-dofs the robots' DOFs.
//   kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--instances N] [--out PATH.xml] [--dir DIR]...
//   kautham_console -b BENCH.xml [--seed N] [--dir DIR]...
//   kautham_console PROBLEM.xml [CONTROLS.cntr] --controls-of NAME=VALUE... [--base X Y YAW [--robot N]] [--dir DIR]...
//   kautham_console PROBLEM.xml --list-dofs [--dir DIR]...
// Exit status: 0 path found (every log written; the controls give every value asked), 1 no path
// (in time, or the query is invalid; the controls cannot give a value asked: each difference is
// printed, and the nearest controls), 2 problem, benchmark or argument error, 64 usage.
// _Max Planning Time (or --time) covers the whole run: loading is taken from the planner's share.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "benchmark.h"
#include "controls_of.h"
#include "error.h"
#include "session.h"
#include "task_file.h"

namespace {

void usage(FILE* out) {
  std::fprintf(out, "usage: kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--instances N] [--out PATH.xml] [--dir DIR]...\n"
                    "       kautham_console -b BENCH.xml [--seed N] [--dir DIR]...\n"
                    "       kautham_console PROBLEM.xml [CONTROLS.cntr] --controls-of NAME=VALUE... [--base X Y YAW [--robot N]] [--dir DIR]...\n"
                    "       kautham_console PROBLEM.xml --list-dofs [--dir DIR]...\n"
                    "--controls-of: the controls of CONTROLS (default: the problem's) that put the URDF joints NAME (ROBOT/NAME\n"
                    "  where several robots have it) at VALUE (radians, metres) and robot N's root at x y, yawed, at its Home's\n"
                    "  height; every joint a control moves but mimic followers must be given. Prints them on one line (their\n"
                    "  names on stderr). --list-dofs: each robot's DOFs, link indices, joints and limits.\n"
                    "--instances N: instances of a planner that stops at its first solution racing on the cores (0, the\n"
                    "  default: one a core; 1: alone, so that runs with the same --seed repeat).\n"
                    "exit status: 0 path found (benchmark logs written; the controls give every value asked), 1 no path (the\n"
                    "controls cannot give a value asked: each difference is said), 2 problem, benchmark or argument error, 64 usage error\n");
}

// --controls-of and --list-dofs: the core's controls_of.h with the session's parametrisation.
int controls_of(kautham::Session& session, const std::string& controls_file, bool list,
                const std::vector<std::pair<std::string, double>>& joints, const std::optional<kautham::BasePose>& base) {
  kautham::Parametrisation dofs = session.scene().parametrisation();
  if (list) {
    for (const std::string& line : kautham::dof_listing(dofs, session.scene().spec())) std::printf("%s\n", line.c_str());
    return 0;
  }
  if (!controls_file.empty()) {
    std::error_code error;  // a name as given from here, else searched as the problem's files are
    dofs.set_controls(session.robot_controls_file(std::filesystem::is_regular_file(controls_file, error)
                                                      ? std::filesystem::absolute(controls_file).lexically_normal().string()
                                                      : controls_file));
    for (const std::string& warning : dofs.mimic_conflicts(dofs.controls())) std::fprintf(stderr, "kautham_console: warning: %s\n", warning.c_str());
  }
  const kautham::ControlsOf answer = kautham::controls_of(dofs, joints, base);
  std::string names, values;
  for (int c = 0; c < dofs.num_controls(); ++c) {
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", answer.controls[c]);
    names += " " + dofs.controls().names()[c];
    values += (c ? " " : "") + std::string(value);
  }
  const std::string file = dofs.controls().file().empty() ? std::string("the default controls") : dofs.controls().file();
  std::fprintf(stderr, "controls of %s:%s\n", file.c_str(), names.c_str());
  std::printf("%s\n", values.c_str());
  for (const std::string& d : answer.differences) std::fprintf(stderr, "kautham_console: %s\n", d.c_str());
  return answer.differences.empty() ? 0 : 1;
}

// The path is written over none of the files the problem was read from.
void refuse_an_input(const std::string& out, const kautham::ProblemSpec& spec) {
  std::vector<std::string> inputs = {spec.file, spec.robot_controls, spec.obstacle_controls};
  for (const auto* bodies : {&spec.robots, &spec.obstacles})
    for (const kautham::BodySpec& b : *bodies) inputs.push_back(b.urdf);
  std::error_code error;
  for (const std::string& input : inputs)
    if (!input.empty() && std::filesystem::equivalent(out, input, error))
      throw kautham::Error("--out " + out, "", "is " + input + ", which the problem reads: it would be overwritten; name another file");
}

}  // namespace

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  std::string problem, planner, out, benchmark, controls_file;
  std::vector<std::string> dirs;
  bool controls_mode = false, list_dofs = false;
  std::vector<std::pair<std::string, double>> joints;
  std::optional<kautham::BasePose> base;
  int base_robot = 0;
  double time = 0;
  long seed = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "kautham_console: %s needs a value\n", arg.c_str()); std::exit(64); }
      return argv[++i];
    };
    auto number = [&](const std::string& text) {  // the whole text, or an argument error
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v)) {
        std::fprintf(stderr, "kautham_console: %s: '%s' is not a number\n", arg.c_str(), text.c_str());
        std::exit(2);
      }
      return v;
    };
    if (arg == "--planner") planner = value();
    else if (arg == "--time") time = std::atof(value().c_str());
    else if (arg == "--seed") seed = std::atol(value().c_str());
    else if (arg == "--instances") {
      const std::string text = value();
      const double n = number(text);
      try {
        if (n != std::floor(n)) throw kautham::Error("instances: expected a whole number, got " + text);
        kautham::MotionPlanner::set_instances(static_cast<long>(std::max(-1.0, std::min(n, 1e9))));
      } catch (const kautham::Error& e) {
        std::fprintf(stderr, "kautham_console: --%s\n", e.what());
        return 2;
      }
    }
    else if (arg == "--out") out = value();
    else if (arg == "--dir") dirs.push_back(value());
    else if (arg == "-b") benchmark = value();
    else if (arg == "--list-dofs") list_dofs = true;
    else if (arg == "--controls-of") {
      controls_mode = true;
      for (; i + 1 < argc && argv[i + 1][0] != '-' && std::strchr(argv[i + 1], '='); ++i) {  // NAME=VALUE...
        const std::string pair = argv[i + 1];
        joints.emplace_back(pair.substr(0, pair.find('=')), number(pair.substr(pair.find('=') + 1)));
      }
    } else if (arg == "--base") {
      const double x = number(value()), y = number(value()), yaw = number(value());
      base = kautham::BasePose{x, y, yaw, 0};
    } else if (arg == "--robot") base_robot = static_cast<int>(number(value()));
    else if (arg == "-h" || arg == "--help") { usage(stdout); return 0; }
    else if (!arg.empty() && arg[0] == '-') { std::fprintf(stderr, "kautham_console: unknown option '%s'\n", arg.c_str()); usage(stderr); return 64; }
    else if (problem.empty()) problem = arg;
    else if (controls_file.empty()) controls_file = arg;
    else { usage(stderr); return 64; }
  }
  if (problem.empty() == benchmark.empty() || (controls_mode && list_dofs) ||
      (!controls_mode && (!controls_file.empty() || base || base_robot)) || (list_dofs && !controls_file.empty())) {
    usage(stderr);
    return 64;
  }
  if (base) base->robot = base_robot;
  try {
    if (seed >= 0) kautham::Session::set_seed(static_cast<unsigned long>(seed));
    if (!benchmark.empty()) {
      std::vector<std::string> search = dirs;
      if (search.empty()) {  // Kautham's: the benchmark file's folder and ../../models/
        const std::filesystem::path folder = std::filesystem::absolute(benchmark).parent_path();
        search = {folder.string(), (folder / ".." / ".." / "models").string()};
      }
      for (const kautham::BenchmarkSpec& b : kautham::read_benchmarks(benchmark)) {
        const std::string log = kautham::run_benchmark(b, search, [](const std::string& line) { std::printf("%s\n", line.c_str()); std::fflush(stdout); });
        std::printf("%s: log written to %s\n", b.name.c_str(), log.c_str());
      }
      return 0;
    }
    kautham::Session session;
    session.open(problem, dirs);
    if (controls_mode || list_dofs) {
      for (const std::string& warning : session.take_warnings()) std::fprintf(stderr, "kautham_console: warning: %s\n", warning.c_str());
      return controls_of(session, controls_file, list_dofs, joints, base);
    }
    if (!out.empty()) refuse_an_input(out, session.scene().spec());
    if (!planner.empty()) session.set_planner(planner);
    if (time > 0) session.set_parameter("_Max Planning Time", std::to_string(time));
    const double loading = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double budget = session.planner().max_time();
    session.set_parameter("_Max Planning Time", std::to_string(std::max(budget - loading, 0.05 * budget)));
    for (const std::string& warning : session.take_warnings()) std::fprintf(stderr, "kautham_console: warning: %s\n", warning.c_str());
    if (!session.scene().robot_query()) throw kautham::Error(problem, "<Queries>", "the problem has no query to solve");
    kautham::PlanOutcome result;
    try {
      result = session.solve();
    } catch (const kautham::Error& e) {  // no path: the query is invalid or the time ran out
      std::fprintf(stderr, "kautham_console: %s: %s\n", problem.c_str(), e.what());
      return 1;
    }
    std::printf("scene extent: %.4g (resolution %.4g)\n", session.scene().extent(), session.planner().resolution());
    std::printf("planner: %s\nplanning time: %.4f s\nstates: %zu\npath length (control space): %.4f\ncollision checks: %ld\n",
                session.planner().planner().c_str(), result.planning_time, result.controls.size(), result.path_length,
                session.scene().checks_done());
    if (!out.empty()) {
      kautham::TaskFile task;
      task.name = std::filesystem::path(problem).filename().string();
      task.segments.push_back({"Transit", "", 0, 0, session.path_rows()});
      kautham::write_task_file(out, task);
      std::printf("path written to %s\n", out.c_str());
    }
    return 0;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_console: error: %s\n", e.what());
    return 2;
  }
}
