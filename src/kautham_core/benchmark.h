// Kautham's benchmark files (kautham_console -b): each <Benchmark> compares the planners of its
// <Problem>s on the first problem's scene and query with OMPL's Benchmark, and writes OMPL's log
// (the text format ompl_benchmark_statistics.py turns into Planner Arena's database).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace kautham {

struct BenchmarkSpec {
  std::string file, name;  // the benchmark file, the Name attribute
  int line = 0;
  struct Entry {
    std::string problem;  // resolved path
    std::string alias;    // PlannerAlias: the planner's name in the results ("" = its own)
    int line = 0;
  };
  std::vector<Entry> problems;
  double max_time = 5, max_mem = 4096, time_between_updates = 0.05;
  unsigned run_count = 100;
  bool display_progress = true, save_console_output = true;
  std::string log;  // the filename parameter, beside the benchmark file; default NAME.log
};

// Every <Benchmark> of the file; throws kautham::Error naming the file, the line and the element
// (an unknown parameter is refused with the list of known ones, a missing problem file named).
std::vector<BenchmarkSpec> read_benchmarks(const std::string& file);

// Runs one benchmark: the first problem's scene and query, each problem's <Planner> (refused when
// its robots or obstacles are not the first one's), motions checked as MotionPlanner checks them.
// `progress` gets a line after each run. The log is written whole (to a temporary file, renamed)
// once every run is done; returns its path.
std::string run_benchmark(const BenchmarkSpec& benchmark, const std::vector<std::string>& dirs,
                          const std::function<void(const std::string&)>& progress);

}  // namespace kautham
