// The core's task-file reader against the golden file that the Python client's reader must read
// the same way (test/python/client/test_golden_task.py), and a write/read round trip.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.h"
#include "fixtures.h"
#include "task_file.h"

using namespace kautham;
using namespace kautham::test;

namespace {

std::string golden(const std::string& name) { return std::string(FLEXTAMP_SOURCE_DIR) + "/test/data/task/" + name; }

// The canonical listing of golden_task.expected: numbers as %g; exact: each number's shortest text
// that reads back as the same double (so equal listings are equal to the last bit).
std::string listing(const TaskFile& task, bool exact = false) {
  auto numbers = [exact](const auto& values) {
    std::string out;
    char buffer[32];
    for (double v : values) {
      out += ' ';
      if (exact) out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
      else out.append(buffer, std::snprintf(buffer, sizeof buffer, "%g", v));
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

// Doubles that a reader or writer short of full precision changes: thirds, pi, float32 values
// (GetPath's rows), the extremes, a subnormal, -0.
TaskFile awkward_task() {
  const std::vector<double> awkward = {0.1, 1.0 / 3, M_PI, -0.0, 1e-300, 4.9406564584124654e-324, 1.7976931348623157e308,
                                       123456789.123456789, -2.5e-7, static_cast<float>(0.250002), 1e16, 1e-5, 100};
  TaskFile task;
  task.name = "kitchen.xml";
  task.objects = {{"can \"A\" & <b>", {0.1, -1.0 / 3, 0.905, 0, 0, 1, M_PI / 3}}};
  task.segments.push_back({"Transit", "", 0, 0, {awkward, std::vector<double>(awkward.rbegin(), awkward.rend())}});
  task.segments.push_back({"Transfer", "can \"A\" & <b>", 1, 14, {awkward}});
  return task;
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

TEST(TaskFile, WrittenWholeAndReadBackToTheLastBit) {
  TempDir dir;
  const TaskFile task = awkward_task();  // names are escaped
  const std::string path = dir.path("task.xml");
  write_task_file(path, task);
  EXPECT_EQ(listing(read_task_file(path), true), listing(task, true));
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
}

// The client (flextamp.taskfile) reads what the core writes, checking it against task_file.rng, and
// writes it again; the core reads that back: equal to the last bit, both ways.
TEST(TaskFile, ThePythonClientReadsWhatTheCoreWritesAndBack) {
  TempDir dir;
  const TaskFile task = awkward_task();
  write_task_file(dir.path("core.xml"), task);
  const std::string script = dir.write("rewrite_task.py", R"(import sys
from flextamp.taskfile import read_task, write_task
objects, segments = read_task(sys.argv[1])
write_task(sys.argv[2], "/a/" + sys.argv[3], objects, segments)
read_task(sys.argv[2])
)");
  const std::string command = "PYTHONPATH=" FLEXTAMP_SOURCE_DIR "/src:$PYTHONPATH " FLEXTAMP_PYTHON " " + script + " " +
                              dir.path("core.xml") + " " + dir.path("client.xml") + " " + task.name;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const TaskFile back = read_task_file(dir.path("client.xml"));
  EXPECT_EQ(back.name, task.name);
  EXPECT_EQ(listing(back, true), listing(task, true));
}

// test/data/task/refused/: the client refuses them too, and the schema all but the infinite numbers
// (xsd:double takes INF and 1e400; test_task_file_schema.py).
TEST(TaskFile, RefusesWhatTheClientRefuses) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(golden("refused"))) {
    if (entry.path().extension() != ".xml") continue;
    ++files;
    try {
      read_task_file(entry.path().string());
      ADD_FAILURE() << entry.path() << ": read";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": line ", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(files, 13);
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
