#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "fixtures.h"
#include "ik.h"
#include "path_check.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"
#include "session.h"

using namespace kautham;
using namespace kautham::test;

TEST(Planning, MazeSuccessRateOver20Runs) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("wall.urdf", body_urdf("wall", "<box size=\"0.1 3 0.5\"/>"));
  // Two walls in [0, 4]^2: pass the first at the top, the second at the bottom.
  Scene scene(read_problem(dir.write("maze.xml", planar_problem("robot.urdf", 0, 4, {{"wall.urdf", "w1", 1.3, 1.5, 0}, {"wall.urdf", "w2", 2.6, 2.5, 0}}))));
  MotionPlanner planner(scene);
  planner.set_parameter("_Max Planning Time", "5");
  int solved = 0;
  for (int run = 0; run < 20; ++run) {
    const PlanOutcome path = planner.solve({0.125, 0.125}, {0.875, 0.875});
    if (!path.solved) continue;
    ++solved;
    expect_collision_free(scene, path, planner.resolution());
    EXPECT_NEAR(path.controls.front()[0], 0.125, 1e-9);
    EXPECT_NEAR(path.controls.back()[1], 0.875, 1e-9);
  }
  EXPECT_GE(solved, 19);
}

TEST(Planning, DemoArmSuccessRateOver20Runs) {
  Scene scene(read_problem(demo_file("tiago_kitchen_arm_A.xml")));
  MotionPlanner planner(scene);
  planner.set_parameter("_Max Planning Time", "5");
  ASSERT_EQ(scene.num_controls(), 9);
  const Query& q = *scene.robot_query();
  int solved = 0;
  unsigned vertices = 0;
  for (int run = 0; run < 20; ++run) {
    const PlanOutcome path = planner.solve(q.init, q.goal);
    if (!path.solved) continue;
    ++solved;
    vertices += planner.graph_size().first;
    expect_collision_free(scene, path, planner.resolution());
  }
  EXPECT_GE(solved, 19);
  // The search's work, not its time (bench/run_motion.py prints that): 35 vertices on average when
  // written, 10 times that is a search gone wrong.
  EXPECT_LT(vertices / std::max(solved, 1), 350u) << "mean vertices of RRT-Connect's trees";
}

// The resolution is the robots' workspace's: an obstacle 1 km away that no robot can reach leaves
// it as it is (it made it 60 times coarser, and an arm query that plans in 0.02 s found no path in
// 20 s); one that reaches into the workspace from far away widens it.
TEST(Planning, AnObstacleNoRobotCanReachLeavesTheResolution) {
  Scene scene(read_problem(demo_file("tiago_kitchen_arm_A.xml")));
  const double before = MotionPlanner(scene).resolution();
  scene.add_obstacle(demo_file("models/wall.urdf"), "far_wall", 1, Eigen::Isometry3d(Eigen::Translation3d(1000, 0, 0)));
  EXPECT_NEAR(MotionPlanner(scene).resolution(), before, 1e-12);
  MotionPlanner planner(scene);
  const Query& q = *scene.robot_query();
  PlanOutcome path = planner.solve(q.init, q.goal);
  ASSERT_TRUE(path.solved) << path.message;
  expect_collision_free(scene, path, planner.resolution());
  scene.add_obstacle(demo_file("models/wall.urdf"), "long_wall", 60, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0)));
  EXPECT_GT(MotionPlanner(scene).resolution(), 2 * before) << "a wall 60 times longer, from the workspace outwards";
}

// A narrow passage in non-metric units (a scene 300 across): the motion resolution follows the
// scene's size, so it is solved in well under a second (with an absolute 1 cm it took tens of s;
// bench/run_motion.py prints the time), with small trees.
TEST(Planning, FreeFlyerThroughAHoleInSceneUnits) {
  Scene scene(read_problem(std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/freeflyer/lshape_through_hole.xml"));
  MotionPlanner planner(scene);
  EXPECT_NEAR(planner.resolution(), scene.extent() / 1650, 1e-12);
  EXPECT_GT(planner.resolution(), 0.3);
  const Query& q = *scene.robot_query();
  int solved = 0;
  for (int run = 0; run < 20; ++run) {
    const PlanOutcome path = planner.solve(q.init, q.goal);
    if (!path.solved) continue;
    ++solved;
    EXPECT_LT(planner.graph_size().first, 4000u) << "vertices of RRT-Connect's trees (138 to 843 when written)";
    expect_collision_free(scene, path, planner.resolution());
  }
  EXPECT_GE(solved, 19);
}

TEST(Planning, UnreachableGoalTimesOutWithAMessage) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("ring.urdf", R"(<?xml version="1.0"?><robot name="ring"><link name="body">
    <collision><origin xyz="0 0.5 0"/><geometry><box size="1.1 0.1 1"/></geometry></collision>
    <collision><origin xyz="0 -0.5 0"/><geometry><box size="1.1 0.1 1"/></geometry></collision>
    <collision><origin xyz="0.5 0 0"/><geometry><box size="0.1 1.1 1"/></geometry></collision>
    <collision><origin xyz="-0.5 0 0"/><geometry><box size="0.1 1.1 1"/></geometry></collision></link></robot>)");
  Scene scene(read_problem(dir.write("p.xml", planar_problem("robot.urdf", -2, 2, {{"ring.urdf", "ring", 0, 0, 0}}))));
  MotionPlanner planner(scene);
  planner.set_parameter("_Max Planning Time", "0.2");
  const PlanOutcome path = planner.solve({0.5, 0.5}, {0.9, 0.9});  // from inside the closed ring
  EXPECT_FALSE(path.solved);
  EXPECT_NE(path.message.find("no path found within _Max Planning Time"), std::string::npos) << path.message;
  EXPECT_NE(planner.solve({0.5, 0.5}, {0.625, 0.5}).message.find("goal configuration is in collision: robot/body collides with ring"),
            std::string::npos);
}

// RRT-Connect stops at its first solution and runs on one core: one instance a core races, the
// first exact solution stopping the others. RRT* (it optimises until the time limit), PRM and pRRT
// (threads of their own) and the Kautham baseline search alone; set_instances asks for as many as
// given (1: seeded runs repeat). Raced, the bar through the plate still answers paths that
// re-check, within its limit (UnreachableGoalTimesOutWithAMessage times out raced).
TEST(Planning, PlannersThatStopAtTheirFirstSolutionRaceOneInstanceACore) {
  Scene scene(read_problem(real_file("body_through_hole.xml")));
  MotionPlanner planner(scene);
  EXPECT_EQ(planner.instances(), std::max(1u, std::thread::hardware_concurrency()));
  MotionPlanner::set_instances(1);
  EXPECT_EQ(planner.instances(), 1u) << "asked alone";
  MotionPlanner::set_instances(3);
  EXPECT_EQ(planner.instances(), 3u);
  EXPECT_THROW(MotionPlanner::set_instances(-1), Error);
  EXPECT_THROW(MotionPlanner::set_instances(MotionPlanner::kMostInstances + 1), Error);
  EXPECT_EQ(planner.instances(), 3u) << "a refused number leaves the setting";
  MotionPlanner::set_instances(0);
  for (const char* alone : {"omplRRTStar", "omplPRM", "omplpRRT"}) {
    planner.set_planner(alone);
    EXPECT_EQ(planner.instances(), 1u) << alone;
  }
  planner.set_planner("omplRRTConnect");
  planner.set_motion_check(MotionPlanner::MotionCheck::KauthamDiscrete);
  EXPECT_EQ(planner.instances(), 1u) << "the baseline";
  planner.set_motion_check(MotionPlanner::MotionCheck::Swept);
  const Query& q = *scene.robot_query();
  for (int run = 0; run < 5; ++run) {
    const PlanOutcome path = planner.solve(q.init, q.goal);
    ASSERT_TRUE(path.solved) << path.message;
    EXPECT_LT(path.planning_time, planner.max_time());
    expect_collision_free(scene, path, planner.resolution());
  }
}

TEST(InverseKinematics, ReachesAPoseOfTheDemoArmCollisionFree) {
  Scene scene(read_problem(demo_file("tiago_kitchen_arm_A.xml")));
  const Query& q = *scene.robot_query();
  const int tool = scene.robot(0).link_index("arm_tool_link");
  ASSERT_EQ(tool, 14);  // Kautham's TIAGo link index
  IKRequest request;
  request.link = tool;
  request.target = link_pose(scene, 0, tool, q.goal.data());
  request.seed = q.init;
  request.time_budget = 5;
  const IKResult r = solve_ik(scene, request);
  ASSERT_TRUE(r.found) << r.message;
  const Eigen::Isometry3d reached = link_pose(scene, 0, tool, r.controls.data());
  EXPECT_LT((reached.translation() - request.target.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear() * request.target.linear().transpose()).angle(), 1e-2);
  EXPECT_TRUE(scene.check(r.controls.data()).free);
  for (double c : r.controls) {
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
  }
  // Out of reach, 3 m above the robot: refused at once with the distance (issue 25, item 10), not
  // after the whole budget.
  request.target.translation() = Eigen::Vector3d(0.25, 0, 3.5);
  request.time_budget = 10;  // never spent: the bound refuses it first
  const IKResult far = solve_ik(scene, request);
  EXPECT_FALSE(far.found);
  EXPECT_EQ(far.attempts, 0) << far.message;
  EXPECT_NE(far.message.find("m beyond the arm's reach of"), std::string::npos) << far.message;
  // Just within the bound (a point of the sphere it draws) the search runs.
  request.time_budget = 0.2;
  request.target.translation() = link_pose(scene, 0, 3, q.init.data()).translation() + Eigen::Vector3d(0, 0, 0.5);  // 3: torso_fixed_link, where the arm hangs from
  EXPECT_GT(solve_ik(scene, request).attempts, 0);
}

// The restarts draw from OMPL's random numbers: the session's seed (the node's ~seed) repeats an IK
// search exactly, another seed searches elsewhere (they used a generator seeded with 1 on every call).
TEST(InverseKinematics, RestartsFollowTheSessionSeed) {
  Scene scene(read_problem(demo_file("tiago_kitchen_arm_A.xml")));
  IKRequest request;
  request.link = scene.robot(0).link_index("arm_tool_link");
  request.seed = scene.robot_query()->init;
  request.time_budget = 30;  // a safety net: every target here is found in a few attempts
  // Poses of the tool at free configurations far from the seed, so that most need restarts.
  std::mt19937 pick(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Isometry3d> targets;
  std::vector<double> c(scene.num_controls());
  while (targets.size() < 6) {
    for (double& x : c) x = u(pick);
    if (scene.check(c.data()).free) targets.push_back(link_pose(scene, 0, request.link, c.data()));
  }
  auto search = [&](unsigned long seed) {
    Session::set_seed(seed);  // OMPL logs that generation already started; it reseeds all the same
    std::vector<std::pair<int, std::vector<double>>> found;
    for (const Eigen::Isometry3d& target : targets) {
      request.target = target;
      const IKResult r = solve_ik(scene, request);
      EXPECT_TRUE(r.found) << r.message;
      found.emplace_back(r.attempts, r.controls);
    }
    return found;
  };
  const auto first = search(7);
  int restarted = 0;
  for (const auto& [attempts, controls] : first) restarted += attempts > 1;
  ASSERT_GE(restarted, 2) << "targets that needed a random restart";
  EXPECT_EQ(search(7), first);
  EXPECT_NE(search(8), first);
}

// Every problem of the demo and of the fixtures: solved, every path state re-checked (also by a step
// that does not use the planner's motion bound), every base inside its world-frame Limits.
TEST(Planning, EveryDemoAndFixtureProblemSolvesInsideItsLimits) {
  std::vector<std::string> problems;
  for (const std::string& folder : {std::string(FLEXTAMP_SOURCE_DIR) + "/demo/tiago_kitchen", std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham"})
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      // test/data/kautham/real has tests of its own (test_real_material.cpp).
      if (entry.path().extension() == ".xml" && entry.path().parent_path().filename() != "configs" &&
          entry.path().parent_path().filename() != "real")
        problems.push_back(entry.path().string());
  ASSERT_GE(problems.size(), 3u);
  for (const std::string& problem : problems) {
    SCOPED_TRACE(problem);
    Scene scene(read_problem(problem));
    if (!scene.robot_query()) continue;
    MotionPlanner planner(scene);
    const PlanOutcome path = planner.solve(scene.robot_query()->init, scene.robot_query()->goal);
    ASSERT_TRUE(path.solved) << path.message;
    expect_collision_free(scene, path, planner.resolution());
    for (const std::vector<double>& controls : path.controls)
      for (int r = 0; r < scene.num_robots(); ++r) {
        const Eigen::Vector3d base = scene.states_at(controls)[r].root.translation();
        for (int a = 0; a < 3; ++a) {
          const Limit& limit = scene.spec().robots[r].limits[a];
          if (!limit.given) continue;
          EXPECT_GE(base[a], limit.min - 1e-9);
          EXPECT_LE(base[a], limit.max + 1e-9);
        }
      }
  }
}
