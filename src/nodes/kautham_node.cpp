// kautham_node: Kautham's ROS 1 services over the motion planning core. Each service translates
// its request, calls the session, and translates back; a failure sets the response to false (-1,
// or empty), logs the reason at ERROR and keeps it for ~GetLastError. The node never dies on a request.
// Parameters: ~planner_time_limit (s; used when the problem sets no _Max Planning Time), ~seed
// (fixes OMPL's random numbers when >= 0), ~log_level (debug, info, warn, error), ~ik_link (the
// link FindIK places when the problem has no <InvKinematic>), ~ik_time (s, default 1).
#include <ompl/util/RandomNumbers.h>
#include <ros/console.h>
#include <ros/ros.h>

#include <cmath>
#include <map>
#include <type_traits>

#include "error.h"
#include "flextamp/AddObstacle.h"
#include "flextamp/AttachObstacle2RobotLink.h"
#include "flextamp/CheckCollision.h"
#include "flextamp/CloseProblem.h"
#include "flextamp/DetachObstacle.h"
#include "flextamp/FindIK.h"
#include "flextamp/GetLastError.h"
#include "flextamp/GetLastPlanComputationTime.h"
#include "flextamp/GetObstaclesNames.h"
#include "flextamp/GetPath.h"
#include "flextamp/ObsPos.h"
#include "flextamp/OpenProblem.h"
#include "flextamp/PathDofNames.h"
#include "flextamp/ProblemOpened.h"
#include "flextamp/RemoveObstacle.h"
#include "flextamp/RobPos.h"
#include "flextamp/SetGoal.h"
#include "flextamp/SetInit.h"
#include "flextamp/SetObsControls.h"
#include "flextamp/SetPlannerByName.h"
#include "flextamp/SetPlannerParameter.h"
#include "flextamp/SetQuery.h"
#include "flextamp/SetRobControls.h"
#include "flextamp/SetRobControlsNoQuery.h"
#include "flextamp/SetRobotsConfig.h"
#include "flextamp/Solve.h"
#include "session.h"

namespace {

template <class T, class = void>
struct has_response : std::false_type {};
template <class T>
struct has_response<T, std::void_t<decltype(std::declval<T&>().response)>> : std::true_type {};

// The failure value of a response: false, -1, or empty.
template <class Response>
void mark_failure(Response& res) {
  if constexpr (has_response<Response>::value) {
    using R = std::decay_t<decltype(res.response)>;
    if constexpr (std::is_same_v<R, uint8_t>) res.response = false;
    else if constexpr (std::is_integral_v<R>) res.response = -1;
    else res.response.clear();
  }
}

std::vector<double> doubles(const std::vector<float>& v, const std::string& what) {
  std::vector<double> out(v.begin(), v.end());
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i])) throw kautham::Error(what + ": value " + std::to_string(i) + " is not a finite number");
  return out;
}

std::vector<float> floats(const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); }

Eigen::Isometry3d pose_from_axis_angle(const std::vector<double>& p) {  // x y z ax ay az angle
  if (p.size() != 7) throw kautham::Error("a pose needs 7 values (x y z ax ay az angle), given " + std::to_string(p.size()));
  Eigen::Vector3d axis(p[3], p[4], p[5]);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p[0], p[1], p[2]));
  if (axis.norm() > 1e-12) t.rotate(Eigen::AngleAxisd(p[6], axis.normalized()));
  else if (std::abs(p[6]) > 1e-12) throw kautham::Error("a pose's rotation axis is zero but its angle is not");
  return t;
}

Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& p) {  // x y z qx qy qz qw
  if (p.size() != 7) throw kautham::Error("a pose needs 7 values (x y z qx qy qz qw), given " + std::to_string(p.size()));
  const Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
  if (q.norm() < 1e-9) throw kautham::Error("a pose's quaternion is zero");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p[0], p[1], p[2]));
  t.rotate(q.normalized());
  return t;
}

class KauthamNode {
 public:
  explicit KauthamNode(ros::NodeHandle& private_nh) : nh_(private_nh) {
    std::string level;
    nh_.param<std::string>("log_level", level, "info");
    const std::map<std::string, ros::console::levels::Level> levels = {
        {"debug", ros::console::levels::Debug}, {"info", ros::console::levels::Info}, {"warn", ros::console::levels::Warn},
        {"error", ros::console::levels::Error}};
    if (levels.count(level) && ros::console::set_logger_level(ROSCONSOLE_DEFAULT_NAME, levels.at(level)))
      ros::console::notifyLoggerLevelsChanged();
    int seed = -1;
    nh_.param("seed", seed, -1);
    if (seed >= 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    advertise();
    ROS_INFO("kautham_node: %zu services under %s", servers_.size(), nh_.getNamespace().c_str());
  }

 private:
  template <class Srv, class Body>
  void serve(const std::string& name, Body body) {
    servers_.push_back(nh_.advertiseService<typename Srv::Request, typename Srv::Response>(
        name, [this, name, body](typename Srv::Request& req, typename Srv::Response& res) {
          try {
            body(req, res);
          } catch (const std::exception& e) {  // kautham::Error, or anything unexpected: the node goes on
            mark_failure(res);
            last_error_ = name + ": " + e.what();
            ROS_ERROR("kautham_node: %s", last_error_.c_str());
          }
          return true;
        }));
  }

  void apply_default_time_limit() {
    double limit = 0;
    nh_.param("planner_time_limit", limit, 0.0);
    if (limit > 0 && !session_.scene().spec().planner_parameters.count("_Max Planning Time"))
      session_.planner().set_parameter("_Max Planning Time", std::to_string(limit));
  }

  void advertise() {
    using namespace flextamp;
    serve<OpenProblem>("OpenProblem", [this](OpenProblem::Request& req, OpenProblem::Response& res) {
      session_.open(req.problem, req.dir);
      apply_default_time_limit();
      ROS_INFO("kautham_node: opened %s (%d robot(s), %d obstacle(s), %d controls)", req.problem.c_str(),
               session_.scene().num_robots(), session_.scene().num_obstacles(), session_.scene().num_controls());
      res.response = true;
    });
    serve<CloseProblem>("CloseProblem", [this](CloseProblem::Request&, CloseProblem::Response&) { session_.close(); });
    serve<ProblemOpened>("ProblemOpened", [this](ProblemOpened::Request&, ProblemOpened::Response& res) { res.response = session_.is_open(); });
    serve<SetPlannerByName>("SetPlannerByName", [this](SetPlannerByName::Request& req, SetPlannerByName::Response& res) {
      session_.planner().set_planner(req.name);
      res.response = true;
    });
    serve<SetPlannerParameter>("SetPlannerParameter", [this](SetPlannerParameter::Request& req, SetPlannerParameter::Response& res) {
      session_.planner().set_parameter(req.parameter, req.value);
      res.response = true;
    });
    serve<SetQuery>("SetQuery", [this](SetQuery::Request& req, SetQuery::Response& res) {
      session_.set_query(doubles(req.init, "init"), doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<SetInit>("SetInit", [this](SetInit::Request& req, SetInit::Response& res) {
      session_.set_init(doubles(req.init, "init"));
      res.response = true;
    });
    serve<SetGoal>("SetGoal", [this](SetGoal::Request& req, SetGoal::Response& res) {
      session_.set_goal(doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<Solve>("Solve", [this](Solve::Request&, Solve::Response& res) {
      const kautham::PlanOutcome& out = session_.solve();
      ROS_INFO("kautham_node: %s", out.message.c_str());
      res.response = true;
    });
    serve<GetPath>("GetPath", [this](GetPath::Request&, GetPath::Response& res) {
      for (const std::vector<double>& row : session_.path_rows()) {
        fVector v;
        v.v = floats(row);
        res.response.push_back(v);
      }
    });
    serve<PathDofNames>("PathDofNames", [this](PathDofNames::Request&, PathDofNames::Response& res) {
      res.dofnames = session_.scene().row_names();
    });
    serve<SetRobotsConfig>("SetRobotsConfig", [this](SetRobotsConfig::Request& req, SetRobotsConfig::Response& res) {
      for (const kautham::RobotState& s : session_.set_robots_config(doubles(req.controls, "controls"))) res.config.push_back(robconf_of(s));
      res.response = true;
    });
    serve<SetRobControls>("SetRobControls", [this](SetRobControls::Request& req, SetRobControls::Response& res) {
      const std::vector<double> init = doubles(req.init, "init"), goal = doubles(req.goal, "goal");
      session_.set_controls(req.controls, &init, &goal);
      res.response = true;
    });
    serve<SetRobControlsNoQuery>("SetRobControlsNoQuery", [this](SetRobControlsNoQuery::Request& req, SetRobControlsNoQuery::Response& res) {
      session_.set_controls(req.controls, nullptr, nullptr);
      res.response = true;
    });
    serve<SetObsControls>("SetObsControls", [this](SetObsControls::Request&, SetObsControls::Response&) {
      session_.scene();
      throw kautham::Error("obstacle control sets are not supported: place obstacles with SetObstaclePos");
    });
    serve<CheckCollision>("CheckCollision", [this](CheckCollision::Request& req, CheckCollision::Response& res) {
      const kautham::CollisionReport c = session_.check(doubles(req.config, "config"));
      res.response = true;
      res.collisionFree = c.free;
      res.msg = c.describe();
      res.collidingRob = c.free ? 0 : static_cast<uint32_t>(c.robot);
      res.collidedObs = c.other;
    });
    serve<ObsPos>("SetObstaclePos", [this](ObsPos::Request& req, ObsPos::Response& res) {
      session_.scene().set_obstacle_pose(session_.obstacle(req.obsname), pose_from_axis_angle(doubles(req.setPos, "setPos")));
      res.getPos = obstacle_pose(req.obsname);
      res.response = true;
    });
    serve<ObsPos>("GetObstaclePos", [this](ObsPos::Request& req, ObsPos::Response& res) {
      res.getPos = obstacle_pose(req.obsname);
      res.response = true;
    });
    serve<RobPos>("SetRobotPos", [this](RobPos::Request& req, RobPos::Response& res) {
      const int r = robot_index(req.index);
      session_.scene().set_robot_home(r, pose_from_quaternion(doubles(req.setPos, "setPos")));
      res.getPos = robot_pose(r);
      res.response = true;
    });
    serve<RobPos>("GetRobotPos", [this](RobPos::Request& req, RobPos::Response& res) {
      res.getPos = robot_pose(robot_index(req.index));
      res.response = true;
    });
    serve<AttachObstacle2RobotLink>("AttachObstacle2RobotLink", [this](AttachObstacle2RobotLink::Request& req, AttachObstacle2RobotLink::Response& res) {
      session_.attach(static_cast<int>(req.robot), static_cast<int>(req.link), req.obs);
      res.response = true;
    });
    serve<DetachObstacle>("DetachObstacle", [this](DetachObstacle::Request& req, DetachObstacle::Response& res) {
      session_.detach(req.obsname);
      res.response = true;
    });
    serve<AddObstacle>("AddObstacle", [this](AddObstacle::Request& req, AddObstacle::Response& res) {
      res.response = session_.scene().add_obstacle(req.obsname, "", req.scale, pose_from_axis_angle(doubles(req.home, "home")));
    });
    serve<RemoveObstacle>("RemoveObstacle", [this](RemoveObstacle::Request& req, RemoveObstacle::Response& res) {
      session_.scene().remove_obstacle(session_.obstacle(req.obsname));
      res.response = true;
    });
    serve<FindIK>("FindIK", [this](FindIK::Request& req, FindIK::Response& res) {
      std::string link;
      double time = 1;
      nh_.param<std::string>("ik_link", link, "");
      nh_.param("ik_time", time, 1.0);
      const kautham::IKResult r = session_.find_ik(robot_index(req.robIndx), pose_from_quaternion(doubles(req.pos, "pos")),
                                                   doubles(req.conf, "conf"), time, link);
      res.conf = floats(r.controls);
      res.response = true;
    });
    serve<GetLastPlanComputationTime>("GetLastPlanComputationTime",
                                      [this](GetLastPlanComputationTime::Request&, GetLastPlanComputationTime::Response& res) {
                                        res.time = session_.last_planning_time();
                                      });
    serve<GetObstaclesNames>("GetObstaclesNames", [this](GetObstaclesNames::Request&, GetObstaclesNames::Response& res) {
      for (int i = 0; i < session_.scene().num_obstacles(); ++i) res.obsnames.push_back(session_.scene().obstacle_name(i));
    });
    serve<GetLastError>("GetLastError", [this](GetLastError::Request&, GetLastError::Response& res) { res.message = last_error_; });
  }

  int robot_index(int64_t index) const {
    if (index < 0 || index >= session_.scene().num_robots())
      throw kautham::Error("no robot " + std::to_string(index) + " (the problem has " + std::to_string(session_.scene().num_robots()) + ")");
    return static_cast<int>(index);
  }

  std::vector<float> obstacle_pose(const std::string& name) const {
    const Eigen::Isometry3d& t = session_.scene().obstacle_pose(session_.obstacle(name));
    const Eigen::AngleAxisd a(t.linear());
    return floats({t.translation().x(), t.translation().y(), t.translation().z(), a.axis().x(), a.axis().y(), a.axis().z(), a.angle()});
  }

  std::vector<float> robot_pose(int r) const {
    std::vector<kautham::RobotState> states = session_.robot_states();
    const std::vector<double> row = session_.scene().row(states);
    size_t offset = 0;
    for (int k = 0; k < r; ++k) offset += 7 + states[k].joints.size();
    return floats(std::vector<double>(row.begin() + offset, row.begin() + offset + 7));
  }

  static flextamp::robconf robconf_of(const kautham::RobotState& s) {
    flextamp::robconf c;
    c.base.position.x = s.root.translation().x();
    c.base.position.y = s.root.translation().y();
    c.base.position.z = s.root.translation().z();
    c.base.orientation.x = s.orientation.x();
    c.base.orientation.y = s.orientation.y();
    c.base.orientation.z = s.orientation.z();
    c.base.orientation.w = s.orientation.w();
    c.joints = floats(s.joints);
    return c;
  }

  ros::NodeHandle& nh_;
  kautham::Session session_;
  std::vector<ros::ServiceServer> servers_;
  std::string last_error_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "kautham_node");
  ros::NodeHandle private_nh("~");
  KauthamNode node(private_nh);
  ros::spin();
  return 0;
}
