#include <gtest/gtest.h>

#include <cstdlib>

#include "error.h"
#include "fixtures.h"
#include "planner.h"
#include "problem.h"
#include "pose.h"
#include "scene.h"

using namespace kautham;
using namespace kautham::test;

namespace {

const char* kTorsoRobot = R"(<?xml version="1.0"?>
<robot name="tiago">
  <link name="base_link"><visual><geometry><cylinder radius="0.2" length="0.3"/></geometry></visual>
    <collision><geometry><cylinder radius="0.2" length="0.3"/></geometry></collision></link>
  <link name="torso_lift_link"/>
  <link name="arm_link"/>
  <joint name="torso_lift_joint" type="prismatic"><parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="0" upper="0.35" effort="1" velocity="1"/></joint>
  <joint name="arm_joint" type="revolute"><parent link="torso_lift_link"/><child link="arm_link"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_velocity="1"/></joint>
</robot>)";

}  // namespace

// The checked numbers of the notes: offsets X 0.603, Y 0.602, X3 0.740 on [-3, 3], torso 0.759
// (with X1 = X2 = 0 written out: Kautham's default 0.5 would tilt the base).
TEST(Controls, MappingReproducesTheCheckedNumbers) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("base.cntr", R"(<ControlSet><Offset><DOF name="tiago/X" value="0.603"/><DOF name="tiago/Y" value="0.602"/>
    <DOF name="tiago/X1" value="0"/><DOF name="tiago/X2" value="0"/><DOF name="tiago/X3" value="0.740"/><DOF name="tiago/torso_lift_link" value="0.759"/></Offset>
    <Control name="arm" eigValue="1"><DOF name="tiago/arm_link" value="1"/></Control></ControlSet>)");
  const std::string problem = dir.write("p.xml", planar_problem("tiago.urdf", -3, 3, {}, "<Controls robot=\"base.cntr\"/>"));
  Scene scene(read_problem(problem));
  ASSERT_EQ(scene.num_controls(), 1);
  const double c = 0.75;
  std::vector<RobotState> states;
  scene.states_from_controls(&c, states);
  const std::vector<double> row = scene.row(states);
  ASSERT_EQ(row.size(), 7u + 2u);
  EXPECT_NEAR(row[0], 0.618, 1e-3);
  EXPECT_NEAR(row[1], 0.612, 1e-3);
  EXPECT_NEAR(row[3], 0.0, 1e-3);
  EXPECT_NEAR(row[4], 0.0, 1e-3);
  EXPECT_NEAR(row[5], 0.729, 1e-3);
  EXPECT_NEAR(row[6], -0.685, 1e-3);
  EXPECT_NEAR(row[7], 0.2657, 1e-4);
  EXPECT_NEAR(row[8], -1 + 0.75 * 2, 1e-9);  // the soft limits [-1, 1] replace [-3, 3]
  EXPECT_EQ(scene.row_names()[7], "tiago/torso_lift_link");
}

TEST(Controls, CoupledControlsAndTheLeastSquaresInverse) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("c.cntr", R"(<ControlSet>
    <Control name="both" eigValue="0.5"><DOF name="tiago/torso_lift_link" value="1"/><DOF name="tiago/arm_link" value="1"/></Control>
  </ControlSet>)");
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {}, "<Controls robot=\"c.cntr\"/>"))));
  const double c = 0.9;
  std::vector<RobotState> states;
  scene.states_from_controls(&c, states);
  // p = 0.5 + 0.5 * (0.9 - 0.5) = 0.7 for both DOFs.
  EXPECT_NEAR(states[0].joints[0], 0.7 * 0.35, 1e-9);
  EXPECT_NEAR(states[0].joints[1], -1 + 0.7 * 2, 1e-9);
  const Eigen::VectorXd back = scene.controls().controls_for(scene.parametrisation().parameters(states));
  EXPECT_NEAR(back[0], 0.9, 1e-9);
  // Clamping: p never leaves [0, 1].
  const double high = 1.0;
  scene.states_from_controls(&high, states);
  EXPECT_LE(states[0].joints[0], 0.35 + 1e-12);
}

TEST(Controls, DefaultControlsOnePerMovingDof) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {}))));
  // X, Y (Z is fixed), torso and arm joints.
  EXPECT_EQ(scene.controls().names(), (std::vector<std::string>{"tiago/X", "tiago/Y", "tiago/torso_lift_link", "tiago/arm_link"}));
}

TEST(Controls, SwitchingTheControlFileKeepsTheProblem) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  const std::string arm = dir.write("arm.cntr", R"(<ControlSet><Control name="arm"><DOF name="tiago/arm_link" value="1"/></Control></ControlSet>)");
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {}))));
  EXPECT_EQ(scene.num_controls(), 4);
  scene.set_controls(scene.parametrisation().read_controls(arm));
  EXPECT_EQ(scene.num_controls(), 1);
  const std::string bad = dir.write("bad.cntr", R"(<ControlSet><Control name="x"><DOF name="tiago/elbow" value="1"/></Control></ControlSet>)");
  EXPECT_NE(error_of([&] { scene.set_controls(scene.parametrisation().read_controls(bad)); }).find("line 1, <DOF>: unknown DOF 'tiago/elbow'"), std::string::npos);
  EXPECT_EQ(scene.num_controls(), 1);  // unchanged after the failure
}

TEST(ProblemErrors, EveryBadInputIsNamed) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("box.urdf", body_urdf("box", "<box size=\"1 1 1\"/>"));
  auto problem_error = [&](const std::string& xml) {
    const std::string p = dir.write("bad.xml", xml);
    return error_of([&] { Scene scene(read_problem(p)); });
  };
  EXPECT_NE(error_of([&] { read_problem(dir.path("none.xml")); }).find("none.xml: cannot open problem file"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robot robot=\"tiago.urdf\">\n</Problem>").find("bad.xml: line 1: malformed XML: XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robots/></Problem>").find("line 1, <Robots>: unknown element"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robot robot=\"robot.iv\"/></Problem>").find("must be URDF files"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robot robot=\"missing.urdf\"/></Problem>").find("file 'missing.urdf' not found (searched"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robot robot=\"tiago.urdf\"><Limits name=\"W\" min=\"0\" max=\"1\"/></Robot></Problem>")
                .find("<Limits>: name must be X, Y or Z"), std::string::npos);
  EXPECT_NE(problem_error("<Problem><Robot robot=\"tiago.urdf\"><Home X=\"one\"/></Robot></Problem>").find("expected numbers, found 'one'"),
            std::string::npos);
  EXPECT_NE(problem_error(planar_problem("tiago.urdf", -1, 1, {}, "<Planner><Parameters><Name>omplRRTConnect</Name></Parameters>"
                                         "<Queries><Query><Init>0.5 0.5</Init><Goal>0.5 0.5</Goal></Query></Queries></Planner>"))
                .find("Init and Goal need 4 controls"), std::string::npos);
  dir.write("mesh.urdf", body_urdf("m", "<mesh filename=\"package://pkg/meshes/gone.stl\"/>"));
  EXPECT_NE(problem_error(planar_problem("tiago.urdf", -1, 1, {{"mesh.urdf", "m", 0, 0, 0}})).find("file 'package://pkg/meshes/gone.stl' not found"),
            std::string::npos);
  dir.write("broken.urdf", "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>");
  EXPECT_NE(problem_error(planar_problem("broken.urdf", -1, 1, {})).find("broken.urdf: invalid URDF"), std::string::npos);
}

// Kautham keeps one of two obstacles of the same name; every one stays here, the later ones renamed.
// A robot description's meshes by package:// URIs, the package in a catkin workspace on
// ROS_PACKAGE_PATH (not beside the problem): found there, and named when it is not.
TEST(ProblemFiles, PackageUrisAreFoundOnTheRosPackagePath) {
  TempDir dir;
  dir.write("ws/src/my_robot/package.xml", "<package format=\"2\"><name>my_robot</name></package>");
  const std::string mesh = dir.write("ws/src/my_robot/meshes/plate.stl",
      "solid p\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 0.1 0 0 vertex 0 0.1 0 endloop endfacet\nendsolid p\n");
  dir.write("problem/plate.urdf", body_urdf("plate", "<mesh filename=\"package://my_robot/meshes/plate.stl\"/>"));
  const std::string problem = dir.write("problem/p.xml", planar_problem("plate.urdf", -1, 1, {}));
  const char* before = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = before ? before : "";
  ::setenv("ROS_PACKAGE_PATH", dir.path("elsewhere").c_str(), 1);
  EXPECT_NE(error_of([&] { Scene scene(read_problem(problem)); }).find("and the packages on ROS_PACKAGE_PATH"), std::string::npos);
  ::setenv("ROS_PACKAGE_PATH", (dir.path("elsewhere") + ":" + dir.path("ws")).c_str(), 1);
  const ProblemSpec spec = read_problem(problem);
  Scene scene(spec);
  EXPECT_EQ(fs::weakly_canonical(scene.robot(0).links[0].shapes.at(0).mesh), fs::weakly_canonical(mesh));
  if (before) ::setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
  else ::unsetenv("ROS_PACKAGE_PATH");
}

TEST(ProblemFiles, ObstaclesOfOneNameAreKeptAndRenamed) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("box.urdf", body_urdf("box", "<box size=\"0.2 0.2 0.2\"/>"));
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {{"box.urdf", "b", 3, 3, 0}, {"box.urdf", "b", 5, 5, 0}}))));
  ASSERT_EQ(scene.num_obstacles(), 2);
  EXPECT_EQ(scene.obstacle_name(1), "b_2");
  EXPECT_NEAR(scene.obstacle_pose(1).translation().x(), 5, 1e-12);
  ASSERT_EQ(scene.spec().warnings.size(), 1u);
  EXPECT_NE(scene.spec().warnings[0].find("line 1: a second obstacle named 'b' is named 'b_2'"), std::string::npos) << scene.spec().warnings[0];
}

TEST(ProblemErrors, PlannerNamesAndParameters) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {}))));
  MotionPlanner planner(scene);
  const std::string unknown = error_of([&] { planner.set_planner("omplFoo"); });
  EXPECT_NE(unknown.find("unknown planner 'omplFoo' (known: omplBKPIECE, omplBiTRRT, omplDefault, omplEST"), std::string::npos) << unknown;
  EXPECT_NE(error_of([&] { planner.set_planner("omplFOSRRT"); }).find("one of Kautham's research variants"), std::string::npos);
  EXPECT_NE(error_of([&] { planner.set_planner("omplTRRTConnect"); }).find("supported: omplBKPIECE"), std::string::npos);
  planner.take_warnings();
  planner.set_planner("omplRRTStarPMD");
  EXPECT_EQ(planner.take_warnings(), std::vector<std::string>{"omplRRTStarPMD runs as omplRRTStar: its sampling along principal motion "
                                                              "directions (coupled controls) is not available"});
  planner.set_planner("omplRRTConnect");
  EXPECT_NE(error_of([&] { planner.set_parameter("Range", "-1"); }).find("'Range' of omplRRTConnect must be in [0, 10000], got -1"), std::string::npos);
  EXPECT_NE(error_of([&] { planner.set_parameter("Step Size", "3"); }).find("'Step Size' is not one of omplRRTConnect's (_Max Planning Time"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { planner.set_parameter("Step Size", "3", false); }), "");  // from a problem file: a warning
  EXPECT_EQ(planner.take_warnings().size(), 1u);
  planner.set_planner("omplRRT");
  EXPECT_NE(error_of([&] { planner.set_parameter("Goal Bias", "7"); }).find("'Goal Bias' of omplRRT must be in [0, 1]"), std::string::npos);
  planner.set_planner("omplPRM");
  EXPECT_EQ(error_of([&] { planner.set_parameter("MaxNearestNeighbors", "12"); }), "");
  EXPECT_EQ(error_of([&] { planner.set_parameter("Sampler", "3"); }), "");
  EXPECT_EQ(error_of([&] { planner.set_parameter("Sampler", "1"); }), "");
  EXPECT_EQ(error_of([&] { planner.set_parameter("BounceSteps", "5"); }), "");
  EXPECT_EQ(planner.take_warnings().size(), 2u);  // Halton, BounceSteps
  EXPECT_NE(error_of([&] { planner.set_parameter("Sampler", "4"); }).find("must be 0 (random)"), std::string::npos);
  EXPECT_TRUE(planner.solve({0.5, 0.5, 0.5, 0.5}, {0.6, 0.5, 0.5, 0.5}).solved) << "PRM with the gaussian sampler plans";
  EXPECT_NE(error_of([&] { planner.set_parameter("_Max Planning Time", "soon"); }).find("expected a number, got 'soon'"), std::string::npos);
  EXPECT_NE(error_of([&] { planner.set_parameter("_Simplify Solution", "3"); }).find("must be 0, 1 or 2"), std::string::npos);
  EXPECT_EQ(error_of([&] { planner.set_parameter("_Speed Factor", "whatever"); }), "");  // GUI-only: ignored
  for (const std::string& name : MotionPlanner::known_planners()) EXPECT_EQ(error_of([&] { planner.set_planner(name); }), "") << name;
  // Bad queries come back as messages.
  EXPECT_EQ(planner.solve({0.5}, {0.5, 0.5, 0.5, 0.5}).message, "init has 1 controls, the control set has 4");
  EXPECT_NE(planner.solve({0.5, 0.5, 0.5, 2}, {0.5, 0.5, 0.5, 0.5}).message.find("init control 3 (tiago/arm_link) is 2.000000, outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(planner.solve({0.5, 0.5, 0.5, std::nan("")}, {0.5, 0.5, 0.5, 0.5}).message.find("outside [0, 1]"), std::string::npos);
}

// Offsets default to 0.5 for every DOF, X1 X2 X3 included; the base moves only when the control
// set names one of its DOFs.
TEST(Controls, OffsetsDefaultToOneHalfAndTheBaseMovesOnlyWhenNamed) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("yaw.cntr", R"(<ControlSet><Control name="yaw"><DOF name="tiago/X3" value="1"/></Control></ControlSet>)");
  dir.write("upright.cntr", R"(<ControlSet><Offset><DOF name="tiago/X1" value="0"/><DOF name="tiago/X2" value="0"/></Offset>
    <Control name="yaw"><DOF name="tiago/X3" value="1"/></Control></ControlSet>)");
  dir.write("arm.cntr", R"(<ControlSet><Control name="arm"><DOF name="tiago/arm_link" value="1"/></Control></ControlSet>)");
  // Limits X, Y [-1, 1] and Z [0, 0], Home at the origin.
  Scene scene(read_problem(dir.write("p.xml", planar_problem("tiago.urdf", -1, 1, {}, "<Controls robot=\"yaw.cntr\"/>"))));
  const double quarter = 0.25;
  std::vector<RobotState> states;
  // X1 = X2 = 0.5, X3 = 0.5 + (0.25 - 0.5) = 0.25: q = (sqrt(.5) sin(pi), sqrt(.5) cos(pi), sqrt(.5) sin(pi/4),
  // sqrt(.5) cos(pi/4)) = (0, -0.7071, 0.5, 0.5); X, Y at p = 0.5: the middle of [-1, 1].
  scene.states_from_controls(&quarter, states);
  EXPECT_TRUE(states[0].orientation.coeffs().isApprox(Eigen::Vector4d(0, -std::sqrt(0.5), 0.5, 0.5), 1e-9)) << states[0].orientation.coeffs().transpose();
  EXPECT_TRUE(states[0].root.translation().isZero(1e-12));
  scene.set_controls(scene.parametrisation().read_controls(dir.path("upright.cntr")));
  scene.states_from_controls(&quarter, states);  // X1 = 0: a pure yaw of 2 pi 0.25
  EXPECT_NEAR(states[0].orientation.z(), std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(states[0].orientation.w(), std::cos(M_PI / 4), 1e-9);
  scene.set_controls(scene.parametrisation().read_controls(dir.path("arm.cntr")));
  scene.set_robot_home(0, Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.2, 0.1)));
  scene.states_from_controls(&quarter, states);  // no base DOF named: the base at Home
  EXPECT_TRUE(states[0].root.isApprox(Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.2, 0.1))));
  EXPECT_NEAR(states[0].orientation.w(), 1.0, 1e-12);
}

// Kautham's own warehouse task file: TIAGo with Limits X [0, 5.8], Y [0, 11.6], Z [0.0985, 0.0986],
// Home (5, 3, 0.0985), controls for X, Y, X3 and offsets X1 = X2 = 0. Controls (0.722, 0.555, 0.75):
// x = 0 + 0.722 * 5.8 = 4.1876, y = 0.555 * 11.6 = 6.438, z = 0.0985 + 0.5 * 0.0001 = 0.09855
// (the world-frame Limits; Home's translation does not shift them).
TEST(Controls, LimitsAreWorldFrameBounds) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  dir.write("mobile.cntr", R"(<ControlSet><Offset><DOF name="tiago/X1" value="0"/><DOF name="tiago/X2" value="0"/></Offset>
    <Control name="x"><DOF name="tiago/X" value="1"/></Control><Control name="y"><DOF name="tiago/Y" value="1"/></Control>
    <Control name="yaw"><DOF name="tiago/X3" value="1"/></Control></ControlSet>)");
  Scene scene(read_problem(dir.write("p.xml", R"(<Problem name="warehouse"><Robot robot="tiago.urdf">
    <Limits name="X" min="0" max="5.8"/><Limits name="Y" min="0" max="11.6"/><Limits name="Z" min="0.0985" max="0.0986"/>
    <Home X="5" Y="3" Z="0.0985" WX="0" WY="0" WZ="1" TH="0"/></Robot><Controls robot="mobile.cntr"/></Problem>)")));
  const std::vector<RobotState> states = scene.states_at({0.722, 0.555, 0.75});
  EXPECT_NEAR(states[0].root.translation().x(), 4.1876, 1e-9);
  EXPECT_NEAR(states[0].root.translation().y(), 6.438, 1e-9);
  EXPECT_NEAR(states[0].root.translation().z(), 0.09855, 1e-9);
  // The inverse gives the controls back.
  const std::vector<double> back = scene.parametrisation().controls_for(states);
  EXPECT_NEAR(back[0], 0.722, 1e-9);
  EXPECT_NEAR(back[1], 0.555, 1e-9);
  // Home turned a quarter about z: the corners move into the Home frame, Pmin_H = R^-1 (0 - 5, 0 - 3)
  // = (-3, 5), Pmax_H = R^-1 (5.8 - 5, 11.6 - 3) = (8.6, -0.8); at p = (0, 1), t_H = (-3, -0.8) and the
  // world position Home * t_H = (5 + 0.8, 3 - 3) = (5.8, 0): still a corner of the world-frame box.
  scene.set_robot_home(0, pose_from_axis_angle(5, 3, 0.0985, 0, 0, 1, M_PI / 2));
  const std::vector<RobotState> turned = scene.states_at({0.0, 1.0, 0.5});
  EXPECT_NEAR(turned[0].root.translation().x(), 5.8, 1e-9);
  EXPECT_NEAR(turned[0].root.translation().y(), 0.0, 1e-9);
}

// A Home with a zero axis and TH != 0 (Kautham's UR5 demos): the identity, with a warning.
TEST(ProblemFiles, HomeWithAZeroAxisIsTheIdentity) {
  TempDir dir;
  dir.write("tiago.urdf", kTorsoRobot);
  const ProblemSpec spec = read_problem(dir.write("p.xml", R"(<Problem name="ur"><Robot robot="tiago.urdf">
    <Home X="0.5" Y="0" Z="0" WX="0" WY="0" WZ="0" TH="1"/></Robot></Problem>)"));
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_NE(spec.warnings[0].find("line 2, <Home>: rotation axis (WX, WY, WZ) is zero"), std::string::npos) << spec.warnings[0];
  Scene scene(spec);
  EXPECT_TRUE(scene.robot_home(0).isApprox(Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0))));
}

// Issue 25, item 6: a xacro file (by its name or its macros) is refused with what to run.
TEST(ProblemFiles, AXacroFileSaysToRunXacroFirst) {
  TempDir dir;
  const std::string by_name = dir.write("tiago.urdf.xacro", kTorsoRobot);
  const std::string by_macros =
      dir.write("macros.urdf", R"(<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="l" value="1"/><link name="a"/></robot>)");
  for (const std::string& file : {by_name, by_macros}) {
    try {
      load_robot_model(file, 1, {});
      ADD_FAILURE() << file << " was read";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(file + ": ", 0), 0u) << what;
      EXPECT_NE(what.find("expand it first (rosrun xacro xacro "), std::string::npos) << what;
    }
  }
}
