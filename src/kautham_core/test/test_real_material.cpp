// Problems as users' own material comes (test/data/kautham/real/, written by its make_fixtures.py):
// meshes of 5,000 to 50,000 triangles in the four formats read (binary STL, COLLADA, Open Inventor,
// VRML 2), robot meshes by package:// names, a column exported in millimetres, and contacts at the
// ends of the queries (fingers closed on a can, a carried can on its table, a base on its floor).
// Each problem: what its comment says is in contact is (free exactly, touching within 1 mm), and 3
// runs plan (at least 2 of 3) within the file's _Max Planning Time, every path re-checked.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fixtures.h"
#include "geometry.h"
#include "motion_validator.h"
#include "path_check.h"
#include "planner.h"
#include "problem.h"
#include "scene.h"

using namespace kautham;
using namespace kautham::test;

namespace {

// Whether something checked against the robots (or what they carry) is closer than `distance`.
bool touches_within(const Scene& scene, const std::vector<double>& controls, double distance) {
  return scene.clearance(controls.data(), distance) < distance;
}

// All these problems are in metres: in contact means free, yet closer than 1 mm.
constexpr double kContact = 0.001;

void expect_in_contact(const Scene& scene, const std::vector<double>& controls, const std::string& what) {
  const CollisionReport exact = scene.check(controls.data());
  EXPECT_TRUE(exact.free) << what << ": " << exact.describe();
  EXPECT_TRUE(touches_within(scene, controls, kContact)) << what << ": nothing within 1 mm";
}

double time_limit(const Scene& scene) { return std::stod(scene.spec().planner_parameters.at("_Max Planning Time")); }

// Plans from init to goal (the problem's query by default) `runs` times: at least runs - 1 solved
// within the file's time limit (planning is random), every path re-checked. Returns the paths.
std::vector<PlanOutcome> expect_plans(const Scene& scene, int runs = 3, const std::vector<double>* from = nullptr, const std::vector<double>* to = nullptr) {
  MotionPlanner planner(scene);
  const Query& q = *scene.robot_query();
  const std::vector<double>& init = from ? *from : q.init;
  const std::vector<double>& goal = to ? *to : q.goal;
  const double limit = time_limit(scene);
  std::vector<PlanOutcome> paths;
  for (int k = 1; k <= runs; ++k) {
    SCOPED_TRACE("run " + std::to_string(k));
    const PlanOutcome out = planner.solve(init, goal);
    std::printf("  %s, run %d: %s, %.2f s\n", scene.spec().name.c_str(), k, out.solved ? "solved" : "not solved", out.planning_time);
    if (!out.solved) continue;
    EXPECT_LE(out.planning_time, limit);
    expect_collision_free(scene, out, planner.resolution());
    paths.push_back(out);
  }
  EXPECT_GE(paths.size() + 1, static_cast<size_t>(runs)) << "runs solved within " << limit << " s";
  return paths;
}

}  // namespace

// The motion check's distances are lower bounds within their slack, on meshes that nearly touch:
// a can (12,800 triangles) moved over a table top (20,120) from 0.1 mm to 20 cm above it, tilted.
TEST(RealMaterial, MeshDistanceBoundsHoldNearSurfaces) {
  GeometryCache cache;
  auto shape = [](const std::string& file) {
    Shape s;
    s.kind = Shape::Kind::Mesh;
    s.mesh = real_file("models/meshes/objects/" + file);
    return s;
  };
  fcl::CollisionObjectd can(cache.geometry(shape("can.iv"))), table(cache.geometry(shape("table.dae")));
  // FCL's own fit of the same meshes: our trees' boxes and swept spheres must hold their triangles
  // as FCL's do (the same exact distances, the same collisions).
  fcl::CollisionObjectd can_fcl(mesh_geometry(load_mesh(shape("can.iv").mesh), MeshFit::Fcl)),
      table_fcl(mesh_geometry(load_mesh(shape("table.dae").mesh), MeshFit::Fcl));
  const double top = table.collisionGeometry()->aabb_local.max_[2];
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 60; ++k) {
    const double height = 0.0001 * std::pow(2000.0, (u(rng) + 1) / 2);
    const Eigen::Isometry3d pose = Eigen::Translation3d(0.3 * u(rng), 0.3 * u(rng), top + height) *
                                   Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d(u(rng), u(rng), 0).normalized());
    can.setTransform(pose.linear(), pose.translation());
    can.computeAABB();
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&can, &table, request, result);
    const double exact = result.min_distance;
    can_fcl.setTransform(pose.linear(), pose.translation());
    can_fcl.computeAABB();
    fcl::DistanceResultd fcl_result;
    fcl::distance(&can_fcl, &table_fcl, request, fcl_result);
    EXPECT_NEAR(exact, fcl_result.min_distance, 1e-12) << "height " << height;
    const Eigen::Isometry3d sunk = Eigen::Translation3d(0, 0, -2 * height) * pose;
    for (fcl::CollisionObjectd* o : {&can, &can_fcl}) {
      o->setTransform(sunk.linear(), sunk.translation());
      o->computeAABB();
    }
    fcl::CollisionRequestd collide;
    fcl::CollisionResultd ours, fcls;
    EXPECT_EQ(fcl::collide(&can, &table, collide, ours), fcl::collide(&can_fcl, &table_fcl, collide, fcls)) << "sunk " << height;
    can.setTransform(pose.linear(), pose.translation());
    can.computeAABB();
    for (const double slack : {0.0, 0.25, 1.0}) {
      const double bound = lower_distance_bound(can, table, 1.0, slack);
      EXPECT_LE(bound, exact + 1e-12) << "height " << height << ", slack " << slack;
      EXPECT_GE(bound, exact / (1 + slack) - 1e-12) << "height " << height << ", slack " << slack;
    }
    EXPECT_NEAR(lower_distance_bound(can, table, exact / 2, 0.25), exact / 2, 1e-12) << "capped";
  }
}

// The same beside a fluted column (28,800 triangles, in millimetres) with the rover (one mesh)
// turned at random 1 mm to 20 cm from it, capped as the base among columns measures them, the
// second time from the first one's witness triangles.
TEST(RealMaterial, MeshDistanceBoundsHoldBesideAFlutedColumn) {
  GeometryCache cache;
  Shape column, rover;
  column.kind = rover.kind = Shape::Kind::Mesh;
  column.mesh = real_file("models/meshes/room/column_fluted_mm.stl");
  column.mesh_scale = Eigen::Vector3d::Constant(0.001);
  rover.mesh = real_file("models/meshes/rover/rover.stl");
  fcl::CollisionObjectd pillar(cache.geometry(column)), base(cache.geometry(rover));
  const fcl::AABBd& around = pillar.collisionGeometry()->aabb_local;
  const double radius = 0.5 * (around.max_[0] - around.min_[0]);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 60; ++k) {
    const double bearing = 2 * M_PI * u(rng), gap = 0.001 * std::pow(200.0, u(rng));
    // The rover's nearest side toward the column at `gap`, roughly: placed, then moved until it is.
    Eigen::Isometry3d pose = Eigen::Translation3d(0, 0, 0.0005) * Eigen::AngleAxisd(2 * M_PI * u(rng), Eigen::Vector3d::UnitZ());
    pose.translation().head<2>() = (radius + 0.5) * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    auto exact_distance = [&] {
      base.setTransform(pose.linear(), pose.translation());
      base.computeAABB();
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(&base, &pillar, request, result);
      return result.min_distance;
    };
    const Eigen::Vector3d away(std::cos(bearing), std::sin(bearing), 0);
    pose.translation() -= (exact_distance() - gap) * away;
    const double exact = exact_distance();
    ASSERT_GT(exact, 0) << "pose " << k;
    // Capped as the motion check caps it: just past the distance that certifies the motion.
    for (const double cap : {1.0, 1.2 * exact, 2 * exact})
      for (const double slack : {0.0, 0.25, 1.0}) {
        const double bound = lower_distance_bound(base, pillar, cap, slack), again = lower_distance_bound(base, pillar, cap, slack);
        EXPECT_LE(bound, exact + 1e-12) << "pose " << k << ", gap " << gap << ", cap " << cap << ", slack " << slack;
        EXPECT_GE(bound, exact / (1 + slack) - 1e-12) << "pose " << k << ", gap " << gap << ", cap " << cap << ", slack " << slack;
        EXPECT_LE(again, exact + 1e-12) << "from the witness: pose " << k << ", cap " << cap << ", slack " << slack;
        EXPECT_GE(again, exact / (1 + slack) - 1e-12) << "from the witness: pose " << k << ", cap " << cap << ", slack " << slack;
      }
  }
}

// A six-joint mesh arm from folded to a side grasp of a can standing on a table: the closed fingers
// 0.4 mm from the can's sides at the goal. From the pinch no arm motion is free (RRT-Connect's goal
// tree cannot grow there, with Kautham's check as with ours), so the arm plans to the grasp pose
// with the gripper open, then closes it: a motion into contact, accepted, as is opening it again;
// moving the arm sideways while pinching is refused. The file allows 30 s: the open-gripper query
// takes 0.2 to 10 s (median 2.3 s; Kautham's check 1.1 s) on an idle machine, twice that under load.
TEST(RealMaterial, ArmGraspsACanOnATable) {
  Scene scene(read_problem(real_file("arm_grasp.xml")));
  ASSERT_EQ(scene.num_controls(), 7);  // six joints, one gripper control for both fingers
  const Query& q = *scene.robot_query();
  EXPECT_TRUE(scene.check(q.init.data()).free) << scene.check(q.init.data()).describe();
  expect_in_contact(scene, q.goal, "grasp");
  std::vector<double> open = q.goal;
  open[6] = q.init[6];
  ASSERT_TRUE(scene.check(open.data()).free);
  expect_plans(scene, 3, &q.init, &open);
  MotionPlanner planner(scene);
  EXPECT_LT(first_collision_on_segment(scene, open.data(), q.goal.data(), planner.resolution(), false), 0) << "closing on the can";
  EXPECT_LT(first_collision_on_segment(scene, q.goal.data(), open.data(), planner.resolution(), false), 0) << "opening from the grasp";
  std::vector<double> aside = q.goal;
  aside[0] += 0.02;
  EXPECT_GE(first_collision_on_segment(scene, q.goal.data(), aside.data(), planner.resolution(), true), 0) << "pushing the can while pinching it";
}

// The same arm carrying the can (attached at the grasp) from the table to a second table: the can
// rests 0.2 mm above its support at both ends.
TEST(RealMaterial, ArmPlacesTheCanOnASecondTable) {
  Scene scene(read_problem(real_file("arm_place.xml")));
  ASSERT_EQ(scene.num_controls(), 7);
  const Query& q = *scene.robot_query();
  expect_in_contact(scene, q.init, "can on the first table");
  expect_in_contact(scene, q.goal, "can on the second table");
  expect_plans(scene);
}

// A mobile base among ten mesh columns and mesh walls, its wheels 0.5 mm above the floor slab: in
// contact along the whole motion.
TEST(RealMaterial, MobileBaseCrossesARoomOnItsFloor) {
  Scene scene(read_problem(real_file("base_columns.xml")));
  ASSERT_EQ(scene.num_controls(), 3);
  const Query& q = *scene.robot_query();
  expect_in_contact(scene, q.init, "start");
  expect_in_contact(scene, q.goal, "goal");
  for (const PlanOutcome& path : expect_plans(scene))
    for (size_t k = 0; k < path.controls.size(); k += 25) EXPECT_TRUE(touches_within(scene, path.controls[k], kContact)) << "path state " << k;
}

// A 2-D maze of mesh walls (one of them Open Inventor), solved by PRM.
TEST(RealMaterial, MazeOfMeshWallsByPRM) {
  Scene scene(read_problem(real_file("maze_prm.xml")));
  ASSERT_EQ(scene.num_controls(), 2);
  EXPECT_EQ(scene.spec().planner, "omplPRM");
  expect_plans(scene);
}

// A chamfered bar 0.3 m long (COLLADA) through the 0.2 m hole of a perforated plate (STL), turning to fit.
TEST(RealMaterial, BarTurnsThroughTheHoleOfAPlate) {
  Scene scene(read_problem(real_file("body_through_hole.xml")));
  ASSERT_EQ(scene.num_controls(), 6);
  expect_plans(scene);
}

// Straight motions that pass through a mesh obstacle are refused, though both their ends are free:
// the puck through a maze wall 0.1 m thick, the bar through the plate between its holes.
TEST(RealMaterial, StraightMotionThroughAMeshObstacleIsRefused) {
  {
    Scene scene(read_problem(real_file("maze_prm.xml")));
    MotionPlanner planner(scene);
    const std::vector<double> west{0.3 / 3.6, 1.8 / 3.6}, east{1.1 / 3.6, 1.8 / 3.6};  // (0.5, 2.0) and (1.3, 2.0): wall_1 at x = 0.9
    ASSERT_TRUE(scene.check(west.data()).free);
    ASSERT_TRUE(scene.check(east.data()).free);
    EXPECT_GE(first_collision_on_segment(scene, west.data(), east.data(), planner.resolution(), false), 0.0);
    EXPECT_GE(first_collision_on_segment(scene, east.data(), west.data(), planner.resolution(), false), 0.0);
  }
  {
    Scene scene(read_problem(real_file("body_through_hole.xml")));
    MotionPlanner planner(scene);
    // The bar along x at y = 0.2 (its Limit), z = 1, from x = -0.5 to x = 0.5: through solid plate
    // (the bar spans y 0.15 to 0.25; the middle hole ends at y = 0.1, the next one starts at 0.55).
    const std::vector<double> before{0.4 / 1.8, 1.0, 0.5, 0, 0, 0}, after{1.4 / 1.8, 1.0, 0.5, 0, 0, 0};
    ASSERT_TRUE(scene.check(before.data()).free);
    ASSERT_TRUE(scene.check(after.data()).free);
    EXPECT_GE(first_collision_on_segment(scene, before.data(), after.data(), planner.resolution(), false), 0.0);
    EXPECT_GE(first_collision_on_segment(scene, before.data(), after.data(), planner.resolution(), true), 0.0);
  }
}
