// A Kautham problem file read into plain structs: no geometry, no kinematics yet.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace kautham {

struct HomePose {
  double x = 0, y = 0, z = 0;
  double wx = 0, wy = 0, wz = 1, th = 0;  // axis-angle, as pose_from_axis_angle reads it
};

struct Limit {
  double min = 0, max = 0;  // min == max fixes the coordinate
};

struct BodySpec {           // a <Robot> or an <Obstacle>
  std::string urdf;         // resolved path
  std::string name;         // KauthamName, else the URDF's robot name (filled when loaded)
  double scale = 1;
  HomePose home;
  Limit limits[3];          // X, Y, Z in the Home frame
  bool collision_enabled = true;
  std::string ik_link;      // <InvKinematic name=...>
  int line = 0;             // of the element, for messages
};

struct Query {
  std::vector<double> init, goal;  // controls
  std::vector<double> init_obstacles;
};

struct AttachSpec {
  std::string robot, link, obstacle;
};

struct ProblemSpec {
  std::string file, name;
  std::vector<BodySpec> robots, obstacles;
  std::string robot_controls, obstacle_controls;  // resolved paths; empty = default controls
  std::vector<AttachSpec> initial_attachments;
  std::string planner = "omplRRTConnect";
  std::map<std::string, std::string> planner_parameters;
  std::vector<Query> queries;
  std::vector<std::string> search_dirs;           // where relative names were looked up
  // RobotControl/ObstacleControl query form: per control name; turned into vectors once the
  // control file is known.
  std::vector<std::pair<std::string, std::pair<double, double>>> named_robot_controls;
  std::vector<std::string> warnings;              // what was read in a way the user should know of
};

// Reads a problem file. Relative file names are searched in the caller's dirs, then the problem's
// directory, then <problem dir>/../../models/. Throws kautham::Error naming file, line and element.
ProblemSpec read_problem(const std::string& path, const std::vector<std::string>& dirs = {});

// Finds a file along the search path; throws naming what referred to it.
std::string resolve_file(const std::string& name, const std::vector<std::string>& dirs, const std::string& referrer);

}  // namespace kautham
