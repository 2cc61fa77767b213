// kautham_console: opens a Kautham problem, solves its query, prints figures and writes the path;
// or, with -b, runs a Kautham benchmark file (several planners on one problem, OMPL's Benchmark)
// and writes OMPL's benchmark logs.
//   kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--out PATH.xml] [--dir DIR]...
//   kautham_console -b BENCH.xml [--seed N] [--dir DIR]...
// Exit status: 0 path found (every log written), 1 no path (in time, or the query is invalid),
// 2 problem or benchmark error, 64 usage.
// _Max Planning Time (or --time) covers the whole run: loading is taken from the planner's share.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "benchmark.h"
#include "error.h"
#include "session.h"
#include "task_file.h"

namespace {

void usage(FILE* out) {
  std::fprintf(out, "usage: kautham_console PROBLEM.xml [--planner NAME] [--time S] [--seed N] [--out PATH.xml] [--dir DIR]...\n"
                    "       kautham_console -b BENCH.xml [--seed N] [--dir DIR]...\n"
                    "exit status: 0 path found (benchmark logs written), 1 no path, 2 problem or benchmark error, 64 usage error\n");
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
  std::string problem, planner, out, benchmark;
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
    else if (arg == "-b") benchmark = value();
    else if (arg == "-h" || arg == "--help") { usage(stdout); return 0; }
    else if (!arg.empty() && arg[0] == '-') { std::fprintf(stderr, "kautham_console: unknown option '%s'\n", arg.c_str()); usage(stderr); return 64; }
    else if (problem.empty()) problem = arg;
    else { usage(stderr); return 64; }
  }
  if (problem.empty() == benchmark.empty()) { usage(stderr); return 64; }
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
