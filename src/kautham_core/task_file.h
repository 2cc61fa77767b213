// The task file the TAMP client writes (Kautham's format): the objects' initial poses, then
// Transit and Transfer segments of GetPath rows. The core's one reader and writer of it; its schema
// is src/flextamp/task_file.rng, and the client's reader and writer (flextamp/taskfile.py) read
// back what these write to the last bit, and the other way round.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace kautham {

struct TaskSegment {
  std::string kind;                     // "Transit" or "Transfer"
  std::string object;                   // Transfer: the obstacle carried
  int robot = 0, link = 0;              // Transfer: who carries it, by which link
  std::vector<std::vector<double>> rows;
};

struct TaskFile {
  std::string name;                     // the problem file's name
  std::vector<std::pair<std::string, std::array<double, 7>>> objects;  // x y z ax ay az angle
  std::vector<TaskSegment> segments;
};

// Throws kautham::Error naming the file, the line and what was expected.
TaskFile read_task_file(const std::string& path);
// Written whole: a temporary file beside it, then renamed. Numbers in their shortest form that
// reads back as the same double.
void write_task_file(const std::string& path, const TaskFile& task);

}  // namespace kautham
