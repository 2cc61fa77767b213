// The collision geometry GetShapes answers (shapes.h, Session::shapes): an obstacle's shapes in its
// own frame, a mesh's triangles scaled as the checks scale them; a link's shapes and the links'
// below it in the link's frame, with the joints below it at the configuration asked for. The
// expected numbers are the fixtures' own (the URDFs' origins and limits, the meshes' sizes), not
// the core's kinematics.
#include <gtest/gtest.h>

#include <filesystem>

#include "error.h"
#include "fixtures.h"
#include "geometry.h"
#include "pose.h"
#include "session.h"
#include "shapes.h"

using namespace kautham;
using namespace kautham::test;

namespace {

const std::string kReal = std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/kautham/real/";
const double kHalfPi = 1.5707963267948966;

// A tray of the user's: its board, and a drink can (the fixtures' Open Inventor can, 66 mm across
// and 122 mm high, its frame at the middle of its bottom) stretched to twice its height by the
// URDF's mesh scale, held on the board by a fixed joint turned a quarter turn.
const char* kTrayUrdf = R"(<?xml version="1.0"?>
<robot name="tray">
  <link name="board">
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.3 0.2 0.02"/></geometry></collision>
  </link>
  <link name="can">
    <collision><origin xyz="0 0 0.001"/><geometry><mesh filename="package://flextamp_real/meshes/objects/can.iv" scale="1 1 2"/></geometry></collision>
  </link>
  <joint name="board_to_can" type="fixed">
    <parent link="board"/><child link="can"/>
    <origin xyz="0.05 0 0.02" rpy="0 0 1.5707963267948966"/>
  </joint>
</robot>
)";

// The tray at 1.5 times the URDF's size, on the real fixtures' table, turned about z.
std::string tray_problem(const TempDir& dir) {
  std::filesystem::create_directories(dir.path("models/meshes/objects"));
  std::filesystem::copy_file(kReal + "models/meshes/objects/can.iv", dir.path("models/meshes/objects/can.iv"));
  dir.write("models/tray.urdf", kTrayUrdf);
  return dir.write("tray.xml", R"(<?xml version="1.0"?>
<Problem name="tray">
  <Robot robot=")" + kReal + R"(models/arm.urdf" scale="1"><Home X="0" Y="0" Z="0.76" WX="0" WY="0" WZ="1" TH="0"/></Robot>
  <Obstacle obstacle="models/tray.urdf" scale="1.5">
    <Home X="0.6" Y="0.1" Z="0.7402" WX="0" WY="0" WZ="1" TH="0.4"/>
    <KauthamName name="tray"/>
  </Obstacle>
  <Controls robot=")" + kReal + R"(controls/arm.cntr"/>
</Problem>
)");
}

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const fcl::Vector3d& v : mesh.vertices) box.extend(v);
  return box;
}

Eigen::Isometry3d turned_about_z(double angle, const Eigen::Vector3d& at) {
  return pose_from_quaternion(at, Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())));
}

void expect_pose(const Eigen::Isometry3d& got, const Eigen::Isometry3d& expected, const std::string& what) {
  EXPECT_LT((got.translation() - expected.translation()).norm(), 1e-9)
      << what << ": at " << got.translation().transpose() << ", expected " << expected.translation().transpose();
  EXPECT_TRUE(got.linear().isApprox(expected.linear(), 1e-9)) << what << ":\n" << got.linear() << "\nexpected\n" << expected.linear();
}

const FramedShape& shape_of(const ShapeSet& set, const std::string& link) {
  for (const FramedShape& f : set.shapes)
    if (f.link == link) return f;
  throw Error("no shape of " + link);
}

// arm.cntr: the arm's six joints, then the gripper (each finger at 0.045 m times its control).
const std::vector<double> kFolded = {0.724137931, 0.375, 0.942307692, 0.634615385, 0.5, 0.5, 0.8};
const std::vector<double> kOtherWrist = {0.2, 0.7, 0.3, 0.1, 0.9, 0.15, 0.2};

}  // namespace

TEST(Shapes, AnObstaclesShapesAreInItsOwnFrameAndAMeshsTrianglesAreScaledAsTheChecksScaleThem) {
  TempDir dir;
  Session session;
  session.open(tray_problem(dir), {});
  const ShapeSet tray = session.shapes(-1, "tray", {});
  ASSERT_EQ(tray.shapes.size(), 2u);
  EXPECT_TRUE(tray.joints.empty());
  const double s = 1.5;  // the problem's scale, on every length

  const FramedShape& board = shape_of(tray, "board");
  EXPECT_EQ(board.shape.kind, Shape::Kind::Box);
  EXPECT_TRUE(board.shape.size.isApprox(Eigen::Vector3d(0.3, 0.2, 0.02) * s, 1e-12)) << board.shape.size.transpose();
  expect_pose(board.pose, turned_about_z(0, Eigen::Vector3d(0, 0, 0.01 * s)), "board");
  EXPECT_TRUE(board.mesh.vertices.empty() && board.mesh.triangles.empty());

  const FramedShape& can = shape_of(tray, "can");
  EXPECT_EQ(can.shape.kind, Shape::Kind::Mesh);
  expect_pose(can.pose, turned_about_z(kHalfPi, Eigen::Vector3d(0.05 * s, 0, (0.02 + 0.001) * s)), "can");
  // The can's triangles as the file has them, every vertex scaled by the URDF's scale and the problem's.
  const TriangleMesh file = load_mesh(kReal + "models/meshes/objects/can.iv");
  ASSERT_EQ(can.mesh.triangles.size(), file.triangles.size());
  ASSERT_EQ(can.mesh.vertices.size(), file.vertices.size());
  for (const fcl::Triangle& t : can.mesh.triangles)
    for (int k = 0; k < 3; ++k) ASSERT_LT(t[k], can.mesh.vertices.size());
  const Eigen::Vector3d scale(s, s, 2 * s);
  for (size_t v = 0; v < file.vertices.size(); ++v)
    ASSERT_LT((can.mesh.vertices[v] - file.vertices[v].cwiseProduct(scale)).norm(), 1e-12) << "vertex " << v;
  const Eigen::AlignedBox3d box = bounds(can.mesh);  // 66 mm across, 122 mm high, scaled
  EXPECT_NEAR(box.min().x(), -0.033 * s, 1e-4);
  EXPECT_NEAR(box.max().x(), 0.033 * s, 1e-4);
  EXPECT_NEAR(box.min().z(), 0, 1e-4);
  EXPECT_NEAR(box.max().z(), 0.122 * 2 * s, 1e-4);

  // Where the tray stands changes nothing: its own frame.
  session.set_obstacle_pose("tray", turned_about_z(-1.0, Eigen::Vector3d(0.4, -0.3, 0.7402)));
  const ShapeSet moved = session.shapes(-1, "tray", {});
  ASSERT_EQ(moved.shapes.size(), 2u);
  expect_pose(shape_of(moved, "can").pose, can.pose, "can, the tray moved");
  EXPECT_EQ(shape_of(moved, "can").mesh.vertices, can.mesh.vertices);
}

TEST(Shapes, ALinksShapesAndTheLinksBelowItAreInItsFrameWithTheJointsAtTheConfiguration) {
  Session session;
  session.open(kReal + "arm_grasp.xml", {});
  // From the wrist: the wrist, the palm on its fixed joint 15 mm out, and the two fingers on
  // their prismatic joints 41 mm in front of the palm and 10 mm either side of its middle, the
  // right one turned half a turn (both open along their own +y).
  const ShapeSet wrist = session.shapes(0, "wrist_3_link", kFolded);
  std::vector<std::string> links;
  for (const FramedShape& f : wrist.shapes) links.push_back(f.link);
  EXPECT_EQ(links, (std::vector<std::string>{"wrist_3_link", "gripper_palm", "left_finger", "right_finger"}));
  ASSERT_EQ(wrist.joints.size(), 3u);
  EXPECT_EQ(wrist.joints[0].link, "gripper_palm");
  EXPECT_EQ(wrist.joints[0].type, JointType::Fixed);
  const double q = 0.045 * kFolded[6];
  const std::pair<const char*, double> sides[] = {{"left_finger", 1.0}, {"right_finger", -1.0}};
  for (int k = 0; k < 2; ++k) {
    const FramedJoint& j = wrist.joints[k + 1];
    SCOPED_TRACE(j.link);
    EXPECT_EQ(j.link, sides[k].first);
    EXPECT_EQ(j.type, JointType::Prismatic);
    EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d(0, sides[k].second, 0), 1e-9)) << j.axis.transpose();
    EXPECT_DOUBLE_EQ(j.lower, 0);
    EXPECT_DOUBLE_EQ(j.upper, 0.045);
    EXPECT_NEAR(j.value, q, 1e-9);
    expect_pose(shape_of(wrist, j.link).pose,
                turned_about_z(k ? M_PI : 0, Eigen::Vector3d(0, sides[k].second * (0.01 + q), 0.015 + 0.041)), j.link);
  }
  expect_pose(shape_of(wrist, "wrist_3_link").pose, Eigen::Isometry3d::Identity(), "wrist_3_link");
  EXPECT_FALSE(shape_of(wrist, "left_finger").mesh.triangles.empty());

  // From the palm at another configuration: the arm's joints move nothing in the palm's frame,
  // the gripper's control moves both fingers.
  const ShapeSet palm = session.shapes(0, "gripper_palm", kOtherWrist);
  ASSERT_EQ(palm.shapes.size(), 3u);
  ASSERT_EQ(palm.joints.size(), 2u);
  expect_pose(shape_of(palm, "gripper_palm").pose, Eigen::Isometry3d::Identity(), "gripper_palm");
  EXPECT_NEAR(palm.joints[0].value, 0.045 * kOtherWrist[6], 1e-9);
  expect_pose(shape_of(palm, "right_finger").pose, turned_about_z(M_PI, Eigen::Vector3d(0, -0.01 - 0.045 * kOtherWrist[6], 0.041)),
              "right_finger");
  // By index as by name (link 7 is the palm, after the pedestal and the six arm links).
  EXPECT_EQ(session.shapes(0, "7", kOtherWrist).shapes.size(), 3u);
}

TEST(Shapes, AnObstacleOrLinkThatIsNotThereIsRefusedByName) {
  Session session;
  session.open(kReal + "arm_grasp.xml", {});
  EXPECT_NE(error_of([&] { session.shapes(-1, "bluecan", {}); }).find("unknown obstacle 'bluecan' (known: table, crate, can)"),
            std::string::npos);
  EXPECT_NE(error_of([&] { session.shapes(0, "thumb", kFolded); }).find("robot arm has no link 'thumb'"), std::string::npos)
      << error_of([&] { session.shapes(0, "thumb", kFolded); });
  EXPECT_NE(error_of([&] { session.shapes(3, "gripper_palm", kFolded); }).find("no robot 3"), std::string::npos);
}
