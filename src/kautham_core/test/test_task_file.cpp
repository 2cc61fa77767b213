// The core's task-file reader against the golden file that the Python client's reader must read
// the same way (test/python/client/test_golden_task.py), and a write/read round trip.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "error.h"
#include "fixtures.h"
#include "task_file.h"

using namespace kautham;
using namespace kautham::test;

namespace {

std::string golden(const std::string& name) { return std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/task/" + name; }

// The canonical listing of golden_task.expected: numbers as %g.
std::string listing(const TaskFile& task) {
  auto numbers = [](const auto& values) {
    std::string out;
    char buffer[32];
    for (double v : values) {
      std::snprintf(buffer, sizeof buffer, " %g", v);
      out += buffer;
    }
    return out;
  };
  std::ostringstream out;
  for (const auto& [name, pose] : task.objects) out << "object " << name << numbers(pose) << "\n";
  for (const TaskSegment& s : task.segments) {
    out << "segment " << s.kind << " object=" << s.object << " robot=" << s.robot << " link=" << s.link << " rows=" << s.rows.size() << "\n";
    for (const auto& row : s.rows) out << "row" << numbers(row) << "\n";
  }
  return out.str();
}

}  // namespace

TEST(TaskFile, ReadsTheGoldenFileAsThePythonClientDoes) {
  std::ifstream expected(golden("golden_task.expected"));
  std::stringstream text;
  text << expected.rdbuf();
  const TaskFile task = read_task_file(golden("golden_task.xml"));
  EXPECT_EQ(task.name, "kitchen.xml");
  EXPECT_EQ(listing(task), text.str());
}

TEST(TaskFile, WrittenWholeAndReadBack) {
  TempDir dir;
  TaskFile task = read_task_file(golden("golden_task.xml"));
  task.objects[0].first = "can \"A\" & <b>";  // names are escaped
  const std::string path = dir.path("task.xml");
  write_task_file(path, task);
  EXPECT_EQ(listing(read_task_file(path)), listing(task));
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
}

TEST(TaskFile, ErrorsNameFileAndLine) {
  TempDir dir;
  auto error_of = [&](const std::string& xml) -> std::string {
    try {
      read_task_file(dir.write("bad.xml", xml));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("<Task><Transfer robot=\"0\"/></Task>").find("bad.xml: line 1, <Transfer>: missing attribute 'object'"), std::string::npos);
  EXPECT_NE(error_of("<Task><Initialstate>\n<Object object=\"a\">1 2</Object></Initialstate></Task>").find("line 2, <Object>: a pose needs 7 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("<Task><Transit><Conf>1 x</Conf></Transit></Task>").find("expected numbers, found 'x'"), std::string::npos);
}
