// Kautham's axis-angle rule against the table the Python client runs too
// (test/data/axis_angle.txt, test/python/client/test_poses.py).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "error.h"
#include "pose.h"

using namespace kautham;

TEST(Pose, AxisAngleAsTheSharedTable) {
  std::ifstream table(std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/axis_angle.txt");
  ASSERT_TRUE(table.good());
  int rows = 0;
  for (std::string line; std::getline(table, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double ax, ay, az, angle;
    ASSERT_TRUE(in >> ax >> ay >> az >> angle) << line;
    ++rows;
    if (line.find("error") != std::string::npos) {
      try {
        rotation_from_axis_angle(ax, ay, az, angle, "<Home>");
        ADD_FAILURE() << line << ": accepted";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("<Home>: the rotation axis ("), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(") is zero"), std::string::npos) << e.what();
      }
      EXPECT_THROW(pose_from_axis_angle({0, 0, 0, ax, ay, az, angle}, "setPos"), Error) << line;
      continue;
    }
    double qx, qy, qz, qw;
    ASSERT_TRUE(in >> qx >> qy >> qz >> qw) << line;
    const Eigen::Quaterniond q = rotation_from_axis_angle(ax, ay, az, angle);
    EXPECT_NEAR(q.x(), qx, 1e-12) << line;
    EXPECT_NEAR(q.y(), qy, 1e-12) << line;
    EXPECT_NEAR(q.z(), qz, 1e-12) << line;
    EXPECT_NEAR(q.w(), qw, 1e-12) << line;
    const Eigen::Isometry3d pose = pose_from_axis_angle(1, 2, 3, ax, ay, az, angle);
    EXPECT_TRUE(pose.linear().isApprox(Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix(), 1e-12)) << line;
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(1, 2, 3))) << line;
  }
  EXPECT_EQ(rows, 13);
}
