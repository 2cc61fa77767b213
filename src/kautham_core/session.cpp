#include "session.h"

#include <cmath>

#include "error.h"
#include "problem.h"

namespace kautham {

void Session::open(const std::string& problem, const std::vector<std::string>& dirs) {
  close();
  auto scene = std::make_unique<Scene>(read_problem(problem, dirs));
  auto planner = std::make_unique<MotionPlanner>(*scene);
  scene_ = std::move(scene);
  planner_ = std::move(planner);
  current_.assign(scene_->num_controls(), 0.5);
  if (!scene_->spec().queries.empty()) {
    const Query& q = scene_->spec().queries[0];
    init_ = q.init;
    goal_ = q.goal;
    current_ = q.init;
  }
  scene_->states_from_controls(current_.data(), current_states_);
}

void Session::close() {
  planner_.reset();
  scene_.reset();
  init_.clear();
  goal_.clear();
  current_.clear();
  current_states_.clear();
  solved_ = false;
}

Scene& Session::scene() const {
  if (!scene_) throw Error("no problem is open: call OpenProblem first");
  return *scene_;
}

MotionPlanner& Session::planner() const {
  scene();
  return *planner_;
}

void Session::check_controls(const std::vector<double>& c, const std::string& what) const {
  const Scene& s = scene();
  if (static_cast<int>(c.size()) != s.num_controls())
    throw Error(what + " has " + std::to_string(c.size()) + " values; the control set " +
                (s.controls().file().empty() ? std::string("(default controls)") : s.controls().file()) + " has " +
                std::to_string(s.num_controls()) + " controls");
  for (size_t i = 0; i < c.size(); ++i)
    if (!(c[i] >= 0 && c[i] <= 1))
      throw Error(what + ": control " + std::to_string(i) + " (" + s.controls().names()[i] + ") is " + std::to_string(c[i]) +
                  ", expected a value in [0, 1]");
}

// A query end: checked, and refused when it collides.
std::vector<double> Session::free_end(const std::vector<double>& controls, const std::string& what) {
  check_controls(controls, what);
  const CollisionReport c = scene().check(controls.data());
  if (!c.free) throw Error(what + " configuration is in collision: " + c.describe());
  return controls;
}

void Session::set_init(const std::vector<double>& init) {
  init_ = free_end(init, "init");
  invalidate();
}

void Session::set_goal(const std::vector<double>& goal) {
  goal_ = free_end(goal, "goal");
  invalidate();
}

void Session::set_query(const std::vector<double>& init, const std::vector<double>& goal) {
  check_controls(init, "init");
  check_controls(goal, "goal");
  set_init(init);
  set_goal(goal);
}

const PlanOutcome& Session::solve() {
  if (solved_) return solution_;
  if (init_.empty() || goal_.empty()) throw Error("no query: call SetQuery first");
  PlanOutcome out = planner().solve(init_, goal_);
  last_planning_time_ = out.planning_time;
  if (!out.solved) throw Error(out.message);
  solution_ = std::move(out);
  solved_ = true;
  return solution_;
}

std::vector<std::vector<double>> Session::path_rows() {
  const PlanOutcome& out = solve();
  std::vector<std::vector<double>> rows;
  std::vector<RobotState> states;
  for (const std::vector<double>& c : out.controls) {
    scene_->states_from_controls(c.data(), states);
    rows.push_back(scene_->row(states));
  }
  return rows;
}

void Session::set_controls(const std::string& file, const std::vector<double>* init, const std::vector<double>* goal) {
  Scene& s = scene();
  const std::string path = resolve_file(file, s.spec().search_dirs, "controls");
  s.set_controls_file(path);
  planner().reset();
  init_.clear();
  goal_.clear();
  invalidate();
  // The robots stay where they are, expressed in the new controls.
  const Eigen::VectorXd c = s.controls().controls_for(s.parameters_from_states(current_states_));
  current_.assign(c.data(), c.data() + c.size());
  if (init && goal) set_query(*init, *goal);
}

CollisionReport Session::check(const std::vector<double>& values) {
  Scene& s = scene();
  if (values.size() == s.row_names().size() && static_cast<int>(values.size()) != s.num_controls()) return s.check_states(s.states_from_row(values));
  check_controls(values, "config");
  return s.check(values.data());
}

std::vector<RobotState> Session::set_robots_config(const std::vector<double>& values) {
  Scene& s = scene();
  if (values.size() == s.row_names().size() && static_cast<int>(values.size()) != s.num_controls()) {
    // A whole configuration: the robots go exactly there; current_ holds its nearest controls.
    current_states_ = s.states_from_row(values);
    const Eigen::VectorXd c = s.controls().controls_for(s.parameters_from_states(current_states_));
    current_.assign(c.data(), c.data() + c.size());
    s.check_states(current_states_);
  } else {
    check_controls(values, "controls");
    current_ = values;
    s.states_from_controls(current_.data(), current_states_);
    s.check(current_.data());
  }
  invalidate();
  return current_states_;
}

int Session::obstacle(const std::string& name) const {
  const int i = scene().obstacle_index(name);
  if (i < 0) {
    std::string known;
    for (int k = 0; k < scene().num_obstacles(); ++k) known += (known.empty() ? "" : ", ") + scene().obstacle_name(k);
    throw Error("unknown obstacle '" + name + "' (known: " + known + ")");
  }
  return i;
}

void Session::attach(int robot, int link, const std::string& name) {
  Scene& s = scene();
  if (robot < 0 || robot >= s.num_robots()) throw Error("no robot " + std::to_string(robot) + " (the problem has " + std::to_string(s.num_robots()) + ")");
  if (link < 0 || link >= static_cast<int>(s.robot(robot).links.size()))
    throw Error("no link " + std::to_string(link) + " in robot " + s.robot_name(robot) + " (it has " + std::to_string(s.robot(robot).links.size()) + " links)");
  const int o = obstacle(name);
  s.check_states(current_states_);  // attach where the robots are now
  s.attach(robot, link, o);
  invalidate();
}

void Session::detach(const std::string& name) {
  const int o = obstacle(name);
  scene().check_states(current_states_);
  scene().detach(o);
  invalidate();
}

IKResult Session::find_ik(int robot, const Eigen::Isometry3d& target, const std::vector<double>& seed, double time_budget,
                          const std::string& link) {
  Scene& s = scene();
  if (robot < 0 || robot >= s.num_robots()) throw Error("no robot " + std::to_string(robot));
  if (!seed.empty()) check_controls(seed, "IK seed");
  const std::string& name = link.empty() ? s.spec().robots[robot].ik_link : link;
  if (name.empty()) throw Error("robot " + s.robot_name(robot) + " has no IK link: give <InvKinematic name=\"LINK\"/> in the problem or set ~ik_link");
  IKRequest request;
  request.robot = robot;
  request.link = s.robot(robot).link_index(name);
  if (request.link < 0) throw Error("IK link '" + name + "' is not a link of robot " + s.robot_name(robot));
  request.target = target;
  request.seed = seed.empty() ? current_ : seed;
  request.time_budget = time_budget;
  IKResult r = solve_ik(s, request);
  if (!r.found) throw Error("FindIK: " + r.message);
  return r;
}

}  // namespace kautham
