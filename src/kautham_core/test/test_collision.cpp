#include <gtest/gtest.h>

#include "fixtures.h"
#include "geometry.h"
#include "robot_model.h"
#include "problem.h"
#include "scene.h"
#include "session.h"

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
