// The session is the one owner of a planning session's state: every change drops the results
// that depend on it, and checks are safe from the threads of a parallel planner.
#include <gtest/gtest.h>

#include "error.h"
#include "fixtures.h"
#include "path_check.h"
#include "pose.h"
#include "session.h"

using namespace kautham;
using namespace kautham::test;

namespace {

// A 0.1 m cube in [0, 4]^2 (controls c = x / 4) and a block parked in a corner, off the way.
std::string open_corridor(Session& session, TempDir& dir) {
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("block.urdf", body_urdf("block", "<box size=\"0.6 0.6 0.5\"/>"));
  const std::string problem = dir.write("p.xml", planar_problem("robot.urdf", 0, 4, {{"block.urdf", "block", 3.6, 3.6, 0}}));
  session.open(problem, {});
  session.set_query({0.125, 0.5}, {0.875, 0.5});  // from x 0.5 to x 3.5 at y 2
  return problem;
}

Eigen::Isometry3d at(double x, double y) { return pose_from_quaternion({x, y, 0}, Eigen::Quaterniond::Identity()); }

}  // namespace

TEST(Session, MovingAnObstacleOntoThePathPlansAgain) {
  TempDir dir;
  Session session;
  open_corridor(session, dir);
  const std::vector<std::vector<double>> before = session.path_rows();
  // The block now stands where the path passed.
  const std::vector<double>& middle = before[before.size() / 2];
  session.set_obstacle_pose("block", at(middle[0], middle[1]));
  ASSERT_FALSE(session.check(middle).free);
  const std::vector<std::vector<double>> after = session.path_rows();
  for (size_t k = 0; k < after.size(); ++k) ASSERT_TRUE(session.check(after[k]).free) << "row " << k << " of the path after the move";
}

TEST(Session, EveryChangeDropsTheSolutionThatDependsOnIt) {
  TempDir dir;
  Session session;
  const std::string problem = open_corridor(session, dir);
  dir.write("cup.urdf", body_urdf("cup", "<sphere radius=\"0.05\"/>"));
  session.solve();
  auto replans = [&](const std::function<void()>& change) {
    const long checks = session.scene().checks_done();
    change();
    session.solve();
    return session.scene().checks_done() > checks;
  };
  EXPECT_FALSE(replans([] {})) << "a solved query is not planned again";
  EXPECT_FALSE(replans([&] { session.set_robots_config({0.2, 0.2}); })) << "where the robots stand is not the query";
  EXPECT_TRUE(replans([&] { session.set_planner("omplRRT"); }));
  EXPECT_TRUE(replans([&] { session.set_parameter("Range", "0.1"); }));
  EXPECT_TRUE(replans([&] { session.set_obstacle_pose("block", at(3.6, 0.4)); }));
  EXPECT_TRUE(replans([&] { session.add_obstacle(dir.path("cup.urdf"), 1, at(3.8, 3.8)); }));
  EXPECT_TRUE(replans([&] { session.remove_obstacle("cup"); }));
  EXPECT_TRUE(replans([&] { session.set_query({0.125, 0.5}, {0.875, 0.55}); }));
  EXPECT_TRUE(replans([&] { session.set_robot_home(0, at(0, 0.1)); }));
}

TEST(Session, RobotPoseFollowsItsHome) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  // X and Y fixed: the base stands at Home.
  Session session;
  session.open(dir.write("p.xml", planar_problem("robot.urdf", 0, 0, {})), {});
  session.set_robot_home(0, at(1, 2));
  EXPECT_TRUE(session.robot_states()[0].root.translation().isApprox(Eigen::Vector3d(1, 2, 0))) << session.robot_states()[0].root.translation().transpose();
  EXPECT_TRUE(session.link_pose(0, 0, {}).translation().isApprox(Eigen::Vector3d(1, 2, 0)));
}

TEST(Session, ErrorsSayWhatIsMissingAndNameNoService) {
  Session session;
  auto error_of = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of([&] { session.solve(); }), "no problem is open");
  EXPECT_EQ(error_of([&] { session.path_rows(); }), "no problem is open");
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  session.open(dir.write("p.xml", planar_problem("robot.urdf", 0, 4, {})), {});
  EXPECT_EQ(error_of([&] { session.solve(); }), "no query is set");
  EXPECT_EQ(error_of([&] { session.robot(4294967296LL); }), "no robot 4294967296 (the problem has 1)");
  EXPECT_EQ(error_of([&] { session.link(0, 4294967296LL); }), "no link 4294967296 in robot robot (it has 1 links)");
}

// omplpRRT plans with several threads on one scene: checks must not share state. Run under the
// tests' fixed seed; every path is re-checked.
TEST(Session, ParallelPlannerPathsAreCollisionFree) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("wall.urdf", body_urdf("wall", "<box size=\"0.1 3 0.5\"/>"));
  Session session;
  session.open(dir.write("maze.xml", planar_problem("robot.urdf", 0, 4, {{"wall.urdf", "w1", 1.3, 1.5, 0}, {"wall.urdf", "w2", 2.6, 2.5, 0}})), {});
  session.set_planner("omplpRRT");
  session.set_parameter("Thread Count", "4");
  session.set_parameter("_Max Planning Time", "5");
  int solved = 0;
  for (int run = 0; run < 10; ++run) {
    session.set_query({0.125, 0.125}, {0.875, 0.875 - run * 0.001});
    try {
      expect_collision_free(session.scene(), session.solve(), session.planner().resolution());
      ++solved;
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(solved, 9);
}
