// Robot descriptions as ROS stacks ship them: mimic joints (a two-finger gripper whose second
// finger follows the first, as a Franka Panda's does) moved with their leaders in states, paths,
// rows and collision checks; links without a visual, or whose visual mesh is missing, drawn with
// their collision geometry, with a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fixtures.h"
#include "motion_validator.h"
#include "path_check.h"
#include "pose.h"
#include "problem.h"
#include "robot_model.h"
#include "scene.h"
#include "session.h"

using namespace kautham;
using namespace kautham::test;

namespace {

// The arm of test/data/kautham/real: right_finger_joint mimics left_finger_joint (multiplier 1),
// both on [0, 0.045] m; its gripper control is the last of 7.
constexpr int kGripper = 6;
constexpr double kFingerTravel = 0.045;

size_t row_index(const Scene& scene, const std::string& name) {
  const std::vector<std::string>& names = scene.row_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return it - names.begin();
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

std::string joined(const std::vector<std::string>& warnings) {
  std::string all;
  for (const std::string& w : warnings) all += w + "\n";
  return all;
}

// A gripper of boxes: a palm, finger_a (prismatic on [0, 0.04]), finger_b mimicking it, and a
// thumb mimicking finger_b (a chain) at 2 x - 0.01 on [0, 0.05], beyond its limits at both ends.
// `b_mimic` replaces finger_b's <mimic> element.
std::string gripper_urdf(const std::string& b_mimic = "<mimic joint=\"finger_a_joint\"/>") {
  auto link = [](const std::string& name, const std::string& size) {
    const std::string g = "<geometry><box size=\"" + size + "\"/></geometry>";
    return "<link name=\"" + name + "\"><visual>" + g + "</visual><collision>" + g + "</collision></link>";
  };
  auto finger = [](const std::string& name, const std::string& y, const std::string& axis, const std::string& upper, const std::string& mimic) {
    return "<joint name=\"" + name + "_joint\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"" + name + "\"/><origin xyz=\"0 " + y +
           " 0.06\"/><axis xyz=\"" + axis + "\"/><limit lower=\"0\" upper=\"" + upper + "\" effort=\"20\" velocity=\"0.2\"/>" + mimic + "</joint>";
  };
  return "<?xml version=\"1.0\"?><robot name=\"gripper\">" + link("palm", "0.04 0.12 0.05") + link("finger_a", "0.02 0.01 0.06") +
         link("finger_b", "0.02 0.01 0.06") + link("thumb", "0.02 0.02 0.03") + finger("finger_a", "0.01", "0 1 0", "0.04", "") +
         finger("finger_b", "-0.01", "0 -1 0", "0.04", b_mimic) +
         finger("thumb", "0", "1 0 0", "0.05", "<mimic joint=\"finger_b_joint\" multiplier=\"2\" offset=\"-0.01\"/>") + "</robot>";
}

// A problem with the gripper standing at the origin (its base does not move) and a control file.
std::string gripper_problem(const TempDir& dir, const std::string& controls = "") {
  dir.write("gripper.urdf", gripper_urdf());
  std::string extra;
  if (!controls.empty()) extra = "<Controls robot=\"" + dir.write("gripper.cntr", controls) + "\"/>";
  return dir.write("problem.xml", planar_problem(dir.path("gripper.urdf"), 0, 0, {}, extra));
}

std::string gripper_controls(const std::string& dofs) {
  return "<?xml version=\"1.0\"?><ControlSet><Control name=\"grip\" eigValue=\"1\">" + dofs + "</Control></ControlSet>";
}

}  // namespace

// The arm's gripper control names the left finger only (arm_mimic.cntr): the right finger moves
// with it, in every state of a planned path, its rows (GetPath) and the links' forward kinematics,
// and the path is re-checked with it. A row that gives the follower another value gets the mimic's.
TEST(MimicJoints, TheFollowerFingerMovesWithItsLeaderAlongAPlannedPath) {
  Session session;
  session.open(real_file("arm_grasp.xml"), {});
  EXPECT_FALSE(has_warning(session.take_warnings(), "mimic")) << "arm.cntr drives both fingers as the mimic does";
  const std::vector<double> init = session.scene().robot_query()->init;
  std::vector<double> goal = init;
  goal[kGripper] = 0.3;  // closing the gripper
  goal[0] += 0.05;
  session.use_controls(session.robot_controls_file("controls/arm_mimic.cntr"), &init, &goal);
  EXPECT_EQ(session.take_warnings(), std::vector<std::string>{}) << "the file drives the leader only: nothing contradicts the mimic";
  const Scene& scene = session.scene();
  const std::vector<std::vector<double>> rows = session.path_rows();
  ASSERT_GE(rows.size(), 2u);
  const size_t left = row_index(scene, "arm/left_finger"), right = row_index(scene, "arm/right_finger");
  const int left_link = scene.robot(0).link_index("left_finger"), right_link = scene.robot(0).link_index("right_finger");
  for (const std::vector<double>& row : rows) {
    ASSERT_NEAR(row[right], row[left], 1e-12);
    // Each finger's inner face is 0.01 + q from the palm's middle: their frames 2 (0.01 + q) apart.
    const double apart = (session.link_pose(0, left_link, row).translation() - session.link_pose(0, right_link, row).translation()).norm();
    ASSERT_NEAR(apart, 2 * (0.01 + row[left]), 1e-9);
  }
  EXPECT_NEAR(rows.front()[right], init[kGripper] * kFingerTravel, 1e-12);
  EXPECT_NEAR(rows.back()[right], goal[kGripper] * kFingerTravel, 1e-12);
  expect_collision_free(scene, session.solve(), session.planner().resolution());

  std::vector<double> disagreeing = rows.back();
  disagreeing[right] = 0;
  const std::vector<RobotState> placed = session.set_robots_config(disagreeing);
  EXPECT_NEAR(placed[0].joints[right_link - 1], rows.back()[left], 1e-12) << "the URDF's mimic wins over the row";
}

// A thin post across the right finger's travel, halfway: only the follower reaches it, so the
// half-open gripper collides with it, closed and open ones do not, and the motion check refuses
// opening the gripper (it bounds the follower's motion by its leader's).
TEST(MimicJoints, CollisionChecksUseTheFollowersMimicValue) {
  TempDir dir;
  Scene scene(read_problem(real_file("arm_grasp.xml")));
  scene.set_controls(scene.parametrisation().read_controls(real_file("controls/arm_mimic.cntr")));
  std::vector<double> closed = scene.robot_query()->init, half_open = closed, open = closed;
  closed[kGripper] = 0;
  half_open[kGripper] = 0.5;
  open[kGripper] = 1;
  // Where the right finger is halfway, by forward kinematics of the joint values themselves.
  const RobotModel& arm = scene.robot(0);
  const int right = arm.link_index("right_finger");
  RobotState state = scene.states_at(half_open)[0];
  state.joints[right - 1] = kFingerTravel / 2;
  std::vector<Eigen::Isometry3d> poses;
  arm.forward(state.root, state.joints.data(), poses);
  // The finger's mesh spans y in [0, 0.014] of its frame, which moves along y: a post 4 mm thick
  // in its middle there is 13.5 mm clear of it closed and open.
  Eigen::Isometry3d post = poses[right];
  post.translate(Eigen::Vector3d(0, 0.007, 0.0375));
  dir.write("post.urdf", body_urdf("post", "<box size=\"0.03 0.004 0.03\"/>"));
  scene.add_obstacle(dir.path("post.urdf"), "post", 1, post);
  const CollisionReport at_half = scene.check(half_open.data());
  EXPECT_FALSE(at_half.free);
  EXPECT_NE(at_half.describe().find("arm/right_finger collides with post"), std::string::npos) << at_half.describe();
  for (const std::vector<double>* free : {&closed, &open}) {
    EXPECT_TRUE(scene.check(free->data()).free) << scene.check(free->data()).describe();
    EXPECT_GT(scene.clearance(free->data(), 1), 0.013);
  }
  std::vector<std::vector<Displacement>> moves;
  scene.link_displacements(closed.data(), open.data(), moves);
  EXPECT_GE(moves[0][right].length, kFingerTravel) << "the follower's motion bound is its leader's";
  MotionPlanner planner(scene);
  EXPECT_GE(first_collision_on_segment(scene, closed.data(), open.data(), planner.resolution(), false), 0) << "opening through the post";
}

// Mimic joints read from the URDF: a chain resolved to its first leader with the factors composed,
// clamped to the follower's limits (a warning says the mimic leaves them), prismatic values scaled
// with the model; default controls give followers no control of their own.
TEST(MimicJoints, ChainsComposeAndFollowersStopAtTheirLimits) {
  TempDir dir;
  const std::string urdf = dir.write("gripper.urdf", gripper_urdf());
  const RobotModel model = load_robot_model(urdf, 1, {});
  const Link& thumb = model.links[model.link_index("thumb")];
  EXPECT_EQ(thumb.mimic.leader, model.link_index("finger_a") - 1);
  EXPECT_EQ(thumb.mimic.leader_joint, "finger_a_joint");
  EXPECT_DOUBLE_EQ(thumb.mimic.multiplier, 2);
  EXPECT_DOUBLE_EQ(thumb.mimic.offset, -0.01);
  EXPECT_EQ(model.links[model.link_index("finger_a")].mimic.leader, -1);
  ASSERT_EQ(model.warnings.size(), 1u) << joined(model.warnings);
  EXPECT_NE(model.warnings[0].find("gripper.urdf: <joint name=\"thumb_joint\">: its <mimic> of 'finger_a_joint' (2.000000 x + -0.010000) spans "
                                   "[-0.010000, 0.070000] over that joint's limits, beyond its own [0.000000, 0.050000]: it stops at them"),
            std::string::npos)
      << model.warnings[0];
  const RobotModel scaled = load_robot_model(urdf, 2, {});
  EXPECT_DOUBLE_EQ(scaled.links[scaled.link_index("thumb")].mimic.offset, -0.02) << "a length, scaled";
  EXPECT_DOUBLE_EQ(scaled.links[scaled.link_index("thumb")].mimic.multiplier, 2);

  Scene scene(read_problem(gripper_problem(dir)));
  ASSERT_EQ(scene.num_controls(), 1) << "one control: finger_a's";
  EXPECT_EQ(scene.controls().names()[0], "gripper/finger_a");
  const int a = model.link_index("finger_a") - 1, b = model.link_index("finger_b") - 1, t = model.link_index("thumb") - 1;
  for (const auto& [c, thumb_value] : std::vector<std::pair<double, double>>{{0, 0}, {0.5, 0.03}, {1, 0.05}}) {
    const RobotState s = scene.states_at({c})[0];
    EXPECT_NEAR(s.joints[a], 0.04 * c, 1e-12);
    EXPECT_NEAR(s.joints[b], s.joints[a], 1e-12);
    EXPECT_NEAR(s.joints[t], thumb_value, 1e-12) << "control " << c;
  }
}

// A control file that moves a follower otherwise than its mimic (on its own, or against it) opens
// with a warning naming the file, the DOF and the mimic; the mimic is used. One that agrees with
// it (both fingers by one control, as Kautham's files write a gripper) gives none.
TEST(MimicJoints, AControlSetAgainstTheMimicIsWarnedOfAndTheMimicWins) {
  {
    TempDir dir;
    Scene scene(read_problem(gripper_problem(
        dir, gripper_controls("<DOF name=\"gripper/finger_a\" value=\"1\"/><DOF name=\"gripper/finger_b\" value=\"1\"/>"))));
    EXPECT_FALSE(has_warning(scene.spec().warnings, "driven against")) << joined(scene.spec().warnings);
  }
  TempDir dir;
  const std::string problem = gripper_problem(dir, gripper_controls("<DOF name=\"gripper/finger_a\" value=\"1\"/><DOF name=\"gripper/finger_b\" value=\"-1\"/>"));
  Scene scene(read_problem(problem));
  const std::string expected = dir.path("gripper.cntr") + ": DOF 'gripper/finger_b' is driven against its URDF <mimic> (1.000000 x 'finger_a_joint' + "
                               "0.000000): control 'grip' moves it by -0.040000 over its range, the mimic by 0.040000; the mimic is used";
  EXPECT_TRUE(has_warning(scene.spec().warnings, expected)) << joined(scene.spec().warnings);
  const RobotState s = scene.states_at({0.9})[0];  // joints: finger_a, finger_b, thumb
  EXPECT_NEAR(s.joints[0], 0.9 * 0.04, 1e-12);
  EXPECT_NEAR(s.joints[1], s.joints[0], 1e-12) << "the follower moves with its leader, not as the file says";

  // Through a session (SetRobControls): a file holding the follower still with an offset.
  Session session;
  session.open(problem, {});
  session.take_warnings();
  session.use_controls(session.robot_controls_text("<ControlSet><Offset><DOF name=\"gripper/finger_b\" value=\"0.25\"/></Offset>"
                                                   "<Control name=\"grip\"><DOF name=\"gripper/finger_a\" value=\"1\"/></Control></ControlSet>"),
                       nullptr, nullptr);
  const std::vector<std::string> warnings = session.take_warnings();
  EXPECT_TRUE(has_warning(warnings, "(control set text): DOF 'gripper/finger_b' is driven against its URDF <mimic>")) << joined(warnings);
  EXPECT_TRUE(has_warning(warnings, "control 'grip' moves it by 0.000000 over its range, the mimic by 0.040000")) << joined(warnings);
}

// A mimic of a joint the URDF does not have, or a chain of mimics that comes back to itself, is
// refused naming the file and the joint.
TEST(MimicJoints, AMimicOfNoJointOrInACycleIsRefused) {
  TempDir dir;
  const std::string unknown = dir.write("unknown.urdf", gripper_urdf("<mimic joint=\"finger_z_joint\"/>"));
  EXPECT_NE(error_of([&] { load_robot_model(unknown, 1, {}); })
                .find("unknown.urdf: <joint name=\"finger_b_joint\">: <mimic joint=\"finger_z_joint\">: no joint of that name"),
            std::string::npos)
      << error_of([&] { load_robot_model(unknown, 1, {}); });
  const std::string cycle = dir.write("cycle.urdf", gripper_urdf("<mimic joint=\"thumb_joint\"/>"));
  EXPECT_NE(error_of([&] { load_robot_model(cycle, 1, {}); }).find("cycle.urdf: <joint name=\""), std::string::npos);
  EXPECT_NE(error_of([&] { load_robot_model(cycle, 1, {}); }).find("its <mimic> chain comes back to itself"), std::string::npos)
      << error_of([&] { load_robot_model(cycle, 1, {}); });
}

namespace {

// A hand as robot descriptions ship one: the palm's collision mesh and its visual (a finer export
// under meshes/visual/) by package:// names, a finger with a collision mesh and no <visual>. The
// meshes are the real arm's (test/data/kautham/real/models/meshes/arm/).
std::string hand_urdf(const std::string& palm_visual, const std::string& finger_collision = "gripper_finger.stl") {
  const std::string mesh = "<geometry><mesh filename=\"package://flextamp_real/meshes/";
  return "<?xml version=\"1.0\"?>\n<robot name=\"hand\">\n"
         "  <link name=\"palm\">\n"
         "    <visual>" + mesh + palm_visual + "\"/></geometry><material name=\"dark\"><color rgba=\"0.2 0.2 0.2 1\"/></material></visual>\n"
         "    <collision>" + mesh + "arm/gripper_palm.dae\"/></geometry></collision>\n"
         "  </link>\n"
         "  <link name=\"finger\">\n"
         "    <collision>" + mesh + "arm/" + finger_collision + "\"/></geometry></collision>\n"
         "  </link>\n"
         "  <joint name=\"finger_joint\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"finger\"/><origin xyz=\"0 0.01 0.041\"/>"
         "<axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"0.045\" effort=\"40\" velocity=\"0.1\"/></joint>\n"
         "</robot>\n";
}

const std::vector<std::string> kRealModels{real_file("models")};

}  // namespace

// A link with collision geometry and no visual opens with a warning naming the file and the link;
// it is drawn with its collision geometry (which is what is checked, as always).
TEST(VisualGeometry, ALinkWithoutAVisualIsDrawnWithItsCollisionGeometry) {
  TempDir dir;
  const std::string urdf = dir.write("hand.urdf", hand_urdf("arm/gripper_palm.dae"));
  const RobotModel hand = load_robot_model(urdf, 1, kRealModels);
  ASSERT_EQ(hand.warnings.size(), 1u) << joined(hand.warnings);
  EXPECT_EQ(hand.warnings[0], urdf + ": link 'finger' has collision geometry and no <visual>: drawn with the collision geometry");
  const Link& finger = hand.links[hand.link_index("finger")];
  EXPECT_TRUE(finger.drawn_from_collision);
  ASSERT_EQ(finger.visuals.size(), 1u);
  EXPECT_EQ(finger.visuals[0].mesh, finger.shapes[0].mesh);
  EXPECT_FALSE(hand.links[hand.link_index("palm")].drawn_from_collision);
}

// A visual mesh that is not found: a warning naming the file, the link, the mesh and where it was
// looked for; the link is drawn with its collision geometry.
TEST(VisualGeometry, AMissingVisualMeshIsDrawnWithTheCollisionGeometry) {
  TempDir dir;
  const std::string urdf = dir.write("hand.urdf", hand_urdf("visual/gripper_palm_fine.dae"));
  const RobotModel hand = load_robot_model(urdf, 1, kRealModels);
  ASSERT_EQ(hand.warnings.size(), 2u) << joined(hand.warnings);
  EXPECT_TRUE(has_warning(hand.warnings, urdf + ": <link name=\"palm\">, <visual>: file 'package://flextamp_real/meshes/visual/gripper_palm_fine.dae' "
                                                "not found (searched "))
      << joined(hand.warnings);
  EXPECT_TRUE(has_warning(hand.warnings, "and the packages on ROS_PACKAGE_PATH): the link is drawn with its collision geometry")) << joined(hand.warnings);
  const Link& palm = hand.links[hand.link_index("palm")];
  EXPECT_TRUE(palm.drawn_from_collision);
  ASSERT_EQ(palm.visuals.size(), 1u);
  EXPECT_EQ(palm.visuals[0].mesh, real_file("models/meshes/arm/gripper_palm.dae"));
  ASSERT_EQ(palm.shapes.size(), 1u);
  EXPECT_EQ(palm.shapes[0].mesh, palm.visuals[0].mesh);
  // The problem opens with the warning, and checks the collision geometry.
  const std::string problem = dir.write("problem.xml", planar_problem(urdf, 0, 0, {}));
  Session session;
  session.open(problem, {real_file("models")});
  EXPECT_TRUE(has_warning(session.take_warnings(), "gripper_palm_fine.dae' not found"));
}

// A missing collision mesh stays an error, as does a missing visual mesh of a link without a
// <collision> (its visual is what is checked).
TEST(VisualGeometry, AMissingCollisionMeshIsAnError) {
  TempDir dir;
  const std::string urdf = dir.write("hand.urdf", hand_urdf("arm/gripper_palm.dae", "gripper_finger_v2.stl"));
  EXPECT_NE(error_of([&] { load_robot_model(urdf, 1, kRealModels); })
                .find(urdf + ": <link name=\"finger\">, <collision>: file 'package://flextamp_real/meshes/arm/gripper_finger_v2.stl' not found"),
            std::string::npos)
      << error_of([&] { load_robot_model(urdf, 1, kRealModels); });
  const std::string visual_only =
      dir.write("visual_only.urdf", "<?xml version=\"1.0\"?><robot name=\"v\"><link name=\"body\"><visual><geometry><mesh filename=\"meshes/gone.stl\"/>"
                                    "</geometry></visual></link></robot>");
  const std::string error = error_of([&] { load_robot_model(visual_only, 1, {}); });
  EXPECT_NE(error.find(visual_only + ": <link name=\"body\">, <visual>: file 'meshes/gone.stl' not found"), std::string::npos) << error;
  EXPECT_NE(error.find("(the link has no <collision>: its visual geometry is what is checked)"), std::string::npos) << error;
}
