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
  double min = 0, max = 0;  // world-frame bounds of the base position on one axis
  bool given = false;       // an axis without <Limits> stays at Home
};

struct BodySpec {           // a <Robot> or an <Obstacle>
  std::string urdf;         // resolved path
  std::string name;         // KauthamName, else the URDF's robot name (filled when loaded)
  double scale = 1;
  HomePose home;
  Limit limits[3];          // X, Y, Z in the world frame
  bool collision_enabled = true;
  std::string ik_link;      // <InvKinematic name=...>
  int line = 0;             // of the element, for messages
};

// A control given by name (<RobotControl name init goal>, <ObstacleControl name default>).
struct NamedControl {
  std::string name;  // "robot/control" or "control"
  double init = 0.5, goal = 0.5;
  int line = 0;
};

struct Query {
  std::vector<double> init, goal;   // robot controls
  std::vector<double> init_obstacles;  // obstacle controls (<InitObs>)
  // The RobotControl/ObstacleControl form: turned into the vectors above once the control sets are
  // known (unnamed controls at 0.5).
  std::vector<NamedControl> named_robot_controls, named_obstacle_controls;
};

struct AttachSpec {
  std::string robot, link, obstacle;
};

struct PlannerSpec {      // a <Planner><Parameters>: the name and every <Parameter>
  std::string name;
  std::map<std::string, std::string> parameters;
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
  std::vector<std::string> warnings;              // what was read in a way the user should know of
};

// Reads a problem file. Relative file names are searched in the caller's dirs, then the problem's
// directory, then <problem dir>/../../models/. Throws kautham::Error naming file, line and element.
ProblemSpec read_problem(const std::string& path, const std::vector<std::string>& dirs = {});
// The same from XML text (OpenProblemStream): relative names are searched in the caller's dirs,
// then the current directory and its ../../models/.
ProblemSpec read_problem_text(const std::string& xml, const std::vector<std::string>& dirs = {});

// A <Planner> element (alone, or within a <Problem>) from XML text, or from the file it names.
PlannerSpec read_planner(const std::string& file_or_xml, const std::vector<std::string>& dirs);

// Finds a file along the search path (package://PKG/path as PKG/path, then path, in each folder,
// then in the package PKG on ROS_PACKAGE_PATH); throws naming what referred to it.
std::string resolve_file(const std::string& name, const std::vector<std::string>& dirs, const std::string& referrer);

}  // namespace kautham
