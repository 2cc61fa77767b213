// Kautham's benchmark files run through OMPL's Benchmark: several planners on the maze of mesh
// walls (test/data/kautham/real/maze_prm.xml), OMPL's log written whole, and bad files refused
// with the file, the line and the element, no log left behind.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "benchmark.h"
#include "error.h"
#include "fixtures.h"

using namespace kautham;
using namespace kautham::test;

namespace {

const std::string kReal = std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/real";

std::string maze_text() {
  std::ifstream in(kReal + "/maze_prm.xml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The maze problem with its text changed (another planner, a wall moved), beside the benchmark.
std::string maze_variant(const TempDir& dir, const std::string& name, const std::vector<std::pair<std::string, std::string>>& changes) {
  std::string text = maze_text();
  for (const auto& [from, to] : changes) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return dir.write(name, text);
}

std::string bench_file(const TempDir& dir, const std::string& problems, const std::string& parameters) {
  return dir.write("bench.xml", "<?xml version=\"1.0\"?>\n<Benchmark Name=\"maze\">\n" + problems + parameters + "</Benchmark>\n");
}

const std::string kQuick = "  <Parameter Name=\"maxTime\" Value=\"5\"/>\n  <Parameter Name=\"runCount\" Value=\"2\"/>\n"
                           "  <Parameter Name=\"displayProgress\" Value=\"false\"/>\n  <Parameter Name=\"saveConsoleOutput\" Value=\"false\"/>\n";

std::string error_running(const std::string& file) {
  try {
    for (const BenchmarkSpec& b : read_benchmarks(file)) run_benchmark(b, {kReal}, [](const std::string&) {});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Benchmark, TwoPlannersOnTheFirstProblemsSceneWriteOmplsLog) {
  TempDir dir;
  maze_variant(dir, "rrtc.xml", {{"<Name>omplPRM</Name>", "<Name>omplRRTConnect</Name>"},
                                {"name=\"MaxNearestNeighbors\">10<", "name=\"Range\">0.1<"}});
  const std::string file = bench_file(dir, "  <Problem File=\"" + kReal + "/maze_prm.xml\" PlannerAlias=\"PRM10\"/>\n  <Problem File=\"rrtc.xml\"/>\n",
                                      kQuick);
  const std::vector<BenchmarkSpec> benchmarks = read_benchmarks(file);
  ASSERT_EQ(benchmarks.size(), 1u);
  EXPECT_EQ(benchmarks[0].run_count, 2u);
  EXPECT_EQ(benchmarks[0].log, dir.path("maze.log"));
  std::vector<std::string> progress;
  const std::string log = run_benchmark(benchmarks[0], {kReal}, [&](const std::string& line) { progress.push_back(line); });
  ASSERT_EQ(progress.size(), 4u);
  EXPECT_TRUE(std::regex_search(progress[0], std::regex("^maze: PRM10, run 1 of 2: (not )?solved in [0-9.e-]+ s"))) << progress[0];
  EXPECT_TRUE(std::regex_search(progress[3], std::regex("^maze: RRTConnect, run 2 of 2: solved"))) << progress[3];
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  for (const char* expected : {"Experiment maze\n", "\n2 planners\ngeometric_PRM10\n", "\ngeometric_RRTConnect\n", "\n2 runs\n"})
    EXPECT_NE(s.find(expected), std::string::npos) << expected;
  EXPECT_FALSE(fs::exists(log + ".partial-" + std::to_string(::getpid())));
}

TEST(Benchmark, BadFilesSayWhereAndWriteNoLog) {
  TempDir dir;
  const std::string maze = "  <Problem File=\"" + kReal + "/maze_prm.xml\"/>\n";
  EXPECT_EQ(error_running(bench_file(dir, maze, "  <Parameter Name=\"maxTimes\" Value=\"5\"/>\n")),
            dir.path("bench.xml") + ": line 4, <Parameter>: unknown parameter 'maxTimes' (known: maxTime, maxMem, runCount, "
            "timeBetweenUpdates, displayProgress, saveConsoleOutput, filename)");
  EXPECT_EQ(error_running(bench_file(dir, maze + "  <Problem File=\"none.xml\"/>\n", kQuick)),
            dir.path("bench.xml") + ": line 4, <Problem>: problem file 'none.xml' not found (looked for " + dir.path("none.xml") + ")");
  EXPECT_EQ(error_running(bench_file(dir, maze, "  <Parameter Name=\"runCount\" Value=\"2.5\"/>\n")),
            dir.path("bench.xml") + ": line 4, <Parameter>: runCount must be a whole number");
  maze_variant(dir, "kautham_rrt.xml", {{"<Name>omplPRM</Name>", "<Name>RRT</Name>"}});  // Kautham's own planner family
  EXPECT_NE(error_running(bench_file(dir, maze + "  <Problem File=\"kautham_rrt.xml\"/>\n", kQuick))
                .find("line 4, <Problem>: " + dir.path("kautham_rrt.xml") + ": unknown planner 'RRT' (known: omplBKPIECE"),
            std::string::npos);
  maze_variant(dir, "bad_parameter.xml", {{"MaxNearestNeighbors", "MaxNearestNeighbours"}});
  EXPECT_NE(error_running(bench_file(dir, maze + "  <Problem File=\"bad_parameter.xml\"/>\n", kQuick))
                .find("planner parameter 'MaxNearestNeighbours' is not one of omplPRM's"),
            std::string::npos);
  maze_variant(dir, "moved.xml", {{"<Home X=\"1.8\" Y=\"2.3\"", "<Home X=\"1.8\" Y=\"2.4\""}});
  EXPECT_NE(error_running(bench_file(dir, maze + "  <Problem File=\"moved.xml\"/>\n", kQuick))
                .find("line 4, <Problem>: " + dir.path("moved.xml") + " is another scene: obstacle 1 ("),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path("maze.log")));
}
