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

// Kautham's newer query form: RobotControl by name, ObstacleControl defaults placing obstacles
// through the obstacle control set (the obstacle's own Limits and Home), no Init/Goal at all.
TEST(Session, ObstacleControlsAndTheRobotControlQueryForm) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("box.urdf", body_urdf("bigbox", "<box size=\"0.2 0.2 0.2\"/>"));
  dir.write("boxes.cntr", R"(<ControlSet><Control name="bx"><DOF name="bigbox/X" value="1"/></Control></ControlSet>)");
  const std::string problem = dir.write("p.xml", R"(<?xml version="1.0"?><Problem name="q">
  <Robot robot="robot.urdf"><Limits name="X" min="0" max="4"/><Limits name="Y" min="0" max="4"/></Robot>
  <Obstacle obstacle="box.urdf"><Home X="1" Y="3" Z="0" WX="0" WY="0" WZ="1" TH="0"/><Limits name="X" min="0" max="2"/></Obstacle>
  <Controls obstacle="boxes.cntr"/>
  <Planner><Parameters><Name>omplRRTConnect</Name></Parameters><Queries><Query>
    <RobotControl name="robot/X" init="0.1" goal="0.9"/>
    <ObstacleControl name="bx" default="0.25"/>
    <!-- <Init>0.1 0.5</Init><Goal>0.9 0.5</Goal> -->
  </Query></Queries></Planner></Problem>)");
  Session session;
  session.open(problem, {});
  // The box: X = 0 + 0.25 * 2 = 0.5; Y and Z stay at Home (no Limits); the robot's Y control at 0.5.
  EXPECT_TRUE(session.obstacle_pose("bigbox").translation().isApprox(Eigen::Vector3d(0.5, 3, 0))) << session.obstacle_pose("bigbox").translation().transpose();
  EXPECT_EQ(session.scene().robot_query()->init, (std::vector<double>{0.1, 0.5}));
  EXPECT_EQ(session.scene().robot_query()->goal, (std::vector<double>{0.9, 0.5}));
  session.set_obstacle_controls({0.75});
  EXPECT_NEAR(session.obstacle_pose("bigbox").translation().x(), 1.5, 1e-12);
  // Robot at x 1.6, y 3 (controls 0.4, 0.75): in the box now, free once the box goes back.
  EXPECT_FALSE(session.check({0.4, 0.75}).free);
  session.set_obstacle_controls({0.0});
  EXPECT_TRUE(session.check({0.4, 0.75}).free);
  EXPECT_TRUE(session.connects({0.1, 0.75}, {0.9, 0.75}));
  session.set_obstacle_controls({0.75});
  EXPECT_FALSE(session.connects({0.1, 0.75}, {0.9, 0.75})) << "the box stands on the way";
  EXPECT_NO_THROW(session.path_rows());
}

// A backtracking client's checkpoints, on the arm carrying a can (attached at the grasp, resting
// 0.2 mm above its table): whatever changed since (the can put down elsewhere and the arm moved,
// another control set, a new query), rollback puts back the can in the hand as it was held, the
// arm, the controls and the query; again and again, to any checkpoint taken.
TEST(Session, RollbackRestoresTheSceneAsCheckpointed) {
  Session session;
  session.open(std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/real/arm_place.xml", {});
  const Scene& scene = session.scene();
  const Query q = *scene.robot_query();
  const std::vector<std::string> file_controls = scene.controls().names();  // arm.cntr's
  const int palm = session.link(0, std::string("gripper_palm"));
  const Eigen::Isometry3d held = session.link_pose(0, palm, {}).inverse() * session.obstacle_pose("can");
  const int carrying = session.checkpoint();

  session.detach("can");
  const Eigen::Isometry3d aside = pose_from_quaternion({0.2, 0.4, 1.2}, Eigen::Quaterniond::Identity());
  session.set_obstacle_pose("can", aside);
  session.set_robots_config(q.goal);
  const int put_down = session.checkpoint();
  session.use_default_controls(std::vector<double>(scene.parametrisation().default_controls().size(), 0.5),
                               std::vector<double>(scene.parametrisation().default_controls().size(), 0.5));
  ASSERT_NE(session.scene().controls().names(), file_controls);

  for (int round = 0; round < 2; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    session.rollback(carrying);
    ASSERT_EQ(session.scene().controls().names(), file_controls);
    EXPECT_TRUE(session.scene().world().is_attached(scene.obstacle_index("can")));
    // Carried as it was held: it follows the palm, at the grasp as at the goal.
    for (const std::vector<double>* at : {&q.init, &q.goal}) {
      session.set_robots_config(*at);
      EXPECT_TRUE(session.obstacle_pose("can").isApprox(session.link_pose(0, palm, {}) * held, 1e-12));
    }
    session.rollback(carrying);
    EXPECT_TRUE(session.robot_states()[0].root.isApprox(scene.states_at(q.init)[0].root, 1e-12));
    EXPECT_EQ(session.robot_states()[0].joints, scene.states_at(q.init)[0].joints);
    const std::vector<std::vector<double>> rows = session.path_rows();  // the file's query, carrying the can
    EXPECT_EQ(rows.front(), scene.row(scene.states_at(q.init)));
    EXPECT_EQ(rows.back(), scene.row(scene.states_at(q.goal)));

    session.rollback(put_down);
    EXPECT_FALSE(session.scene().world().is_attached(scene.obstacle_index("can")));
    EXPECT_TRUE(session.obstacle_pose("can").isApprox(aside, 1e-12));
    EXPECT_EQ(session.robot_states()[0].joints, scene.states_at(q.goal)[0].joints);
  }
}

TEST(Session, RollbackRefusalsSayWhyAndLeaveTheSessionUsable) {
  TempDir dir;
  Session session;
  open_corridor(session, dir);
  dir.write("cup.urdf", body_urdf("cup", "<sphere radius=\"0.05\"/>"));
  EXPECT_EQ(error_of([&] { session.rollback(0); }), "no checkpoint 0 (none taken since the problem was opened)");
  const int id = session.checkpoint();
  EXPECT_EQ(error_of([&] { session.rollback(id + 1); }), "no checkpoint 1 (ids 0 to 0)");
  session.set_obstacle_pose("block", at(2, 2));
  session.add_obstacle(dir.path("cup.urdf"), 1, at(3.8, 3.8));
  EXPECT_EQ(error_of([&] { session.rollback(id); }), "obstacles were added or removed since the checkpoint: it cannot be restored");
  EXPECT_TRUE(session.obstacle_pose("block").isApprox(at(2, 2))) << "a refused rollback changes nothing";
  session.remove_obstacle("cup");
  session.rollback(id);
  EXPECT_TRUE(session.obstacle_pose("block").isApprox(at(3.6, 3.6)));
  session.open(dir.path("p.xml"), {});
  EXPECT_EQ(error_of([&] { session.rollback(id); }), "no checkpoint 0 (none taken since the problem was opened)");
}
