// Joint values to controls (controls_of.h): a planned row's joints give controls that put the
// robot back at them; what a control set cannot give (a value beyond a limit, coupled joints
// given different values, a mimic follower given a value its leader contradicts) is said.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "controls_of.h"
#include "fixtures.h"
#include "problem.h"
#include "scene.h"
#include "task_file.h"

using namespace kautham;
using namespace kautham::test;

namespace {

// A wrist, two fingers one control opens together (no mimic: they can be asked apart), and a
// thumb mimicking finger_a, which no control names.
const char* kHand = R"(<?xml version="1.0"?>
<robot name="hand">
  <link name="palm"><collision><geometry><box size="0.04 0.12 0.05"/></geometry></collision></link>
  <link name="wrist"/><link name="finger_a"/><link name="finger_b"/><link name="thumb"/>
  <joint name="wrist_joint" type="revolute"><parent link="palm"/><child link="wrist"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="finger_a_joint" type="prismatic"><parent link="wrist"/><child link="finger_a"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="finger_b_joint" type="prismatic"><parent link="wrist"/><child link="finger_b"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="thumb_joint" type="prismatic"><parent link="wrist"/><child link="thumb"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/><mimic joint="finger_a_joint"/></joint>
</robot>)";

const char* kHandControls = R"(<?xml version="1.0"?>
<ControlSet>
  <Control name="wrist" eigValue="1"><DOF name="hand/wrist" value="1"/></Control>
  <Control name="grip" eigValue="1"><DOF name="hand/finger_a" value="1"/><DOF name="hand/finger_b" value="1"/></Control>
</ControlSet>)";

struct Hand {
  TempDir dir;
  std::unique_ptr<Scene> scene;
  Hand() {
    dir.write("hand.urdf", kHand);
    dir.write("hand.cntr", kHandControls);
    scene = std::make_unique<Scene>(read_problem(dir.write("p.xml", planar_problem("hand.urdf", 0, 0, {}, "<Controls robot=\"hand.cntr\"/>"))));
  }
};

std::string lines(const std::vector<std::string>& all) {
  std::string text;
  for (const std::string& l : all) text += l + "\n";
  return text;
}

}  // namespace

// A row of the demo's golden task (the TIAGo's arm moving at counter A, as the core planned it):
// the controls of its arm joints put the arm back at them.
TEST(ControlsOf, APlannedRowsJointsGiveControlsThatPutTheArmBackAtThem) {
  const Scene scene(read_problem(demo_file("tiago_kitchen_arm_A.xml")));
  const TaskFile task = read_task_file(std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/task/redcan_a_to_b.xml");
  const TaskSegment& transit = task.segments.at(0);
  ASSERT_GE(transit.rows.size(), 3u);
  const std::vector<RobotState> planned = scene.states_from_row(transit.rows[transit.rows.size() / 2]);
  const RobotModel& tiago = scene.robot(0);
  std::vector<std::pair<std::string, double>> joints;
  std::vector<int> moved;  // joint indices
  for (const char* link : {"torso_lift", "arm_1", "arm_2", "arm_3", "arm_4", "arm_5", "arm_6", "arm_7", "gripper_right_finger", "gripper_left_finger"}) {
    const int l = tiago.link_index(std::string(link) + "_link");
    ASSERT_GT(l, 0) << link;
    moved.push_back(l - 1);
    joints.emplace_back(tiago.links[l].joint, planned[0].joints[l - 1]);
  }
  const ControlsOf answer = controls_of(scene.parametrisation(), joints, std::nullopt);
  EXPECT_EQ(answer.differences, std::vector<std::string>{}) << lines(answer.differences);
  ASSERT_EQ(answer.controls.size(), 9u);
  const std::vector<RobotState> placed = scene.states_at(answer.controls);
  for (int j : moved) EXPECT_NEAR(placed[0].joints[j], planned[0].joints[j], 1e-9) << tiago.links[j + 1].joint;
}

TEST(ControlsOf, ValuesBeyondLimitsAndCoupledJointsAskedApartAreSaid) {
  Hand hand;
  const Parametrisation& dofs = hand.scene->parametrisation();
  const ControlsOf exact = controls_of(dofs, {{"wrist_joint", 0.3}, {"finger_a_joint", 0.01}, {"finger_b_joint", 0.01}}, std::nullopt);
  EXPECT_EQ(exact.differences, std::vector<std::string>{});
  EXPECT_NEAR(exact.controls[0], 0.65, 1e-12);
  EXPECT_NEAR(exact.controls[1], 0.25, 1e-12);

  const ControlsOf off = controls_of(dofs, {{"wrist_joint", 1.5}, {"finger_a_joint", 0.01}, {"finger_b_joint", 0.03}}, std::nullopt);
  EXPECT_EQ(off.differences, (std::vector<std::string>{"wrist_joint: asked 1.5, the controls give 1 (its limits are [-1, 1])",
                                                       "finger_a_joint: asked 0.01, the controls give 0.02",
                                                       "finger_b_joint: asked 0.03, the controls give 0.02"}))
      << lines(off.differences);
  EXPECT_EQ(off.controls, (std::vector<double>{1, 0.5})) << "the nearest controls still";
}

TEST(ControlsOf, AMimicFollowerHasNoControlOfItsOwn) {
  Hand hand;
  const Parametrisation& dofs = hand.scene->parametrisation();
  const ControlsOf agreeing =
      controls_of(dofs, {{"wrist_joint", 0}, {"finger_a_joint", 0.01}, {"finger_b_joint", 0.01}, {"thumb_joint", 0.01}}, std::nullopt);
  EXPECT_EQ(agreeing.differences, std::vector<std::string>{});
  const ControlsOf contradicting =
      controls_of(dofs, {{"wrist_joint", 0}, {"finger_a_joint", 0.01}, {"finger_b_joint", 0.01}, {"thumb_joint", 0.03}}, std::nullopt);
  EXPECT_EQ(contradicting.differences, std::vector<std::string>{"thumb_joint: asked 0.03, the controls give 0.01 (it mimics finger_a_joint)"});
  EXPECT_EQ(contradicting.controls, agreeing.controls) << "the follower's value moves no control";
  // Not needed: it moves with its leader.
  const ControlsOf without = controls_of(dofs, {{"wrist_joint", 0}, {"finger_a_joint", 0.01}, {"finger_b_joint", 0.01}}, std::nullopt);
  EXPECT_EQ(without.controls, agreeing.controls);
  EXPECT_NEAR(hand.scene->states_at(without.controls)[0].joints[3], 0.01, 1e-12) << "the thumb where finger_a is";
  // Its leader is needed.
  EXPECT_NE(error_of([&] { controls_of(dofs, {{"wrist_joint", 0}, {"thumb_joint", 0.01}}, std::nullopt); })
                .find("its controls move joints not given: finger_a_joint, finger_b_joint (give each NAME=VALUE)"),
            std::string::npos);
}

TEST(ControlsOf, UnknownUnmovedAndMissingJointsAndAMovedBaseAreRefused) {
  Hand hand;
  const Parametrisation& dofs = hand.scene->parametrisation();
  EXPECT_NE(error_of([&] { controls_of(dofs, {{"elbow", 0}}, std::nullopt); })
                .find("no moving joint 'elbow' (the robots' moving joints: wrist_joint, finger_a_joint, finger_b_joint, thumb_joint)"),
            std::string::npos);
  Parametrisation moving_base = dofs;
  moving_base.set_controls(moving_base.default_controls());  // hand/X and hand/Y: planar_problem's Limits are [0, 0]: none
  EXPECT_EQ(moving_base.num_controls(), 3) << "wrist, finger_a, finger_b: the thumb follows";
  Parametrisation arm_only = dofs;
  arm_only.set_controls(arm_only.parse_controls(
      R"(<ControlSet><Control name="wrist" eigValue="1"><DOF name="hand/wrist" value="1"/></Control></ControlSet>)"));
  EXPECT_NE(error_of([&] { controls_of(arm_only, {{"wrist_joint", 0}, {"finger_a_joint", 0.01}}, std::nullopt); })
                .find("no control moves joint 'finger_a_joint' (DOF hand/finger_a): it stays where the <Offset> puts it, 0.02"),
            std::string::npos);
  Parametrisation base = dofs;
  base.set_controls(base.parse_controls(R"(<ControlSet><Control name="x" eigValue="1"><DOF name="hand/X" value="1"/></Control></ControlSet>)"));
  EXPECT_NE(error_of([&] { controls_of(base, {}, std::nullopt); }).find("its controls move the base of hand: give --base X Y YAW"),
            std::string::npos);
}

// Around a configuration (the robots' current one, as the ControlsOf service asks): what is not
// given is kept, so nothing given answers the configuration's own controls.
TEST(ControlsOf, AroundAConfigurationWhatIsNotGivenIsKept) {
  Hand hand;
  const Parametrisation& dofs = hand.scene->parametrisation();
  const std::vector<RobotState> around = hand.scene->states_at({0.8, 0.3});
  const ControlsOf same = controls_of(dofs, {}, std::nullopt, &around);
  EXPECT_NEAR(same.controls[0], 0.8, 1e-12);
  EXPECT_NEAR(same.controls[1], 0.3, 1e-12);
  const ControlsOf wrist = controls_of(dofs, {{"wrist_joint", 0}}, std::nullopt, &around);
  EXPECT_NEAR(wrist.controls[0], 0.5, 1e-12);
  EXPECT_NEAR(wrist.controls[1], 0.3, 1e-12) << "the fingers as they were";

  // The TIAGo's base moved by its base controls; its arm where the base file's <Offset> holds it.
  const Scene kitchen(read_problem(demo_file("tiago_kitchen_base.xml")));
  const std::vector<RobotState> standing = kitchen.states_at({0.4, 0.6, 0.1});
  const ControlsOf moved = controls_of(kitchen.parametrisation(), {}, BasePose{0.9, -0.2, 1.0, 0}, &standing);
  EXPECT_EQ(moved.differences, std::vector<std::string>{}) << lines(moved.differences);
  const RobotState there = kitchen.states_at(moved.controls)[0];
  EXPECT_NEAR(there.root.translation().x(), 0.9, 1e-9);
  EXPECT_NEAR(there.root.translation().y(), -0.2, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(there.root.linear()).angle(), 1.0, 1e-9);
  EXPECT_EQ(there.joints, standing[0].joints);
  // An arm elsewhere than that <Offset>: the base controls cannot give it, and say so.
  std::vector<RobotState> reaching = standing;
  const int arm_1 = kitchen.robot(0).link_index("arm_1_link") - 1;
  reaching[0].joints[arm_1] += 0.3;
  const ControlsOf stretched = controls_of(kitchen.parametrisation(), {}, std::nullopt, &reaching);
  ASSERT_EQ(stretched.differences.size(), 1u) << lines(stretched.differences);
  EXPECT_EQ(stretched.differences[0].rfind("arm_1_joint: at ", 0), 0u) << stretched.differences[0];
  EXPECT_NEAR(stretched.controls[0], 0.4, 1e-9) << "the base as it stands";
}
