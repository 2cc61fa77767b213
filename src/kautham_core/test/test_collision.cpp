#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

#include "fixtures.h"
#include "geometry.h"
#include "ik.h"
#include "robot_model.h"
#include "problem.h"
#include "motion_validator.h"
#include "planner.h"
#include "scene.h"
#include "session.h"

#include <cstring>

using namespace kautham;
using namespace kautham::test;

namespace {

// A 0.2 m cube robot moving in X and Y over [-2, 2]; obstacles of half-width 0.1 centred at x = 1
// touch it when it stands at x = 0.8.
double control_for_x(double x) { return (x + 2) / 4; }

CollisionReport check_at(const Scene& scene, double x) {
  const double c[2] = {control_for_x(x), control_for_x(0)};
  return scene.check(c);
}

const char* kCubeStl = R"(solid cube
facet normal 0 0 -1 outer loop vertex -0.1 -0.1 -0.1 vertex 0.1 0.1 -0.1 vertex 0.1 -0.1 -0.1 endloop endfacet
facet normal 0 0 -1 outer loop vertex -0.1 -0.1 -0.1 vertex -0.1 0.1 -0.1 vertex 0.1 0.1 -0.1 endloop endfacet
facet normal 0 0 1 outer loop vertex -0.1 -0.1 0.1 vertex 0.1 -0.1 0.1 vertex 0.1 0.1 0.1 endloop endfacet
facet normal 0 0 1 outer loop vertex -0.1 -0.1 0.1 vertex 0.1 0.1 0.1 vertex -0.1 0.1 0.1 endloop endfacet
facet normal -1 0 0 outer loop vertex -0.1 -0.1 -0.1 vertex -0.1 -0.1 0.1 vertex -0.1 0.1 0.1 endloop endfacet
facet normal -1 0 0 outer loop vertex -0.1 -0.1 -0.1 vertex -0.1 0.1 0.1 vertex -0.1 0.1 -0.1 endloop endfacet
facet normal 1 0 0 outer loop vertex 0.1 -0.1 -0.1 vertex 0.1 0.1 -0.1 vertex 0.1 0.1 0.1 endloop endfacet
facet normal 1 0 0 outer loop vertex 0.1 -0.1 -0.1 vertex 0.1 0.1 0.1 vertex 0.1 -0.1 0.1 endloop endfacet
facet normal 0 -1 0 outer loop vertex -0.1 -0.1 -0.1 vertex 0.1 -0.1 -0.1 vertex 0.1 -0.1 0.1 endloop endfacet
facet normal 0 -1 0 outer loop vertex -0.1 -0.1 -0.1 vertex 0.1 -0.1 0.1 vertex -0.1 -0.1 0.1 endloop endfacet
facet normal 0 1 0 outer loop vertex -0.1 0.1 -0.1 vertex 0.1 0.1 0.1 vertex 0.1 0.1 -0.1 endloop endfacet
facet normal 0 1 0 outer loop vertex -0.1 0.1 -0.1 vertex -0.1 0.1 0.1 vertex 0.1 0.1 0.1 endloop endfacet
endsolid cube
)";

}  // namespace

class PrimitiveAndMeshObstacles : public ::testing::TestWithParam<std::string> {};

TEST_P(PrimitiveAndMeshObstacles, ClearTouchingAndPenetrating) {
  TempDir dir;
  dir.write("cube.stl", kCubeStl);
  dir.write("cube.iv", "#Inventor V2.1 ascii\nSeparator { Cube { width 0.2 height 0.2 depth 0.2 } }\n");
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.2 0.2 0.2\"/>"));
  const std::map<std::string, std::string> geometry = {
      {"box", "<box size=\"0.2 0.2 0.2\"/>"}, {"cylinder", "<cylinder radius=\"0.1\" length=\"0.2\"/>"},
      {"sphere", "<sphere radius=\"0.1\"/>"}, {"assimp_stl", "<mesh filename=\"cube.stl\"/>"},
      {"coin_iv", "<mesh filename=\"cube.iv\"/>"}, {"scaled_stl", "<mesh filename=\"cube.stl\" scale=\"2 2 2\"/>"}};
  dir.write("obstacle.urdf", body_urdf("obstacle", geometry.at(GetParam())));
  Scene scene(read_problem(dir.write("p.xml", planar_problem("robot.urdf", -2, 2, {{"obstacle.urdf", "thing", 1, 0, 0}}))));
  const double contact = GetParam() == "scaled_stl" ? 0.7 : 0.8;
  EXPECT_TRUE(check_at(scene, contact - 0.01).free) << "clear by 1 cm";
  EXPECT_TRUE(check_at(scene, contact - 1e-4).free) << "clear by 0.1 mm";
  const CollisionReport touching = check_at(scene, contact + 1e-4);
  EXPECT_FALSE(touching.free) << "overlapping by 0.1 mm";
  EXPECT_EQ(touching.describe(), "robot/body collides with thing");
  EXPECT_FALSE(check_at(scene, contact + 0.01).free) << "penetrating by 1 cm";
  const bool mesh = GetParam().find("stl") != std::string::npos || GetParam() == "coin_iv";
  if (mesh) {
    EXPECT_EQ(scene.meshes_loaded(), 1u);
  } else {
    EXPECT_FALSE(check_at(scene, 1.0).free) << "centred on it (a mesh is a surface: a body inside it does not collide)";
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, PrimitiveAndMeshObstacles,
                         ::testing::Values("box", "cylinder", "sphere", "assimp_stl", "coin_iv", "scaled_stl"));

TEST(Collision, MeshesAreLoadedOncePerFileAndScale) {
  TempDir dir;
  dir.write("cube.stl", kCubeStl);
  dir.write("robot.urdf", body_urdf("robot", "<mesh filename=\"cube.stl\"/>"));
  dir.write("o1.urdf", body_urdf("o1", "<mesh filename=\"cube.stl\"/>"));
  dir.write("o2.urdf", body_urdf("o2", "<mesh filename=\"cube.stl\" scale=\"0.5 0.5 0.5\"/>"));
  Scene scene(read_problem(dir.write("p.xml", planar_problem("robot.urdf", -2, 2, {{"o1.urdf", "a", 1, 1, 0}, {"o1.urdf", "b", -1, 1, 0}, {"o2.urdf", "c", 1, -1, 0}}))));
  EXPECT_EQ(scene.meshes_loaded(), 2u);
}

TEST(Collision, DisabledObstaclesAreSkipped) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.2 0.2 0.2\"/>"));
  dir.write("box.urdf", body_urdf("box", "<box size=\"0.2 0.2 0.2\"/>"));
  std::string xml = planar_problem("robot.urdf", -2, 2, {{"box.urdf", "ghost", 1, 0, 0}});
  xml.replace(xml.find("<KauthamName name=\"ghost\"/>"), 0, "<Collision enabled=\"false\"/>");
  Scene scene(read_problem(dir.write("p.xml", xml)));
  EXPECT_TRUE(check_at(scene, 1.0).free);
}

namespace {

// A fixed base with one arm joint about z; the hand is a 0.1 m cube 0.5 m out along x.
const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="hand"><collision><origin xyz="0.5 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="hand"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>)";
double arm_control(double angle) { return (angle + 2) / 4; }

}  // namespace

TEST(Collision, AttachedObjectMovesWithItsLinkAndIsCheckedAgainstTheWorld) {
  TempDir dir;
  dir.write("arm.urdf", kArm);
  dir.write("can.urdf", body_urdf("can", "<sphere radius=\"0.05\"/>"));
  dir.write("wall.urdf", body_urdf("wall", "<box size=\"2 0.2 1\"/>"));
  // The can overlaps the hand a little (as a grasped object does); the wall lies across y = 0.7,
  // out of the hand's reach at 90 degrees (0.55 m) but not of the can's (0.63 m).
  Session session;
  session.open(dir.write("p.xml", planar_problem("arm.urdf", 0, 0, {{"can.urdf", "can", 0.58, 0, 0}, {"wall.urdf", "wall", 0, 0.7, 0}})), {});
  ASSERT_EQ(session.scene().num_controls(), 1);
  const std::vector<double> straight{arm_control(0)}, turned{arm_control(M_PI / 2)};
  EXPECT_EQ(session.check(straight).describe(), "arm/hand collides with can");
  EXPECT_TRUE(session.check(turned).free);  // the can stays behind; the hand clears the wall
  session.set_robots_config(straight);
  session.attach(0, 1, "can");
  EXPECT_TRUE(session.check(straight).free) << "an attached object is not checked against the link holding it";
  EXPECT_EQ(session.check(turned).describe(), "can (attached) collides with wall");
  session.set_robots_config(turned);
  EXPECT_NEAR(session.obstacle_pose("can").translation().y(), 0.58, 1e-9) << "a carried object is where its link holds it";
  session.set_robots_config(straight);
  session.detach("can");
  EXPECT_TRUE(session.check(turned).free);
  EXPECT_NEAR(session.obstacle_pose("can").translation().x(), 0.58, 1e-9);
}

TEST(Collision, SelfCollisionBetweenNonAdjacentLinks) {
  TempDir dir;
  // base -j1- l1 -j2- l2: base/l1 and l1/l2 are adjacent; base/l2 are not.
  dir.write("fold.urdf", R"(<?xml version="1.0"?>
<robot name="fold">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.4 0.05 0.05"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.4 0.05 0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
</robot>)");
  Scene scene(read_problem(dir.write("p.xml", planar_problem("fold.urdf", 0, 0, {}))));
  ASSERT_EQ(scene.num_controls(), 2);
  const double open[2] = {0.5, 0.5}, folded[2] = {0.5, (3.05 + 3.1) / 6.2};
  EXPECT_TRUE(scene.check(open).free);
  // Folded back, l2 lies along l1 (adjacent: not checked) and reaches into the base (checked).
  EXPECT_EQ(scene.check(folded).describe(), "fold/base collides with fold/l2");
}

// Kautham never checks neighbours in link order: a hand whose fingertips touch (tip_a, tip_b, written
// one after the other) opens; a third finger written after a spacer link is checked.
TEST(Collision, NeighboursInLinkOrderAreNotChecked) {
  TempDir dir;
  auto finger = [](const std::string& name, const std::string& y) {
    return "<link name=\"" + name + "\"><collision><origin xyz=\"0.2 " + y + " 0\"/><geometry><box size=\"0.1 0.05 0.05\"/></geometry></collision></link>"
           "<joint name=\"j_" + name + "\" type=\"revolute\"><parent link=\"palm\"/><child link=\"" + name + "\"/><axis xyz=\"0 0 1\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  const std::string palm = "<?xml version=\"1.0\"?><robot name=\"hand\"><link name=\"palm\"><collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision></link>";
  dir.write("touching.urdf", palm + finger("tip_a", "0") + finger("tip_b", "0.04") + "</robot>");
  dir.write("third.urdf", palm + finger("tip_a", "0") + "<link name=\"spacer\"/><joint name=\"s\" type=\"fixed\"><parent link=\"palm\"/><child link=\"spacer\"/></joint>" +
                              finger("tip_c", "0.04") + "</robot>");
  Scene touching(read_problem(dir.write("a.xml", planar_problem("touching.urdf", 0, 0, {}))));
  EXPECT_TRUE(touching.check(std::vector<double>(touching.num_controls(), 0.5).data()).free);
  Scene third(read_problem(dir.write("b.xml", planar_problem("third.urdf", 0, 0, {}))));
  EXPECT_EQ(third.check(std::vector<double>(third.num_controls(), 0.5).data()).describe(), "hand/tip_a collides with hand/tip_c");
}

// FCL's GJK distance of two boxes can be far too large (a 0.1 m box 7.5 cm from a wall measured at
// 31 cm): these motions, which graze a wall's corner, were certified through it.
TEST(Collision, MotionsGrazingACornerAreNotCertifiedThroughIt) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("wall.urdf", body_urdf("wall", "<box size=\"0.1 3 0.5\"/>"));
  Scene scene(read_problem(dir.write("maze.xml", planar_problem("robot.urdf", 0, 4, {{"wall.urdf", "w1", 1.3, 1.5, 0}, {"wall.urdf", "w2", 2.6, 2.5, 0}}))));
  const double resolution = scene.extent() / 1650;
  // The box at (2.4699, 0.8814), the wall's corner at (2.55, 1.0): 0.0749 apart (GJK said 0.309).
  const double near_corner[2] = {2.4699 / 4, 0.8814 / 4};
  EXPECT_NEAR(scene.clearance(near_corner, 1), std::hypot(2.55 - 2.5199, 1.0 - 0.9314), 1e-3);
  for (const auto& [from, to] : {std::pair<std::array<double, 2>, std::array<double, 2>>{{0.49543, 0.183124}, {0.728164, 0.254107}},
                                 {{0.936444, 0.187786}, {0.547701, 0.249873}}}) {
    ASSERT_TRUE(scene.check(from.data()).free);
    bool free_all_along = true;
    for (int s = 0; s <= 1000; ++s) {
      const double at[2] = {from[0] + (to[0] - from[0]) * s / 1000, from[1] + (to[1] - from[1]) * s / 1000};
      free_all_along = free_all_along && scene.check(at).free;
    }
    ASSERT_FALSE(free_all_along) << "the fixture grazes the wall";
    EXPECT_GE(first_collision_on_segment(scene, from.data(), to.data(), resolution, false), 0);
  }
}

TEST(Geometry, DemoRobotVisualMeshesLoadThroughAssimp) {
  const RobotModel tiago = load_robot_model(demo_file("models/tiago.urdf"), 1, {});
  ASSERT_EQ(tiago.links.size(), 18u);
  int meshes = 0;
  for (const Link& link : tiago.links)
    for (const Shape& visual : link.visuals)
      if (visual.kind == Shape::Kind::Mesh) {
        ++meshes;
        EXPECT_GE(load_mesh(visual.mesh).triangles.size(), 12u) << visual.mesh;
      }
  EXPECT_EQ(meshes, 2);  // base.stl and head.dae
  for (const Link& link : tiago.links)
    for (const Shape& shape : link.shapes) EXPECT_NE(shape.kind, Shape::Kind::Mesh) << "collision geometry stays primitive";
}

// A COLLADA table written Z_UP in inches (<unit meter="0.0254">), its URDF scale 0.0254: Kautham takes
// the vertices as written, times the URDF scale only: x, y in [-0.508, 0.508], top at 35.433 in =
// 0.9 m. (Through assimp's root transform it would stand on its side and 39 times smaller.)
TEST(Geometry, ColladaVerticesAreTakenAsWrittenWithoutUnitOrUpAxis) {
  TempDir dir;
  const double lo[3] = {-20, -20, 0}, hi[3] = {20, 20, 35.433};
  std::string points;
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 3; ++a) points += std::to_string((k >> a) & 1 ? hi[a] : lo[a]) + " ";
  const std::string faces = "0 1 3 0 3 2 4 6 7 4 7 5 0 4 5 0 5 1 2 3 7 2 7 6 0 2 6 0 6 4 1 5 7 1 7 3";
  dir.write("meshes/table.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="inch" meter="0.0254"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="t"><mesh>
    <source id="t-p"><float_array id="t-a" count="24">)" + points + R"(</float_array>
      <technique_common><accessor source="#t-a" count="8" stride="3"><param name="X" type="float"/><param name="Y" type="float"/>
      <param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="t-v"><input semantic="POSITION" source="#t-p"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#t-v" offset="0"/><p>)" + faces + R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#t"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)");
  dir.write("table.urdf", body_urdf("table", "<mesh filename=\"meshes/table.dae\" scale=\"0.0254 0.0254 0.0254\"/>"));
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  // The robot cube (half-size 0.05) at z = 0 over x, y in [-2, 2]; the table's top 1 cm below it.
  Scene scene(read_problem(dir.write("p.xml", planar_problem("robot.urdf", -2, 2, {{"table.urdf", "table", 1, 0, -0.96}}))));
  const int table = scene.obstacle_index("table");
  EXPECT_TRUE(check_at(scene, 1.0).free);
  scene.set_obstacle_pose(table, Eigen::Isometry3d(Eigen::Translation3d(1, 0, -0.94)));  // the top 1 cm into it
  EXPECT_FALSE(check_at(scene, 1.0).free);
  EXPECT_FALSE(check_at(scene, 1.0 - 0.5).free) << "x from 0.492 to 1.508";
  EXPECT_TRUE(check_at(scene, 1.0 - 0.57).free);
  EXPECT_FALSE(check_at(scene, 1.0 + 0.55).free);
  EXPECT_TRUE(check_at(scene, 1.0 + 0.57).free);
}

// What a viewer is given for a mesh: an STL of the triangles the core checks, read back the same
// (to float precision) by the STL loader; an Open Inventor cube, which RViz cannot read, included.
TEST(Geometry, StlCopyHoldsTheTrianglesAsChecked) {
  TempDir dir;
  const std::string cube = dir.write("cube.iv", "#Inventor V2.1 ascii\nSeparator { Translation { translation 1 2 3 } Cube { width 0.2 height 0.4 depth 0.6 } }\n");
  const std::string stl = std::filesystem::path(cube).replace_filename("copy.stl").string();
  const TriangleMesh checked = load_mesh(cube);
  write_stl(checked, stl);
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(stl).parent_path()))
    EXPECT_EQ(entry.path().string().find(".part"), std::string::npos) << entry.path();
  const TriangleMesh copy = load_mesh(stl);
  ASSERT_EQ(copy.triangles.size(), checked.triangles.size());
  for (size_t t = 0; t < checked.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((copy.vertices[copy.triangles[t][k]] - checked.vertices[checked.triangles[t][k]]).norm(), 1e-6) << t;
  fcl::Vector3d lo = copy.vertices[0], hi = lo;
  for (const fcl::Vector3d& v : copy.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_LT((lo - fcl::Vector3d(0.9, 1.8, 2.7)).norm(), 1e-6);
  EXPECT_LT((hi - fcl::Vector3d(1.1, 2.2, 3.3)).norm(), 1e-6);
  EXPECT_THROW(write_stl(checked, std::filesystem::path(cube).replace_filename("no/such/copy.stl").string()), Error);
}

// The motion check advances by distances, never by a fixed step: a thin mesh robot does not slip
// through a thin wall between two checked states.
TEST(Collision, ThinMeshRobotDoesNotJumpAThinWall) {
  TempDir dir;
  std::string plate = kCubeStl;
  // The STL cube flattened to a plate 1 mm thick across x.
  for (const char* from : {"vertex -0.1 ", "vertex 0.1 "}) {
    const std::string to = std::string(from) == "vertex -0.1 " ? "vertex -0.0005 " : "vertex 0.0005 ";
    for (size_t at = plate.find(from); at != std::string::npos; at = plate.find(from, at + to.size())) plate.replace(at, std::strlen(from), to);
  }
  dir.write("plate.stl", plate);
  dir.write("plate.urdf", body_urdf("plate", "<mesh filename=\"plate.stl\"/>"));
  dir.write("wall.urdf", body_urdf("wall", "<box size=\"0.001 3 3\"/>"));
  Scene scene(read_problem(dir.write("p.xml", planar_problem("plate.urdf", -2, 2, {{"wall.urdf", "wall", 0.0003, 0, 0}}))));
  const double resolution = scene.extent() / 1650;
  ASSERT_GT(resolution, 0.003) << "coarser than plate and wall together";
  for (double start : {-0.5, -0.5013, -0.5027}) {
    const double from[2] = {control_for_x(start), 0.5}, to[2] = {control_for_x(-start), 0.5};
    ASSERT_TRUE(scene.check(from).free && scene.check(to).free);
    EXPECT_GE(first_collision_on_segment(scene, from, to, resolution, false), 0) << "from x " << start;
  }
}

// The motion check against a dense exact re-check, on random motions of up to 0.15 in control space
// from free states: every motion it certifies is free at 2,000 states along it, and what it gives
// as the free part of a refused motion (what RRT keeps of it) is free at 400 states. Also: refused
// or certified alike whether or not the free part is asked for.
TEST(Collision, MotionCheckAgreesWithADenseRecheck) {
  for (const std::string& problem : {demo_file("tiago_kitchen_arm_A.xml"), std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/freeflyer/lshape_through_hole.xml"}) {
    Scene scene(read_problem(problem));
    const double resolution = MotionPlanner(scene).resolution();
    const int n = scene.num_controls();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> a(n), b(n), c(n);
    auto free_along = [&](double until, int states) {
      for (int s = 0; s <= states; ++s) {
        for (int i = 0; i < n; ++i) c[i] = a[i] + (b[i] - a[i]) * until * s / states;
        if (!scene.check(c.data()).free) return false;
      }
      return true;
    };
    int certified = 0, refused = 0;
    while (certified + refused < 300) {
      for (double& x : a) x = u(rng);
      if (!scene.check(a.data()).free) continue;
      for (int i = 0; i < n; ++i) b[i] = std::clamp(a[i] + (u(rng) - 0.5) * 0.3, 0.0, 1.0);
      const double whole = first_collision_on_segment(scene, a.data(), b.data(), resolution, false);
      const double free_part = first_collision_on_segment(scene, a.data(), b.data(), resolution, true);
      ASSERT_EQ(whole < 0, free_part < 0) << problem;
      if (whole < 0) {
        ++certified;
        EXPECT_TRUE(free_along(1, 2000)) << problem << ": a certified motion collides";
      } else {
        ++refused;
        EXPECT_TRUE(free_along(free_part, 400)) << problem << ": the free part (to " << free_part << ") of a refused motion collides";
      }
    }
    EXPECT_GT(certified, 30) << problem;
    EXPECT_GT(refused, 30) << problem;
  }
}

// The motion bound holds every point of a link, and of any part of a motion: points as far from
// the link's frame as its radius, between random states of random motions of the TIAGo's base (x,
// y, yaw) and of its arm, never move farther than the part's fraction of their link's bound, in
// all and along each world axis. A level translation of the base moves each point by exactly its
// length: the bound is that length, not the sum of its x and y.
TEST(MotionBound, HoldsEveryPointOfEveryPartOfAMotionAndIsExactForATranslation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const char* problem : {"tiago_kitchen_base.xml", "tiago_kitchen_arm_A.xml"}) {
    Scene scene(read_problem(demo_file(problem)));
    const int n = scene.num_controls();
    const std::vector<double> radius = scene.world().link_radii(0);
    std::vector<std::vector<Displacement>> moves;
    std::vector<double> from(n), to(n), a(n), b(n);
    for (int trial = 0; trial < 200; ++trial) {
      for (int i = 0; i < n; ++i) { from[i] = unit(rng); to[i] = unit(rng); }
      scene.link_displacements(from.data(), to.data(), moves);
      double t0 = unit(rng), t1 = unit(rng);
      if (t0 > t1) std::swap(t0, t1);
      for (int i = 0; i < n; ++i) { a[i] = from[i] + (to[i] - from[i]) * t0; b[i] = from[i] + (to[i] - from[i]) * t1; }
      for (int link = 0; link < static_cast<int>(radius.size()); ++link) {
        const Eigen::Isometry3d pa = link_pose(scene, 0, link, a.data()), pb = link_pose(scene, 0, link, b.data());
        const Displacement& bound = moves[0][link];
        for (int k = 0; k < 20; ++k) {
          const Eigen::Vector3d point = radius[link] * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
          const Eigen::Vector3d moved = pb * point - pa * point;
          ASSERT_LE(moved.norm(), (t1 - t0) * bound.length + 1e-9) << problem << ", link " << link;
          for (int e = 0; e < 3; ++e) ASSERT_LE(std::abs(moved[e]), (t1 - t0) * bound.along_axes[e] + 1e-9) << problem << ", link " << link << ", axis " << e;
        }
      }
    }
  }
  Scene scene(read_problem(demo_file("tiago_kitchen_base.xml")));
  const std::vector<double> from = {0.2, 0.3, 0.4}, to = {0.5, 0.7, 0.4};
  std::vector<std::vector<Displacement>> moves;
  scene.link_displacements(from.data(), to.data(), moves);
  const double travelled = (link_pose(scene, 0, 0, to.data()).translation() - link_pose(scene, 0, 0, from.data()).translation()).norm();
  EXPECT_NEAR(moves[0][0].length, travelled, 1e-9);
}
