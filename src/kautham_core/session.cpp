#include "session.h"

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "error.h"
#include "grasp.h"
#include "motion_validator.h"
#include "problem.h"
#include "xml_input.h"

namespace kautham {

namespace {
// A client takes one per search step; a bound keeps a runaway one from exhausting memory.
constexpr size_t kMaxCheckpoints = 100000;
}  // namespace

void Session::set_seed(unsigned long seed) { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed)); }

void Session::open(const std::string& problem, const std::vector<std::string>& dirs) { open(read_problem(problem, dirs)); }

void Session::open(ProblemSpec problem) {
  close();
  auto scene = std::make_unique<Scene>(std::move(problem));
  auto planner = std::make_unique<MotionPlanner>(*scene);
  scene_ = std::move(scene);
  planner_ = std::move(planner);
  warnings_ = scene_->spec().warnings;
  std::vector<double> start(scene_->num_controls(), 0.5);
  if (const Query* q = scene_->robot_query()) {
    init_ = q->init;
    goal_ = q->goal;
    start = q->init;
  }
  move_robots(start);
}

void Session::close() {
  checkpoints_.clear();
  planner_.reset();
  scene_.reset();
  init_.clear();
  goal_.clear();
  current_.clear();
  current_states_.clear();
  solved_ = false;
}

std::vector<std::string> Session::take_warnings() {
  std::vector<std::string> out = std::exchange(warnings_, {});
  if (planner_)
    for (std::string& w : planner_->take_warnings()) out.push_back(std::move(w));
  return out;
}

const Scene& Session::scene() const {
  if (!scene_) throw Error("no problem is open");
  return *scene_;
}

Scene& Session::mutable_scene() {
  scene();
  return *scene_;
}

const MotionPlanner& Session::planner() const {
  scene();
  return *planner_;
}

// The geometry changed: the solution and what an incremental planner kept no longer hold.
void Session::scene_changed() {
  solved_ = false;
  planner_->reset();
}

void Session::move_robots(std::vector<double> controls) {
  current_ = std::move(controls);
  scene_->states_from_controls(current_.data(), current_states_);
  scene_->set_configuration(current_states_);
}

void Session::set_planner(const std::string& name) {
  scene();
  planner_->set_planner(name);
  solved_ = false;
}

void Session::set_parameter(const std::string& name, const std::string& value) {
  scene();
  planner_->set_parameter(name, value);
  solved_ = false;
}

void Session::set_planner(const PlannerSpec& spec) {
  scene();
  planner_->set_planner(spec.name);
  for (const auto& [name, value] : spec.parameters) planner_->set_parameter(name, value);
  solved_ = false;
}

void Session::clear_planner_data() {
  scene();
  planner_->reset();
  solved_ = false;
}

void Session::check_controls(const std::vector<double>& c, const std::string& what) const { check_values(c, scene().controls(), what); }

void Session::check_values(const std::vector<double>& c, const ControlSet& controls, const std::string& what) const {
  if (static_cast<int>(c.size()) != controls.size())
    throw Error(what + " has " + std::to_string(c.size()) + " values; the control set " +
                (controls.file().empty() ? std::string("(default controls)") : controls.file()) + " has " + std::to_string(controls.size()) +
                " controls");
  for (size_t i = 0; i < c.size(); ++i)
    if (!(c[i] >= 0 && c[i] <= 1))
      throw Error(what + ": control " + std::to_string(i) + " (" + controls.names()[i] + ") is " + std::to_string(c[i]) +
                  ", expected a value in [0, 1]");
}

// A query end: checked, and refused when it collides.
std::vector<double> Session::free_end(const std::vector<double>& controls, const std::string& what) const {
  check_controls(controls, what);
  const CollisionReport c = scene().check(controls.data());
  if (!c.free) throw Error(what + " configuration is in collision: " + c.describe());
  return controls;
}

void Session::set_init(const std::vector<double>& init) {
  init_ = free_end(init, "init");
  solved_ = false;
}

void Session::set_goal(const std::vector<double>& goal) {
  goal_ = free_end(goal, "goal");
  solved_ = false;
}

void Session::set_query(const std::vector<double>& init, const std::vector<double>& goal) {
  std::vector<double> checked_init = free_end(init, "init"), checked_goal = free_end(goal, "goal");
  init_ = std::move(checked_init);
  goal_ = std::move(checked_goal);
  solved_ = false;
}

const PlanOutcome& Session::solve(const std::function<bool()>& stopped) {
  scene();
  if (solved_) return solution_;
  if (init_.empty() || goal_.empty()) throw Error("no query is set");
  PlanOutcome out = planner_->solve(init_, goal_, stopped);
  last_planning_time_ = out.planning_time;
  if (!out.solved) throw Error(out.message);
  solution_ = std::move(out);
  solved_ = true;
  return solution_;
}

std::vector<std::vector<double>> Session::path_rows(const std::function<bool()>& stopped) {
  const PlanOutcome& out = solve(stopped);
  std::vector<std::vector<double>> rows;
  std::vector<RobotState> states;
  for (const std::vector<double>& c : out.controls) {
    scene_->states_from_controls(c.data(), states);
    rows.push_back(scene_->row(states));
  }
  return rows;
}

void Session::use_controls(const ControlSet& controls, const std::vector<double>* init, const std::vector<double>* goal) {
  Scene& s = mutable_scene();
  for (std::string& w : s.parametrisation().mimic_conflicts(controls)) warnings_.push_back(std::move(w));
  s.set_controls(controls);
  planner_->reset();
  init_.clear();
  goal_.clear();
  solved_ = false;
  move_robots(s.parametrisation().controls_for(current_states_));
  if (init && goal) set_query(*init, *goal);
}

ControlSet Session::robot_controls_file(const std::string& file) const {
  return scene().parametrisation().read_controls(resolve_file(file, scene().spec().search_dirs, "controls"));
}

ControlSet Session::robot_controls_text(const std::string& xml) const { return scene().parametrisation().parse_controls(xml); }

ControlSet Session::obstacle_controls_file(const std::string& file) const {
  return scene().obstacle_parametrisation().read_controls(resolve_file(file, scene().spec().search_dirs, "obstacle controls"));
}

ControlSet Session::obstacle_controls_text(const std::string& xml) const { return scene().obstacle_parametrisation().parse_controls(xml); }

void Session::use_default_controls(const std::vector<double>& init, const std::vector<double>& goal) {
  use_controls(scene().parametrisation().default_controls(), &init, &goal);
}

void Session::use_obstacle_controls(const ControlSet& controls, const std::vector<double>* values) {
  Scene& s = mutable_scene();
  const std::vector<double> placed = values ? *values : std::vector<double>(controls.size(), 0.5);
  check_values(placed, controls, "obstacle controls");
  s.set_obstacle_controls(controls);
  s.place_obstacles(placed);
  scene_changed();
}

void Session::set_obstacle_controls(const std::vector<double>& values) {
  check_values(values, scene().obstacle_controls(), "obstacle controls");
  mutable_scene().place_obstacles(values);
  scene_changed();
}

int Session::obstacle(const std::string& name) const {
  const int i = scene().obstacle_index(name);
  if (i < 0) {
    std::string known;
    for (int k = 0; k < scene().num_obstacles(); ++k) known += (known.empty() ? "" : ", ") + scene().obstacle_name(k);
    throw Error("unknown obstacle '" + excerpt(name) + "' (known: " + known + ")");
  }
  return i;
}

int Session::robot(long long index) const {
  const int n = scene().num_robots();
  if (index < 0 || index >= n) throw Error("no robot " + std::to_string(index) + " (the problem has " + std::to_string(n) + ")");
  return static_cast<int>(index);
}

int Session::link(int r, long long index) const {
  const long long n = static_cast<long long>(scene().robot(r).links.size());
  if (index < 0 || index >= n)
    throw Error("no link " + std::to_string(index) + " in robot " + scene().robot_name(r) + " (it has " + std::to_string(n) + " links)");
  return static_cast<int>(index);
}

int Session::link(int r, const std::string& name) const {
  const int by_name = scene().robot(r).link_index(name);
  if (by_name >= 0) return by_name;
  if (!name.empty() && name.size() < 12 && std::all_of(name.begin(), name.end(), ::isdigit)) return link(r, std::stoll(name));
  std::string links;
  for (size_t l = 0; l < scene().robot(r).links.size(); ++l) links += (l ? ", " : "") + std::to_string(l) + " " + scene().robot(r).links[l].name;
  throw Error("robot " + scene().robot_name(r) + " has no link '" + excerpt(name) + "' (its links, by index: " + links + ")");
}

void Session::set_obstacle_pose(const std::string& name, const Eigen::Isometry3d& pose) {
  mutable_scene().set_obstacle_pose(obstacle(name), pose);
  scene_changed();
}

Eigen::Isometry3d Session::obstacle_pose(const std::string& name) const { return scene().obstacle_pose(obstacle(name)); }

int Session::add_obstacle(const std::string& urdf, double scale, const Eigen::Isometry3d& pose, const std::string& name) {
  const int index = mutable_scene().add_obstacle(urdf, name, scale, pose);
  scene_changed();
  return index;
}

void Session::remove_obstacle(const std::string& name) {
  mutable_scene().remove_obstacle(obstacle(name));
  scene_changed();
}

void Session::attach(int r, int l, const std::string& name) {
  const int o = obstacle(name);
  mutable_scene().attach(robot(r), link(robot(r), l), o);
  scene_changed();
}

void Session::detach(const std::string& name) {
  mutable_scene().detach(obstacle(name));
  scene_changed();
}

int Session::checkpoint() {
  const Scene& s = scene();
  if (checkpoints_.size() >= kMaxCheckpoints)
    throw Error("too many checkpoints (" + std::to_string(kMaxCheckpoints) + "): open the problem again to drop them");
  Checkpoint c{s.controls(), s.obstacle_controls(), {}, init_, goal_, current_, s.obstacle_placements()};
  for (int r = 0; r < s.num_robots(); ++r) c.homes.push_back(s.robot_home(r));
  checkpoints_.push_back(std::move(c));
  return static_cast<int>(checkpoints_.size()) - 1;
}

void Session::rollback(int id) {
  Scene& s = mutable_scene();
  if (id < 0 || id >= static_cast<int>(checkpoints_.size()))
    throw Error("no checkpoint " + std::to_string(id) + " (" +
                (checkpoints_.empty() ? std::string("none taken since the problem was opened") : "ids 0 to " + std::to_string(checkpoints_.size() - 1)) + ")");
  const Checkpoint& c = checkpoints_[id];
  s.restore_obstacles(c.obstacles);  // first: it alone can refuse
  s.set_controls(c.controls);
  s.set_obstacle_controls(c.obstacle_controls);
  for (int r = 0; r < s.num_robots(); ++r) s.set_robot_home(r, c.homes[r]);
  move_robots(c.current);
  init_ = c.init;
  goal_ = c.goal;
  scene_changed();
}

void Session::set_robot_home(int r, const Eigen::Isometry3d& home) {
  mutable_scene().set_robot_home(robot(r), home);
  move_robots(current_);  // the same controls, from the new Home
  scene_changed();
}

// Controls, or a whole row: a row is told by its length (and wins when both lengths agree only if
// it is not a valid control vector).
std::vector<RobotState> Session::states_of(const std::vector<double>& values, const std::string& what) const {
  const Scene& s = scene();
  if (values.size() == s.row_names().size() && static_cast<int>(values.size()) != s.num_controls()) return row_states(values);
  check_controls(values, what);
  return s.states_at(values);
}

std::vector<RobotState> Session::row_states(const std::vector<double>& row) const {
  for (size_t i = 0; i < row.size(); ++i)
    if (!std::isfinite(row[i])) throw Error("value " + std::to_string(i) + " of the row is not a finite number");
  std::vector<RobotState> states = scene().states_from_row(row);
  scene().parametrisation().follow_mimics(states);  // the URDF's mimic wins over a row's follower value
  scene().parametrisation().check_within_limits(states);
  return states;
}

std::vector<RobotState> Session::set_robots_config(const std::vector<double>& values) {
  const Scene& s = scene();
  if (values.size() == s.row_names().size() && static_cast<int>(values.size()) != s.num_controls()) {
    // A whole configuration: the robots go exactly there; current_ holds its nearest controls.
    current_states_ = row_states(values);
    current_ = s.parametrisation().controls_for(current_states_);
    scene_->set_configuration(current_states_);
  } else {
    check_controls(values, "controls");
    move_robots(values);
  }
  return current_states_;
}

CollisionReport Session::check(const std::vector<double>& values) const { return scene().check_states(states_of(values, "config")); }

bool Session::connects(const std::vector<double>& from, const std::vector<double>& to) const {
  check_controls(from, "sample1");
  check_controls(to, "sample2");
  if (!scene().check(from.data()).free) return false;  // the motion check takes its start as free
  return first_collision_on_segment(scene(), from.data(), to.data(), planner().resolution(), false) < 0;
}

std::vector<Eigen::Isometry3d> Session::link_poses(int r, const std::vector<double>& values) const {
  const std::vector<RobotState> states = values.empty() ? current_states_ : states_of(values, "config");
  std::vector<Eigen::Isometry3d> poses;
  scene().robot(r).forward(states[r].root, states[r].joints.data(), poses);
  return poses;
}

Eigen::Isometry3d Session::link_pose(int r, int l, const std::vector<double>& values) const {
  const int checked_robot = robot(r), checked_link = link(checked_robot, l);
  return link_poses(checked_robot, values)[checked_link];
}

double Session::gripper_gap(int r, int l, const std::string& obstacle_name, const std::vector<double>& values) const {
  const int checked_robot = robot(r), checked_link = link(checked_robot, l), checked_obstacle = obstacle(obstacle_name);
  return kautham::gripper_gap(scene(), checked_robot, checked_link, checked_obstacle, link_poses(checked_robot, values));
}

ShapeSet Session::shapes(long long r, const std::string& name, const std::vector<double>& values) const {
  if (r < 0) return obstacle_shapes(scene(), obstacle(name));
  const int checked_robot = robot(r), checked_link = link(checked_robot, name);
  return link_shapes(scene(), checked_robot, checked_link, link_poses(checked_robot, values));
}

int Session::ik_link(int r) const {
  const RobotModel& model = scene().robot(robot(r));
  const int named = model.link_index(scene().spec().robots[r].ik_link);
  if (named >= 0) return named;
  // Depth of each link in moving joints, and how deep its subtree goes.
  const int n = static_cast<int>(model.links.size());
  std::vector<int> below(n, 0);
  for (auto it = model.order.rbegin(); it != model.order.rend(); ++it) {
    const Link& l = model.links[*it];
    if (l.parent >= 0) below[l.parent] = std::max(below[l.parent], below[*it] + (l.type != JointType::Fixed));
  }
  // Down the deepest branch, until it ends or splits into branches as deep as each other (fingers).
  int tip = 0;
  for (;;) {
    std::vector<int> deepest;
    for (int c = 0; c < n; ++c)
      if (model.links[c].parent == tip && below[c] + (model.links[c].type != JointType::Fixed) == below[tip] && below[tip] > 0)
        deepest.push_back(c);
    if (deepest.size() != 1) return tip;
    tip = deepest[0];
  }
}

IKResult Session::find_ik(int r, int l, const Eigen::Isometry3d& target, const std::vector<double>& seed, double time_budget) const {
  const Scene& s = scene();
  IKRequest request;
  request.robot = robot(r);
  request.link = l < 0 ? ik_link(request.robot) : link(request.robot, l);
  if (!seed.empty()) check_controls(seed, "IK seed");
  request.target = target;
  request.seed = seed.empty() ? current_ : seed;
  request.time_budget = time_budget;
  IKResult result = solve_ik(s, request);
  if (!result.found) throw Error("no IK solution for link " + s.robot(request.robot).links[request.link].name + ": " + result.message);
  return result;
}

}  // namespace kautham
