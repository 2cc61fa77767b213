// Input a user did not write: files that are not regular, file contents in messages, rows outside
// the limits, invalid URDF geometry, huge limits, memory held by removed obstacles.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "error.h"
#include "fixtures.h"
#include "geometry.h"
#include "pose.h"
#include "problem.h"
#include "scene.h"
#include "session.h"
#include "xml_input.h"

using namespace kautham;
using namespace kautham::test;

namespace {

const char* kStl = "solid c\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 0.1 0 0 vertex 0 0.1 0 endloop endfacet\nendsolid c\n";

}  // namespace

TEST(HostileInput, OnlyRegularFilesAreRead) {
  TempDir dir;
  const std::string fifo = dir.path("fifo.xml");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  Session session;
  // A FIFO would block the reader (and every later request) until someone writes to it.
  EXPECT_NE(error_of([&] { session.open(fifo, {}); }).find("fifo.xml: a FIFO, not a regular file"), std::string::npos);
  EXPECT_NE(error_of([&] { session.open(dir.path(""), {}); }).find("a directory, not a file"), std::string::npos);
  EXPECT_NE(error_of([&] { session.open("/dev/zero", {}); }).find("/dev/zero: a device, not a regular file"), std::string::npos);
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  ASSERT_EQ(mkfifo(dir.path("pipe.urdf").c_str(), 0600), 0);
  EXPECT_NE(error_of([&] { session.open(dir.write("p.xml", planar_problem("pipe.urdf", 0, 1, {})), {}); }).find("a FIFO, not a regular file"),
            std::string::npos);
  ASSERT_EQ(mkfifo(dir.path("pipe.cntr").c_str(), 0600), 0);
  session.open(dir.write("q.xml", planar_problem("robot.urdf", 0, 1, {})), {});
  EXPECT_NE(error_of([&] { session.robot_controls_file("pipe.cntr"); }).find("a FIFO, not a regular file"), std::string::npos);
  EXPECT_TRUE(session.is_open()) << "the session stays usable";
}

// Issue 24, item 9: a file past the size limit is refused before it is read, quickly.
TEST(HostileInput, FilesPastTheSizeLimitAreRefusedBeforeReading) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  const std::string problem = dir.write("p.xml", planar_problem("huge.urdf", 0, 1, {}));
  const std::string huge = dir.path("huge.urdf");
  { std::ofstream(huge) << ""; }
  ASSERT_EQ(truncate(huge.c_str(), 2048ll << 20), 0);  // 2 GiB, sparse: nothing to read but its size
  const auto start = std::chrono::steady_clock::now();
  Session session;
  const std::string error = error_of([&] { session.open(problem, {}); });
  EXPECT_NE(error.find("huge.urdf: is 2048.0 MiB, more than the 256.0 MiB a file may have"), std::string::npos) << error;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  set_max_file_size(100);  // smaller than the problem file itself
  const std::string small = error_of([&] { session.open(dir.write("q.xml", planar_problem("robot.urdf", 0, 1, {})), {}); });
  EXPECT_NE(small.find("q.xml: is " + std::to_string(std::filesystem::file_size(dir.path("q.xml"))) + " bytes, more than the 100 bytes"),
            std::string::npos) << small;
  set_max_file_size(kDefaultMaxFileSize);
  session.open(dir.path("q.xml"), {});
  EXPECT_TRUE(session.is_open());
}

// Issue 24, item 10: thousands of same-named obstacles and of links load in near-linear time
// (before: 4,000 copies 45-210 s, renaming and rebuilding per copy; 4,000 links 10 s, each link's
// joints walked to the root).
namespace {
std::string chain_urdf(int links, bool cycle) {
  std::string xml = "<?xml version=\"1.0\"?><robot name=\"chain\">";
  for (int i = 0; i < links; ++i)
    xml += "<link name=\"l" + std::to_string(i) + "\"><collision><geometry><box size=\"0.01 0.01 0.01\"/></geometry></collision></link>";
  for (int i = 1; i <= links - (cycle ? 0 : 1); ++i)
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" +
           std::to_string(i % links) + "\"/><origin xyz=\"0.02 0 0\"/></joint>";
  return xml + "</robot>";
}
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

TEST(HostileInput, ThousandsOfSameNamedObstaclesAndOfLinksLoadInNearLinearTime) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("box.urdf", body_urdf("box", "<box size=\"0.01 0.01 0.01\"/>"));
  std::vector<Placed> copies;
  for (int i = 0; i < 3000; ++i) copies.push_back({"box.urdf", "box", 2 + 0.02 * (i % 100), 2 + 0.02 * (i / 100), 0});
  auto start = std::chrono::steady_clock::now();
  Session session;
  session.open(dir.write("copies.xml", planar_problem("robot.urdf", 0, 1, copies)), {});
  EXPECT_LT(seconds_since(start), 10.0);
  EXPECT_EQ(session.scene().obstacle_name(1), "box_2");
  EXPECT_EQ(session.scene().obstacle_name(2999), "box_3000");
  dir.write("chain.urdf", chain_urdf(6000, false));
  start = std::chrono::steady_clock::now();
  session.open(dir.write("chain.xml", planar_problem("robot.urdf", 0, 1, {{"chain.urdf", "chain", 3, 3, 0}})), {});
  EXPECT_LT(seconds_since(start), 8.0);
  dir.write("cycle.urdf", chain_urdf(50, true));
  EXPECT_NE(error_of([&] { session.open(dir.write("cycle.xml", planar_problem("robot.urdf", 0, 1, {{"cycle.urdf", "c", 3, 3, 0}})), {}); })
                .find("cycle.urdf: the joints make a cycle through link 'l"),
            std::string::npos);
}

TEST(HostileInput, MessagesQuoteNoMoreThanAShortPrintableExcerpt) {
  TempDir dir;
  const std::string secret(5000, 'S');
  // Not XML at all (say, /etc/passwd): the parser's verdict, none of the text.
  const std::string passwd = dir.write("passwd", "root:x:0:0:root:/root:/bin/bash\n" + secret + "\n");
  const std::string not_xml = error_of([&] { read_problem(passwd); });
  EXPECT_NE(not_xml.find("malformed XML"), std::string::npos) << not_xml;
  EXPECT_EQ(not_xml.find("root:x"), std::string::npos) << not_xml;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("long.cntr", "<ControlSet><Control name=\"c\"><DOF name=\"" + secret + "\x01\" value=\"1\"/></Control></ControlSet>");
  const std::string long_name = error_of([&] {
    Session s;
    s.open(dir.write("p.xml", planar_problem("robot.urdf", 0, 1, {}, "<Controls robot=\"long.cntr\"/>")), {});
  });
  EXPECT_NE(long_name.find("unknown DOF 'SSSSSSSSSSSSSSSSSSSSSSSSSSSSSSSS...'"), std::string::npos) << long_name.substr(0, 300);
  EXPECT_LT(long_name.size(), 400u);
}

TEST(HostileInput, RowsOutsideTheLimitsAreRefused) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  Session session;
  session.open(dir.write("p.xml", planar_problem("robot.urdf", -3, 3, {})), {});
  ASSERT_EQ(session.scene().row_names().size(), 7u);
  EXPECT_TRUE(session.check({0, 0, 0, 0, 0, 0, 1}).free);
  EXPECT_NE(error_of([&] { session.check({100, 0, 0, 0, 0, 0, 1}); }).find("robot robot: base X = 100.000000 is outside its Limits [-3.000000, 3.000000]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { session.set_robots_config({1e20, 1e20, 0, 0, 0, 0, 1}); }).find("outside its Limits"), std::string::npos);
  EXPECT_NE(error_of([&] { session.check({0, 0, NAN, 0, 0, 0, 1}); }).find("value 2 of the row is not a finite number"), std::string::npos);
}

TEST(HostileInput, InvalidUrdfGeometryAndUrdfdomsReasonAreReported) {
  TempDir dir;
  dir.write("bad.urdf", R"(<?xml version="1.0"?>
<robot name="bad">
  <link name="body">
    <collision><geometry><cylinder radius="-1" length="nan"/></geometry></collision>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
</robot>)");
  const std::string dropped = error_of([&] { Scene scene(read_problem(dir.write("p.xml", planar_problem("bad.urdf", 0, 1, {})))); });
  EXPECT_NE(dropped.find("bad.urdf: line 3, <link name=\"body\">: a <collision> or <visual> element has invalid geometry"), std::string::npos) << dropped;
  dir.write("roots.urdf", "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/></robot>");
  const std::string roots = error_of([&] { Scene scene(read_problem(dir.write("q.xml", planar_problem("roots.urdf", 0, 1, {})))); });
  EXPECT_NE(roots.find("roots.urdf: invalid URDF (urdfdom: "), std::string::npos) << roots;
}

// A visual's material with a colour and no name (urdfdom refuses it) is cosmetic: read with a
// warning naming the file and line, as Kautham reads it; the obstacle collides as its geometry says.
TEST(HostileInput, UnnamedVisualMaterialIsReadWithAWarning) {
  TempDir dir;
  dir.write("table.urdf", R"(<?xml version="1.0"?>
<robot name="table">
  <link name="top">
    <visual><geometry><box size="1 1 0.05"/></geometry>
      <material><color rgba="0.6 0.4 0.2 1"/></material></visual>
    <collision><geometry><box size="1 1 0.05"/></geometry></collision>
  </link>
</robot>)");
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  Scene scene(read_problem(dir.write("p.xml", planar_problem("robot.urdf", -2, 2, {{"table.urdf", "table", 0, 0, 0}}))));
  ASSERT_EQ(scene.spec().warnings.size(), 1u);
  EXPECT_NE(scene.spec().warnings[0].find("table.urdf: line 5: a <visual> <material> without a name"), std::string::npos) << scene.spec().warnings[0];
  const double on_table[2] = {0.5, 0.5}, beside[2] = {0.9, 0.5};
  EXPECT_EQ(scene.check(on_table).describe(), "robot/body collides with table");
  EXPECT_TRUE(scene.check(beside).free);
}

// Open Inventor nodes that name other files are refused; the words in a comment are not nodes.
TEST(HostileInput, InventorFilesNamingOtherFilesAreRefusedNotTheirComments) {
  TempDir dir;
  const std::string triangle = "Separator { Coordinate3 { point [0 0 0, 1 0 0, 0 1 0] } IndexedFaceSet { coordIndex [0, 1, 2, -1] } }\n";
  const std::string exported = dir.write("exported.iv", "#Inventor V2.1 ascii\n# File exported by a CAD tool (no Inline, no url)\n" + triangle);
  EXPECT_EQ(load_mesh(exported).triangles.size(), 1u);
  const std::string naming = dir.write("naming.iv", "#Inventor V2.1 ascii\nSeparator { File { name \"exported.iv\" } }\n" + triangle);
  EXPECT_NE(error_of([&] { load_mesh(naming); }).find("naming.iv: the mesh names other files"), std::string::npos);
}

TEST(HostileInput, HugeTimeLimitsMeanNoLimit) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  Session session;
  session.open(dir.write("p.xml", planar_problem("robot.urdf", 0, 4, {})), {});
  session.set_query({0.2, 0.2}, {0.8, 0.8});
  for (const char* limit : {"9e9", "1e300", "inf"}) {
    session.set_parameter("_Max Planning Time", limit);
    EXPECT_EQ(error_of([&] { session.solve(); }), "") << limit;
    session.set_query({0.2, 0.2}, {0.8, 0.8 - 0.01});
  }
  EXPECT_NE(error_of([&] { session.set_parameter("_Max Planning Time", "-inf"); }).find("expected a number"), std::string::npos);
}

TEST(HostileInput, RemovedObstaclesReleaseTheirMeshes) {
  TempDir dir;
  dir.write("robot.urdf", body_urdf("robot", "<box size=\"0.1 0.1 0.1\"/>"));
  dir.write("tri.stl", kStl);
  dir.write("mesh.urdf", body_urdf("mesh", "<mesh filename=\"tri.stl\"/>"));
  Session session;
  session.open(dir.write("p.xml", planar_problem("robot.urdf", 0, 4, {})), {});
  const size_t before = session.scene().meshes_loaded();
  for (int k = 0; k < 50; ++k) {
    session.add_obstacle(dir.path("mesh.urdf"), 1 + k * 0.01, pose_from_axis_angle(3, 3, 0, 0, 0, 1, 0));  // a new scale: a new mesh
    EXPECT_EQ(session.scene().meshes_loaded(), before + 1);
    session.remove_obstacle("mesh");
  }
  EXPECT_EQ(session.scene().meshes_loaded(), before);
  EXPECT_NE(error_of([&] { session.add_obstacle(dir.path("mesh.urdf"), INFINITY, pose_from_axis_angle(3, 3, 0, 0, 0, 1, 0)); })
                .find("scale must be a positive finite number"),
            std::string::npos);
}
