// kautham_bench: planning-time statistics of a problem's query over seeded runs, and the rate of
// collision checks. Prints one markdown table row per problem (used by bench/run_motion.py).
// With --ik LINK: IK of the link at the poses it has in N random collision-free configurations,
// from the query's initial configuration, instead.
//   kautham_bench PROBLEM.xml [--runs N] [--time S] [--ik LINK]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "error.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"
#include "ik.h"
#include "session.h"

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

int bench_ik(const kautham::Scene& scene, const kautham::Query& q, const std::string& link, int runs, const char* problem) {
  kautham::IKRequest request;
  request.link = scene.robot(0).link_index(link);
  if (request.link < 0) throw kautham::Error("no link '" + link + "' in robot " + scene.robot_name(0));
  request.seed = q.init;
  request.time_budget = 2;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> times, c(scene.num_controls());
  int found = 0;
  for (int r = 0; r < runs; ++r) {
    do {
      for (double& x : c) x = u(rng);
    } while (!scene.check(c.data()).free);
    request.target = kautham::link_pose(scene, 0, request.link, c.data());
    request.random_seed = static_cast<unsigned>(r + 1);
    const auto start = std::chrono::steady_clock::now();
    found += kautham::solve_ik(scene, request).found;
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("| %s | %s | %d/%d | %.1f | %.1f |\n", std::filesystem::path(problem).filename().c_str(), link.c_str(), found, runs,
              1000 * percentile(times, 0.5), 1000 * percentile(times, 0.9));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: kautham_bench PROBLEM.xml [--runs N] [--time S] [--ik LINK]\n");
    return 64;
  }
  int runs = 50;
  std::string time = "10", ik_link;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--runs") runs = std::atoi(argv[i + 1]);
    else if (arg == "--time") time = argv[i + 1];
    else if (arg == "--ik") ik_link = argv[i + 1];
  }
  try {
    kautham::Session::set_seed(1);
    const auto load_start = std::chrono::steady_clock::now();
    kautham::Scene scene(kautham::read_problem(argv[1]));
    kautham::MotionPlanner planner(scene);
    const double load = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    planner.set_parameter("_Max Planning Time", time);
    if (!scene.robot_query()) throw kautham::Error(argv[1], "<Queries>", "the problem has no query to solve");
    const kautham::Query& q = *scene.robot_query();
    if (!ik_link.empty()) return bench_ik(scene, q, ik_link, runs, argv[1]);
    std::vector<double> plan_times, total_times;
    int solved = 0;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const kautham::PlanOutcome out = planner.solve(q.init, q.goal);
      total_times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (!out.solved) continue;
      ++solved;
      plan_times.push_back(out.planning_time);
    }
    // Collision checks of uniformly random controls, one core.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const int checks = 200000;
    std::vector<double> c(scene.num_controls());
    int free = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < checks; ++k) {
      for (double& x : c) x = u(rng);
      free += scene.check(c.data()).free;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("| %s | %d | %d/%d | %.1f | %.1f | %.1f | %.0f | %.0f %% | %.0f |\n", std::filesystem::path(argv[1]).filename().c_str(),
                scene.num_controls(), solved, runs, 1000 * percentile(plan_times, 0.5), 1000 * percentile(plan_times, 0.9),
                1000 * percentile(total_times, 0.5), checks / seconds, 100.0 * free / checks, 1000 * load);
    return 0;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_bench: error: %s\n", e.what());
    return 2;
  }
}
