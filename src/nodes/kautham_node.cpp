// kautham_node: Kautham's ROS 1 services over the motion planning core. Each service translates
// its request, calls the session, and translates back; a failure sets the response to false (-1,
// or empty), logs the reason at ERROR and keeps it for ~GetLastError. The node never dies on a request.
// Parameters: ~planner_time_limit (s; used when the problem sets no _Max Planning Time), ~seed
// (fixes OMPL's random numbers, process-wide, when >= 0), ~log_level (debug, info, warn, error),
// ~ik_time (s, default 1), ~publish_rate (Hz of joint states and base tf, default 10). What RViz
// shows is published by ScenePublisher after every service that changes the scene or the robots.
#include <ros/console.h>
#include <ros/ros.h>

#include <cmath>
#include <map>
#include <set>
#include <type_traits>

#include "error.h"
#include "flextamp/AddObstacle.h"
#include "flextamp/AddRobot.h"
#include "flextamp/ClearSampleSet.h"
#include "flextamp/Connect.h"
#include "flextamp/GetNumEdges.h"
#include "flextamp/GetNumVertices.h"
#include "flextamp/LoadObstacles.h"
#include "flextamp/LoadRobots.h"
#include "flextamp/OpenProblemStream.h"
#include "flextamp/RemoveRobot.h"
#include "flextamp/SetDefaultRobControls.h"
#include "flextamp/SetFixedObsControls.h"
#include "flextamp/SetInitObs.h"
#include "flextamp/SetObstaclesConfig.h"
#include "flextamp/SetPlanner.h"
#include "flextamp/VisualizeScene.h"
#include "flextamp/AttachObstacle2RobotLink.h"
#include "flextamp/CheckCollision.h"
#include "flextamp/CloseProblem.h"
#include "flextamp/DetachObstacle.h"
#include "flextamp/FindIK.h"
#include "flextamp/FindLinkIK.h"
#include "flextamp/GetLastError.h"
#include "flextamp/GetLastPlanComputationTime.h"
#include "flextamp/GetLinkPose.h"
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
#include "pose.h"
#include "scene_publisher.h"
#include "session.h"

namespace {

template <class T, class = void>
struct has_response : std::false_type {};
template <class T>
struct has_response<T, std::void_t<decltype(std::declval<T&>().response)>> : std::true_type {};

template <class T, class = void>
struct has_message : std::false_type {};
template <class T>
struct has_message<T, std::void_t<decltype(std::declval<T&>().message)>> : std::true_type {};

// The failure value of a response: false, -1, or empty; and the reason, where it has a message.
template <class Response>
void mark_failure(Response& res, const std::string& reason) {
  if constexpr (has_message<Response>::value) res.message = reason;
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

template <class Values>
std::vector<float> floats(const Values& v) { return std::vector<float>(std::begin(v), std::end(v)); }

// The services after which the scene markers, joint states and base tf are published again.
const std::set<std::string> kChangesWhatRVizShows = {
    "OpenProblem", "OpenProblemStream", "CloseProblem", "SetRobotsConfig", "SetObsControls", "SetObsControlsStream",
    "SetInitObs", "SetObstaclesConfig", "SetFixedObsControls", "SetObstaclePos", "SetRobotPos", "AttachObstacle2RobotLink",
    "DetachObstacle", "AddObstacle", "LoadObstacles", "RemoveObstacle", "VisualizeScene"};

class KauthamNode {
 public:
  explicit KauthamNode(ros::NodeHandle& private_nh) : nh_(private_nh), publisher_(private_nh, session_) {
    std::string level;
    nh_.param<std::string>("log_level", level, "info");
    const std::map<std::string, ros::console::levels::Level> levels = {
        {"debug", ros::console::levels::Debug}, {"info", ros::console::levels::Info}, {"warn", ros::console::levels::Warn},
        {"error", ros::console::levels::Error}};
    if (levels.count(level) && ros::console::set_logger_level(ROSCONSOLE_DEFAULT_NAME, levels.at(level)))
      ros::console::notifyLoggerLevelsChanged();
    int seed = -1;
    nh_.param("seed", seed, -1);
    if (seed >= 0) kautham::Session::set_seed(static_cast<unsigned long>(seed));
    advertise();
    ROS_INFO("kautham_node: %zu services under %s", servers_.size(), nh_.getNamespace().c_str());
  }

 private:
  template <class Srv, class Body>
  void serve(const std::string& name, Body body) {
    const bool republish = kChangesWhatRVizShows.count(name) > 0;
    servers_.push_back(nh_.advertiseService<typename Srv::Request, typename Srv::Response>(
        name, [this, name, body, republish](typename Srv::Request& req, typename Srv::Response& res) {
          try {
            body(req, res);
          } catch (const std::exception& e) {  // kautham::Error, or anything unexpected: the node goes on
            last_error_ = name + ": " + e.what();
            mark_failure(res, last_error_);
            ROS_ERROR("kautham_node: %s", last_error_.c_str());
          }
          for (const std::string& warning : session_.take_warnings()) ROS_WARN("kautham_node: %s: %s", name.c_str(), warning.c_str());
          if (republish) publisher_.publish();  // after a failure too: a failed LoadObstacles may have added some
          return true;
        }));
  }

  // Refused with the reason, as every failure is.
  template <class Srv>
  void refuse(const std::string& name, const std::string& why = "a problem's robots are fixed when it opens: give them in the problem file") {
    serve<Srv>(name, [why](typename Srv::Request&, typename Srv::Response&) { throw kautham::Error("not supported: " + why); });
  }

  void opened() {
    apply_default_time_limit();
    publisher_.opened();
    ROS_INFO("kautham_node: opened %s (%d robot(s), %d obstacle(s), %d controls)", session_.scene().spec().file.c_str(),
             session_.scene().num_robots(), session_.scene().num_obstacles(), session_.scene().num_controls());
  }

  void apply_default_time_limit() {
    double limit = 0;
    nh_.param("planner_time_limit", limit, 0.0);
    if (limit > 0 && !session_.scene().spec().planner_parameters.count("_Max Planning Time"))
      session_.set_parameter("_Max Planning Time", std::to_string(limit));
  }

  void advertise() {
    using namespace flextamp;
    serve<OpenProblem>("OpenProblem", [this](OpenProblem::Request& req, OpenProblem::Response& res) {
      session_.open(kautham::read_problem(req.problem, req.dir));
      opened();
      res.response = true;
    });
    serve<OpenProblemStream>("OpenProblemStream", [this](OpenProblemStream::Request& req, OpenProblemStream::Response& res) {
      session_.open(kautham::read_problem_text(req.problem, {}));
      opened();
      res.response = true;
    });
    serve<CloseProblem>("CloseProblem", [this](CloseProblem::Request&, CloseProblem::Response&) { session_.close(); });
    serve<ProblemOpened>("ProblemOpened", [this](ProblemOpened::Request&, ProblemOpened::Response& res) { res.response = session_.is_open(); });
    serve<SetPlannerByName>("SetPlannerByName", [this](SetPlannerByName::Request& req, SetPlannerByName::Response& res) {
      session_.set_planner(req.name);
      res.response = true;
    });
    serve<SetPlannerParameter>("SetPlannerParameter", [this](SetPlannerParameter::Request& req, SetPlannerParameter::Response& res) {
      session_.set_parameter(req.parameter, req.value);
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
      session_.use_controls(session_.robot_controls_file(req.controls), &init, &goal);
      res.response = true;
    });
    serve<SetRobControlsNoQuery>("SetRobControlsNoQuery", [this](SetRobControlsNoQuery::Request& req, SetRobControlsNoQuery::Response& res) {
      session_.use_controls(session_.robot_controls_file(req.controls), nullptr, nullptr);
      res.response = true;
    });
    serve<SetRobControls>("SetRobControlsStream", [this](SetRobControls::Request& req, SetRobControls::Response& res) {
      const std::vector<double> init = doubles(req.init, "init"), goal = doubles(req.goal, "goal");
      session_.use_controls(session_.robot_controls_text(req.controls), &init, &goal);
      res.response = true;
    });
    serve<SetDefaultRobControls>("SetDefaultRobControls", [this](SetDefaultRobControls::Request& req, SetDefaultRobControls::Response& res) {
      session_.use_default_controls(doubles(req.init, "init"), doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<SetObsControls>("SetObsControls", [this](SetObsControls::Request& req, SetObsControls::Response& res) {
      const std::vector<double> values = doubles(req.initObs, "initObs");
      session_.use_obstacle_controls(session_.obstacle_controls_file(req.controls), values.empty() ? nullptr : &values);
      res.response = true;
    });
    serve<SetObsControls>("SetObsControlsStream", [this](SetObsControls::Request& req, SetObsControls::Response& res) {
      const std::vector<double> values = doubles(req.initObs, "initObs");
      session_.use_obstacle_controls(session_.obstacle_controls_text(req.controls), values.empty() ? nullptr : &values);
      res.response = true;
    });
    serve<SetInitObs>("SetInitObs", [this](SetInitObs::Request& req, SetInitObs::Response& res) {
      session_.set_obstacle_controls(doubles(req.initObs, "initObs"));
      res.response = true;
    });
    serve<SetObstaclesConfig>("SetObstaclesConfig", [this](SetObstaclesConfig::Request& req, SetObstaclesConfig::Response& res) {
      session_.set_obstacle_controls(doubles(req.config, "config"));
      res.response = true;
    });
    serve<SetFixedObsControls>("SetFixedObsControls", [this](SetFixedObsControls::Request&, SetFixedObsControls::Response& res) {
      session_.use_obstacle_controls(session_.scene().obstacle_parametrisation().no_controls(), nullptr);
      res.response = true;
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
      session_.set_obstacle_pose(req.obsname, kautham::pose_from_axis_angle(doubles(req.setPos, "setPos"), "setPos"));
      res.getPos = floats(kautham::axis_angle_of(session_.obstacle_pose(req.obsname)));
      res.response = true;
    });
    serve<ObsPos>("GetObstaclePos", [this](ObsPos::Request& req, ObsPos::Response& res) {
      res.getPos = floats(kautham::axis_angle_of(session_.obstacle_pose(req.obsname)));
      res.response = true;
    });
    serve<RobPos>("SetRobotPos", [this](RobPos::Request& req, RobPos::Response& res) {
      const int r = session_.robot(req.index);
      session_.set_robot_home(r, kautham::pose_from_quaternion(doubles(req.setPos, "setPos"), "setPos"));
      res.getPos = robot_pose(r);
      res.response = true;
    });
    serve<RobPos>("GetRobotPos", [this](RobPos::Request& req, RobPos::Response& res) {
      res.getPos = robot_pose(session_.robot(req.index));
      res.response = true;
    });
    serve<RobPos>("GetRobotHomePos", [this](RobPos::Request& req, RobPos::Response& res) {
      res.getPos = floats(kautham::quaternion_of(session_.scene().robot_home(session_.robot(req.index))));
      res.response = true;
    });
    serve<AttachObstacle2RobotLink>("AttachObstacle2RobotLink", [this](AttachObstacle2RobotLink::Request& req, AttachObstacle2RobotLink::Response& res) {
      const int robot = session_.robot(req.robot);
      session_.attach(robot, session_.link(robot, static_cast<long long>(req.link)), req.obs);
      res.response = true;
    });
    serve<DetachObstacle>("DetachObstacle", [this](DetachObstacle::Request& req, DetachObstacle::Response& res) {
      session_.detach(req.obsname);
      res.response = true;
    });
    serve<AddObstacle>("AddObstacle", [this](AddObstacle::Request& req, AddObstacle::Response& res) {
      res.response = session_.add_obstacle(req.obsname, req.scale, kautham::pose_from_axis_angle(doubles(req.home, "home"), "home"));
    });
    serve<LoadObstacles>("LoadObstacles", [this](LoadObstacles::Request& req, LoadObstacles::Response& res) {
      if (req.obstaclesnames.size() != req.obstaclesfiles.size() || req.obstacletransforms.size() != req.obstaclesfiles.size())
        throw kautham::Error("obstaclesfiles, obstaclesnames and obstacletransforms need one entry per obstacle");
      for (size_t i = 0; i < req.obstaclesfiles.size(); ++i) {
        const geometry_msgs::Transform& t = req.obstacletransforms[i].transform;
        session_.add_obstacle(req.obstaclesfiles[i], 1,
                              kautham::pose_from_quaternion({t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w},
                                                            "obstacletransforms"),
                              req.obstaclesnames[i]);
      }
      res.response = true;
    });
    serve<RemoveObstacle>("RemoveObstacle", [this](RemoveObstacle::Request& req, RemoveObstacle::Response& res) {
      session_.remove_obstacle(req.obsname);
      res.response = true;
    });
    serve<FindIK>("FindIK", [this](FindIK::Request& req, FindIK::Response& res) {
      const kautham::IKResult r = session_.find_ik(session_.robot(req.robIndx), -1, kautham::pose_from_quaternion(doubles(req.pos, "pos"), "pos"),
                                                   doubles(req.conf, "conf"), ik_time());
      res.conf = floats(r.controls);
      res.response = true;
    });
    serve<FindLinkIK>("FindLinkIK", [this](FindLinkIK::Request& req, FindLinkIK::Response& res) {
      const int robot = session_.robot(req.robIndx);
      const int link = req.link.empty() ? session_.ik_link(robot) : session_.link(robot, req.link);
      if (!(req.time_limit >= 0)) throw kautham::Error("time_limit must be a number >= 0 (0: ~ik_time)");
      res.link = session_.scene().robot(robot).links[link].name;  // told on failure too
      const kautham::IKResult r = session_.find_ik(robot, link, kautham::pose_from_quaternion(doubles(req.pos, "pos"), "pos"),
                                                   doubles(req.conf, "conf"), req.time_limit > 0 ? req.time_limit : ik_time());
      res.conf = floats(r.controls);
      res.message = r.message;
      res.response = true;
    });
    serve<GetLinkPose>("GetLinkPose", [this](GetLinkPose::Request& req, GetLinkPose::Response& res) {
      const int robot = session_.robot(req.robot);
      res.pose = floats(kautham::quaternion_of(session_.link_pose(robot, session_.link(robot, req.link), doubles(req.config, "config"))));
      res.response = true;
    });
    serve<GetLastPlanComputationTime>("GetLastPlanComputationTime",
                                      [this](GetLastPlanComputationTime::Request&, GetLastPlanComputationTime::Response& res) {
                                        res.time = session_.last_planning_time();
                                      });
    serve<Connect>("Connect", [this](Connect::Request& req, Connect::Response& res) {
      res.response = session_.connects(doubles(req.sample1, "sample1"), doubles(req.sample2, "sample2"));
    });
    serve<GetNumVertices>("GetNumVertices", [this](GetNumVertices::Request&, GetNumVertices::Response& res) {
      res.num = static_cast<int32_t>(session_.planner_graph_size().first);
    });
    serve<GetNumEdges>("GetNumEdges", [this](GetNumEdges::Request&, GetNumEdges::Response& res) {
      res.num = static_cast<int32_t>(session_.planner_graph_size().second);
    });
    serve<ClearSampleSet>("ClearSampleSet", [this](ClearSampleSet::Request&, ClearSampleSet::Response& res) {
      session_.clear_planner_data();
      res.response = true;
    });
    for (const char* name : {"SetPlanner", "SetPlannerStream"})
      serve<SetPlanner>(name, [this](SetPlanner::Request& req, SetPlanner::Response& res) {
        session_.set_planner(kautham::read_planner(req.planner, session_.scene().spec().search_dirs));
        res.response = true;
      });
    refuse<AddRobot>("AddRobot");
    refuse<RemoveRobot>("RemoveRobot");
    refuse<LoadRobots>("LoadRobots");
    serve<VisualizeScene>("VisualizeScene", [this](VisualizeScene::Request& req, VisualizeScene::Response& res) {
      session_.scene();  // a problem is open
      if (req.guisliders) ROS_WARN("kautham_node: VisualizeScene: no sliders here; move the robots with SetRobotsConfig");
      if (!req.rvizfile.empty()) ROS_INFO("kautham_node: rviz -d %s", flextamp_nodes::rviz_config(req.rvizfile).c_str());
      res.response = true;
    });
    serve<GetObstaclesNames>("GetObstaclesNames", [this](GetObstaclesNames::Request&, GetObstaclesNames::Response& res) {
      for (int i = 0; i < session_.scene().num_obstacles(); ++i) res.obsnames.push_back(session_.scene().obstacle_name(i));
    });
    serve<GetLastError>("GetLastError", [this](GetLastError::Request&, GetLastError::Response& res) { res.message = last_error_; });
  }

  double ik_time() const {
    double time = 1;
    nh_.param("ik_time", time, 1.0);
    return time;
  }

  // The root link's pose with the quaternion of the rows (the control mapping's sign).
  std::vector<float> robot_pose(int r) const {
    const kautham::RobotState& s = session_.robot_states()[r];
    const Eigen::Vector3d t = s.root.translation();
    return floats(std::vector<double>{t.x(), t.y(), t.z(), s.orientation.x(), s.orientation.y(), s.orientation.z(), s.orientation.w()});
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
  flextamp_nodes::ScenePublisher publisher_;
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
