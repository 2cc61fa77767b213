// kautham_bench: planning-time statistics of a problem's query over seeded runs, the rate of
// collision checks and of motion checks. Prints one markdown table row per problem (used by
// bench/run_motion.py). --check kautham plans and checks motions as Kautham does (OMPL's
// DiscreteMotionValidator, exact checks Range / 5 apart): the baseline. With --ik LINK: IK of the
// link at the poses it has in N random collision-free configurations, from the query's initial
// configuration, instead. With --meshes: the problem's meshes, their bounding-volume trees built
// with our fit and with FCL's (build time, and the time of distance queries between robot and
// obstacle meshes placed near each other), side by side.
// --instances N: racing planner instances (MotionPlanner::set_instances; 1 makes runs repeat).
//   kautham_bench PROBLEM.xml [--runs N] [--time S] [--check swept|kautham] [--instances N] [--ik LINK] [--meshes]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "error.h"
#include "motion_validator.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"
#include "geometry.h"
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
    const auto start = std::chrono::steady_clock::now();
    found += kautham::solve_ik(scene, request).found;
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("| %s | %s | %d/%d | %.1f | %.1f |\n", std::filesystem::path(problem).filename().c_str(), link.c_str(), found, runs,
              1000 * percentile(times, 0.5), 1000 * percentile(times, 0.9));
  return 0;
}

// Bounding-volume trees of every mesh of the problem, our fit against FCL's, built in turn: build
// ms, and distance queries (within the motion check's factor of 2) of each robot mesh against each
// obstacle mesh at random poses where their boxes nearly meet (mean microseconds).
int bench_meshes(const kautham::Scene& scene, int runs, const char* problem) {
  using Fit = kautham::MeshFit;
  std::vector<std::pair<kautham::TriangleMesh, bool>> meshes;  // (mesh, a robot's)
  std::set<std::pair<std::string, bool>> seen;
  auto collect = [&](const kautham::RobotModel& model, bool robot) {
    for (const kautham::Link& link : model.links)
      for (const kautham::Shape& s : link.shapes)
        if (s.kind == kautham::Shape::Kind::Mesh && seen.insert({s.mesh, robot}).second) {
          kautham::TriangleMesh mesh = kautham::load_mesh(s.mesh);
          for (fcl::Vector3d& v : mesh.vertices) v = v.cwiseProduct(s.mesh_scale);
          meshes.emplace_back(std::move(mesh), robot);
        }
  };
  for (int r = 0; r < scene.world().num_robots(); ++r) collect(scene.robot(r), true);
  for (int o = 0; o < scene.world().num_obstacles(); ++o) collect(scene.world().obstacle_model(o), false);
  if (meshes.empty()) throw kautham::Error(std::string(problem) + ": the problem has no meshes");
  size_t triangles = 0;
  for (const auto& m : meshes) triangles += m.first.triangles.size();
  std::map<Fit, double> build_ms;
  std::map<Fit, std::vector<std::shared_ptr<fcl::CollisionGeometryd>>> trees;
  for (int r = 0; r < std::max(1, runs); ++r)
    for (const Fit fit : {Fit::Axes, Fit::Fcl}) {
      trees[fit].clear();
      const auto start = std::chrono::steady_clock::now();
      for (const auto& m : meshes) trees[fit].push_back(kautham::mesh_geometry(m.first, fit));
      build_ms[fit] += 1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / std::max(1, runs);
    }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::map<Fit, double> query_us;
  int queries = 0;
  for (size_t a = 0; a < meshes.size(); ++a)
    for (size_t b = 0; b < meshes.size(); ++b) {
      if (!meshes[a].second || meshes[b].second) continue;
      for (int k = 0; k < 20; ++k) {
        // b's box centre, a placed in a random orientation with its centre just outside b's box.
        const fcl::AABBd &box_a = trees[Fit::Axes][a]->aabb_local, &box_b = trees[Fit::Axes][b]->aabb_local;
        Eigen::Isometry3d pose_a = Eigen::Isometry3d::Identity();
        pose_a.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
        const Eigen::Vector3d direction = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        const double reach = 0.5 * (box_b.max_ - box_b.min_).cwiseAbs().dot(direction.cwiseAbs()) + 0.5 * box_a.radius() * (0.2 + 0.2 * (u(rng) + 1));
        pose_a.translation() = box_b.center() + reach * direction - pose_a.linear() * box_a.center();
        for (const Fit fit : {Fit::Axes, Fit::Fcl}) {
          fcl::CollisionObjectd oa(trees[fit][a], pose_a), ob(trees[fit][b], Eigen::Isometry3d::Identity());
          const auto start = std::chrono::steady_clock::now();
          kautham::lower_distance_bound(oa, ob, 1e9, 1);  // as the motion check asks (test_real_material checks both trees agree)
          query_us[fit] += 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        ++queries;
      }
    }
  std::printf("| %s | %zu | %zu | %.1f | %.1f | %.2f | %d | %.1f | %.1f | %.2f |\n", std::filesystem::path(problem).filename().c_str(), meshes.size(),
              triangles, build_ms[Fit::Axes], build_ms[Fit::Fcl], build_ms[Fit::Axes] / build_ms[Fit::Fcl], queries,
              queries ? query_us[Fit::Axes] / queries : 0.0, queries ? query_us[Fit::Fcl] / queries : 0.0,
              query_us[Fit::Fcl] > 0 ? query_us[Fit::Axes] / query_us[Fit::Fcl] : 0.0);
  return 0;
}

// Motions checked per second, and resolution-spaced states certified per second, on straight
// motions of one Range (0.05 of control space, RRT-Connect's step) from random free states in
// random directions: the motion check alone, as the planner calls it.
std::pair<double, double> motion_check_rate(const kautham::Scene& scene, kautham::MotionPlanner::MotionCheck check, double resolution) {
  namespace ob = ompl::base;
  const int n = scene.num_controls();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&scene](const ob::State* s) { return scene.check(s->as<ob::RealVectorStateSpace::StateType>()->values).free; });
  if (check == kautham::MotionPlanner::MotionCheck::Swept) si->setMotionValidator(std::make_shared<kautham::SweptMotionValidator>(si, scene, resolution));
  else si->setStateValidityCheckingResolution(std::min(1.0, 0.05 / 5 / std::sqrt(static_cast<double>(n))));
  si->setup();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const int motions = 2000;
  std::vector<std::pair<ob::State*, ob::State*>> segments;
  double states = 0;
  while (static_cast<int>(segments.size()) < motions) {
    ob::State* a = si->allocState();
    ob::State* b = si->allocState();
    double* va = a->as<ob::RealVectorStateSpace::StateType>()->values;
    double* vb = b->as<ob::RealVectorStateSpace::StateType>()->values;
    do {
      for (int i = 0; i < n; ++i) va[i] = u(rng);
    } while (!scene.check(va).free);
    double norm = 0;
    std::vector<double> d(n);
    for (double& x : d) { x = g(rng); norm += x * x; }
    for (int i = 0; i < n; ++i) vb[i] = std::clamp(va[i] + 0.05 * d[i] / std::sqrt(norm), 0.0, 1.0);
    states += kautham::intervals_between(scene, va, vb, resolution);
    segments.push_back({a, b});
  }
  const auto start = std::chrono::steady_clock::now();
  int valid = 0;
  for (const auto& [a, b] : segments) valid += si->checkMotion(a, b);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& [a, b] : segments) { si->freeState(a); si->freeState(b); }
  (void)valid;
  return {motions / seconds, states / seconds};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: kautham_bench PROBLEM.xml [--runs N] [--time S] [--check swept|kautham] [--instances N] [--ik LINK] [--meshes]\n");
    return 64;
  }
  int runs = 50;
  std::string time = "10", ik_link, check = "swept";
  long instances = 0;
  bool meshes = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--meshes") { meshes = true; continue; }
    if (i + 1 >= argc) break;
    if (arg == "--runs") runs = std::atoi(argv[i + 1]);
    else if (arg == "--time") time = argv[i + 1];
    else if (arg == "--ik") ik_link = argv[i + 1];
    else if (arg == "--check") check = argv[i + 1];
    else if (arg == "--instances") instances = std::atol(argv[i + 1]);
    ++i;
  }
  try {
    kautham::MotionPlanner::set_instances(instances);
    kautham::Session::set_seed(1);
    const auto load_start = std::chrono::steady_clock::now();
    kautham::Scene scene(kautham::read_problem(argv[1]));
    kautham::MotionPlanner planner(scene);
    const double load = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    planner.set_parameter("_Max Planning Time", time);
    if (check != "swept" && check != "kautham") throw kautham::Error("--check: expected swept or kautham, got '" + check + "'");
    const auto motion_check = check == "swept" ? kautham::MotionPlanner::MotionCheck::Swept : kautham::MotionPlanner::MotionCheck::KauthamDiscrete;
    planner.set_motion_check(motion_check);
    if (!scene.robot_query()) throw kautham::Error(argv[1], "<Queries>", "the problem has no query to solve");
    const kautham::Query& q = *scene.robot_query();
    if (!ik_link.empty()) return bench_ik(scene, q, ik_link, runs, argv[1]);
    if (meshes) return bench_meshes(scene, runs, argv[1]);
    std::vector<double> plan_times, total_times;
    int solved = 0;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const kautham::PlanOutcome out = planner.solve(q.init, q.goal);
      total_times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      plan_times.push_back(out.planning_time);  // a failed run counts with the time it took (the limit)
      solved += out.solved;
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
    const auto [motions_per_s, states_per_s] = motion_check_rate(scene, motion_check, planner.resolution());
    std::printf("| %s | %s | %d | %d/%d | %.1f | %.1f | %.1f | %.0f | %.0f | %.0f | %.0f %% | %.0f |\n", std::filesystem::path(argv[1]).filename().c_str(),
                check.c_str(), scene.num_controls(), solved, runs, 1000 * percentile(plan_times, 0.5), 1000 * percentile(plan_times, 0.9),
                1000 * percentile(total_times, 0.5), motions_per_s, states_per_s, checks / seconds, 100.0 * free / checks, 1000 * load);
    return 0;
  } catch (const kautham::Error& e) {
    std::fprintf(stderr, "kautham_bench: error: %s\n", e.what());
    return 2;
  }
}
