// A grasp holds what it picks: the gripper's gap to an obstacle's extent (grasp.h), on the demo's
// kitchen with the lateral grasp of configuration 1.
#include <gtest/gtest.h>

#include "error.h"
#include "fixtures.h"
#include "grasp.h"
#include "pose.h"
#include "session.h"

using namespace kautham;
using namespace kautham::test;

namespace {

const int kToolLink = 14;  // arm_tool_link; the gripper and both fingers are below it
// Configuration 1's lateral grasp of the red can at (0.8, -0.05, 0.905), under arm_counterA.cntr.
const std::vector<double> kLateral = {0.1232, 0.11221, 0.77921, 0.20976, 1, 0.35295, 0, 0.068543, 0.9};

void open_kitchen(Session& session) {
  session.open(demo_file("tiago_kitchen_base.xml"), {});
  session.use_controls(session.robot_controls_file("controls/arm_counterA.cntr"), nullptr, nullptr);
}

Eigen::Isometry3d at(double x, double y, double z) { return pose_from_quaternion({x, y, z}, Eigen::Quaterniond::Identity()); }

}  // namespace

TEST(Grasp, AnObstaclesExtentIsTheBoxAroundItsGeometryInItsFrame) {
  Session session;
  open_kitchen(session);
  const Eigen::AlignedBox3d can = obstacle_extent(session.scene(), session.obstacle("redcan"));
  EXPECT_TRUE(can.min().isApprox(Eigen::Vector3d(-0.03, -0.03, 0), 1e-9)) << can.min().transpose();
  EXPECT_TRUE(can.max().isApprox(Eigen::Vector3d(0.03, 0.03, 0.11), 1e-9)) << can.max().transpose();
}

TEST(Grasp, TheGripperAroundTheCanHoldsItAndNotTheOtherCan) {
  Session session;
  open_kitchen(session);
  const double held = session.gripper_gap(0, kToolLink, "redcan", kLateral);
  EXPECT_LE(held, 0.02) << held;
  EXPECT_GT(session.gripper_gap(0, kToolLink, "greencan", kLateral), 0.1);  // 0.223 m
  // Issue 25: the cans swapped, the same grasp is at the green can, far from the red one it picks.
  session.set_obstacle_pose("redcan", at(0.75, -0.3, 0.905));
  session.set_obstacle_pose("greencan", at(0.8, -0.05, 0.905));
  EXPECT_GT(session.gripper_gap(0, kToolLink, "redcan", kLateral), 0.1);
  EXPECT_NEAR(session.gripper_gap(0, kToolLink, "greencan", kLateral), held, 1e-9);
}

TEST(Grasp, FingersBesideTheCanDoNotHoldIt) {
  Session session;
  open_kitchen(session);
  const RobotModel& tiago = session.scene().robot(0);
  std::vector<Eigen::Isometry3d> poses;
  for (int l = 0; l < static_cast<int>(tiago.links.size()); ++l) poses.push_back(session.link_pose(0, l, kLateral));
  const Eigen::Vector3d middle = *fingers_middle(tiago, kToolLink, poses);
  EXPECT_EQ(session.gripper_gap(0, kToolLink, "redcan", kLateral), 0) << "the can between the fingers";
  // The can moved along the line between the fingers until its side is 5 mm past the left one: the
  // gripper is beside it, within 2 cm of its box, and does not hold it.
  const int finger = tiago.link_index("gripper_left_finger_link");
  const Eigen::Vector3d left = (poses[finger] * tiago.links[finger].shapes.at(0).origin).translation();
  Eigen::Vector3d across = left - middle;
  across.z() = 0;
  const double radius = 0.03;
  const Eigen::Vector3d centre = middle + across.normalized() * (across.norm() + 0.005 + radius);
  session.set_obstacle_pose("redcan", at(centre.x(), centre.y(), 0.905));
  EXPECT_GT(session.gripper_gap(0, kToolLink, "redcan", kLateral), across.norm()) << "fingers' middle outside the can";
}

TEST(Grasp, ANamedObstacleOrLinkThatIsNotThereIsRefused) {
  Session session;
  open_kitchen(session);
  EXPECT_THROW(session.gripper_gap(0, kToolLink, "bluecan", kLateral), Error);
  EXPECT_THROW(session.gripper_gap(0, 99, "redcan", kLateral), Error);
}

// The arm on a table (demo/arm_table): each finger a capsule mesh from its joint to its tip, the
// mesh's origin at the joint. The point between the fingers is between the centres of the meshes'
// boxes (2.25 cm beyond the origins along the hand's z, where these fingers' pads are), not
// between the joints.
TEST(Grasp, FingerMeshesAreMeasuredAtTheirBoxesCentresNotAtTheirOrigins) {
  Session session;
  session.open(std::string(FLEXTAMP_SOURCE_DIR) + "/demo/arm_table/heavy_arm_blocks.xml", {});
  const RobotModel& arm = session.scene().robot(0);
  const int hand = arm.link_index("hand");
  const std::vector<double> ready = {0.5, 0.277343, 0.5, 0.238441, 0.5, 0.421353, 0.635471, 0.875};
  std::vector<Eigen::Isometry3d> poses;
  for (int l = 0; l < static_cast<int>(arm.links.size()); ++l) poses.push_back(session.link_pose(0, l, ready));
  const Eigen::Vector3d in_hand = poses[hand].inverse() * *fingers_middle(arm, hand, poses);
  EXPECT_NEAR(in_hand.x(), 0, 1e-9);
  EXPECT_NEAR(in_hand.y(), 0, 1e-9);
  EXPECT_NEAR(in_hand.z(), 0.0584 + 0.0225, 1e-4);
  // A 5 cm block centred 3.5 cm behind the pads' middle (toward the palm): the joints' middle is
  // inside it, the pads' middle 1 cm beyond its face.
  const Eigen::Vector3d behind = poses[hand] * (in_hand - Eigen::Vector3d(0, 0, 0.035));
  session.set_obstacle_pose("block_red", at(behind.x(), behind.y(), behind.z()));
  EXPECT_NEAR(session.gripper_gap(0, hand, "block_red", ready), 0.01, 1e-3);
}
