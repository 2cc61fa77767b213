// kautham_node: Kautham's ROS 1 services over the motion planning core. Each service translates
// its request, calls the session, and translates back; a failure sets the response to false (-1,
// or empty), logs the reason at ERROR and keeps it for ~GetLastError. The node never dies on a request.
// Parameters: ~planner_time_limit (s; used when the problem sets no _Max Planning Time), ~seed
// (fixes OMPL's random numbers, process-wide, when >= 0), ~instances (default 0, one a core: instances
// of a planner that stops at its first solution racing on the cores; 1 with ~seed makes plans
// repeat), ~log_level (debug, info, warn, error),
// ~ik_time (s, default 1), ~publish_rate (Hz of joint states and base tf, default 10),
// ~mesh_cache_dir (the STL copies of meshes RViz loads, default $ROS_HOME/flextamp_meshes),
// ~max_time_limit (s, default 60: the most one IK or planning request may take), ~threads (default 4:
// requests served at once; reads go on beside a long plan, changes wait for it), ~lease_idle_time
// and ~max_lease_idle_time (s, default 60 and 600: LeaseScene), ~max_file_size_mb (MiB, default
// 256: larger files are refused before they are read). What RViz shows is published by
// ScenePublisher after every service that changes the scene or the robots.
#include <actionlib/server/action_server.h>
#include <ros/console.h>
#include <ros/ros.h>

#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <type_traits>

#include "error.h"
#include "flextamp/AddObstacle.h"
#include "flextamp/AddRobot.h"
#include "flextamp/ClearSampleSet.h"
#include "flextamp/Connect.h"
#include "flextamp/ControlsOf.h"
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
#include "flextamp/Checkpoint.h"
#include "flextamp/CloseProblem.h"
#include "flextamp/DetachObstacle.h"
#include "flextamp/FindIK.h"
#include "flextamp/FindLinkIK.h"
#include "flextamp/GetLastError.h"
#include "flextamp/GetLastPlanComputationTime.h"
#include "flextamp/GetLinkPose.h"
#include "flextamp/GetShapes.h"
#include "flextamp/LeaseScene.h"
#include "flextamp/GetObstaclesNames.h"
#include "flextamp/GetPath.h"
#include "flextamp/ObsPos.h"
#include "flextamp/OpenProblem.h"
#include "flextamp/PathDofNames.h"
#include "flextamp/PlanPathAction.h"
#include "flextamp/PlanMotion.h"
#include "flextamp/ProblemOpened.h"
#include "flextamp/RemoveObstacle.h"
#include "flextamp/RobPos.h"
#include "flextamp/Rollback.h"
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
#include "controls_of.h"
#include "pose.h"
#include "scene_lease.h"
#include "scene_publisher.h"
#include "session.h"
#include "xml_input.h"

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

// An obstacle pose a Kautham client sends (x y z ax ay az angle): a zero axis is no rotation, as a
// problem's <Home> with one is and as Kautham reads both, with a warning when the angle is not 0.
Eigen::Isometry3d requested_pose(const std::vector<float>& values, const char* what) {
  std::vector<double> v = doubles(values, what);
  if (v.size() == 7 && kautham::zero_axis(v[3], v[4], v[5]) && v[6] != 0) {
    ROS_WARN("kautham_node: %s: the rotation axis is zero: the angle %g is ignored (no rotation, as in Kautham)", what, v[6]);
    v[6] = 0;
  }
  return kautham::pose_from_axis_angle(v, what);
}

// The services after which the scene markers, joint states and base tf are published again.
// The services that change nothing a client has set up (served to anyone while another holds the scene).
const std::set<std::string> kReadsOnly = {
    "ProblemOpened", "PathDofNames", "ControlsOf", "CheckCollision", "GetObstaclePos", "GetRobotPos", "GetRobotHomePos", "FindIK",
    "FindLinkIK", "GetLinkPose", "GetShapes", "GetLastPlanComputationTime", "Connect", "GetNumVertices", "GetNumEdges",
    "GetObstaclesNames", "GetLastError", "LeaseScene", "VisualizeScene", "Checkpoint"};
// The services that only read the session (const Session calls) and LeaseScene, which must not
// interleave with a change (Access::Reads); those that read or change only the planner or the
// solution (Access::Plans). Every other one changes the session (Access::Changes).
const std::set<std::string> kSharesTheScene = {
    "ProblemOpened", "PathDofNames", "ControlsOf", "CheckCollision", "GetObstaclePos", "GetRobotPos", "GetRobotHomePos", "FindIK",
    "FindLinkIK", "GetLinkPose", "GetShapes", "Connect", "GetObstaclesNames", "VisualizeScene", "LeaseScene"};
const std::set<std::string> kUsesThePlanner = {"Solve", "GetPath", "PlanPath", "GetNumVertices", "GetNumEdges", "GetLastPlanComputationTime"};
const size_t kCallersRemembered = 256;
// Messages quote what callers send through kautham::excerpt: printable and at most this long
// (a 10 MB planner name gives a short error, not a 10 MB log line).
const size_t kMessageLength = 1000;
const size_t kWarningsShown = 5;
const std::chrono::milliseconds kFeedbackPeriod{200};  // PlanPath's

using flextamp_nodes::SceneLease;

const std::set<std::string> kChangesWhatRVizShows = {
    "OpenProblem", "OpenProblemStream", "CloseProblem", "SetRobotsConfig", "SetObsControls", "SetObsControlsStream",
    "SetInitObs", "SetObstaclesConfig", "SetFixedObsControls", "SetObstaclePos", "SetRobotPos", "AttachObstacle2RobotLink",
    "DetachObstacle", "AddObstacle", "LoadObstacles", "RemoveObstacle", "VisualizeScene", "Rollback", "PlanMotion"};

class KauthamNode {
 public:
  explicit KauthamNode(ros::NodeHandle& private_nh)
      : nh_(private_nh), publisher_(private_nh, session_, session_mutex_),
        plan_path_(private_nh, "PlanPath", [this](PlanPathGoal goal) { plan_path(goal); },
                   [this](PlanPathGoal goal) { cancel(goal); }, false) {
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
    int instances = 0;
    nh_.param("instances", instances, 0);
    try {
      kautham::MotionPlanner::set_instances(instances);
    } catch (const kautham::Error& e) {
      ROS_WARN("kautham_node: ~%s: one a core", e.what());
    }
    const double max_file_size_mb = param("max_file_size_mb", kautham::kDefaultMaxFileSize / double(1 << 20));
    if (max_file_size_mb > 0) kautham::set_max_file_size(static_cast<std::uintmax_t>(max_file_size_mb * (1 << 20)));
    advertise();
    plan_path_.start();
    ROS_INFO("kautham_node: %zu services under %s", servers_.size(), nh_.getNamespace().c_str());
  }

 private:
  // What a request does to the session, and so the locks it is served under (as MoveIt's scene
  // monitor: reads shared, changes exclusive). Planning reads the scene and changes only the planner
  // and the solution (Session::solve, path_rows): it shares the scene with the reads, holds the
  // planner alone, and whatever else reads the planner or the solution holds it too.
  enum class Access { None, Reads, Plans, Changes };
  static Access access_of(const std::string& name) {
    if (name == "GetLastError") return Access::None;
    if (kSharesTheScene.count(name)) return Access::Reads;
    if (kUsesThePlanner.count(name)) return Access::Plans;
    return Access::Changes;
  }

  // Serves one request of `name` from `caller`: the body runs under the locks of its access, once
  // the lease admits it; a failure becomes the response's failure value and reason (for the
  // caller's GetLastError too) and an ERROR line. Nothing escapes: the node goes on.
  template <class Response, class Body>
  void answer(const std::string& name, const std::string& caller, Response& res, Body body) {
    const Access access = access_of(name);
    std::shared_lock<std::shared_mutex> shared;
    std::unique_lock<std::shared_mutex> exclusive;
    std::unique_lock<std::mutex> planner;
    if (access == Access::Changes) exclusive = std::unique_lock(session_mutex_);
    else if (access != Access::None) shared = std::shared_lock(session_mutex_);
    if (access == Access::Plans) planner = std::unique_lock(planner_mutex_);
    try {
      if (name != "GetLastError" && name != "LeaseScene") {
        std::lock_guard<std::mutex> lease(lease_mutex_);
        lease_.admit(caller, name, kReadsOnly.count(name) == 0, SceneLease::Clock::now());
      }
      body();
    } catch (const std::exception& e) {  // kautham::Error, or anything unexpected
      const std::string error = kautham::excerpt(name + ": " + e.what(), kMessageLength);
      remember_error(caller, error);
      mark_failure(res, error);
      ROS_ERROR("kautham_node: %s (caller %s)", error.c_str(), kautham::excerpt(caller, 64).c_str());
    }
    {
      std::lock_guard<std::mutex> lease(lease_mutex_);
      lease_.served(caller, SceneLease::Clock::now());
    }
    if (access == Access::Changes) log_warnings(name, session_.take_warnings());  // only changes give warnings
    if (kChangesWhatRVizShows.count(name)) publisher_.publish();  // after a failure too: a failed LoadObstacles may have added some
  }

  // A service: the body is given the request, the response and, when it asks, the caller.
  template <class Srv, class Body>
  void serve(const std::string& name, Body body) {
    using Event = ros::ServiceEvent<typename Srv::Request, typename Srv::Response>;
    const boost::function<bool(Event&)> callback = [this, name, body](Event& event) {
      const std::string caller = event.getCallerName();
      const typename Srv::Request& req = event.getRequest();
      typename Srv::Response& res = event.getResponse();
      answer(name, caller, res, [&] {
        if constexpr (std::is_invocable_v<Body, decltype(req), decltype(res), const std::string&>) body(req, res, caller);
        else body(req, res);
      });
      return true;
    };
    servers_.push_back(nh_.advertiseService<Event>(name, callback));
  }

  // The first few of a request's warnings, then how many more: a request naming 200,000 things
  // gives a few lines, not 200,000.
  static void log_warnings(const std::string& service, const std::vector<std::string>& warnings) {
    for (size_t i = 0; i < warnings.size() && i < kWarningsShown; ++i)
      ROS_WARN("kautham_node: %s: %s", service.c_str(), kautham::excerpt(warnings[i], kMessageLength).c_str());
    if (warnings.size() > kWarningsShown)
      ROS_WARN("kautham_node: %s: %zu more warnings (not shown)", service.c_str(), warnings.size() - kWarningsShown);
  }

  // The last error of each caller, for its GetLastError (another caller's failure does not hide it).
  void remember_error(const std::string& caller, const std::string& error) {
    std::lock_guard<std::mutex> lock(errors_mutex_);
    if (last_errors_.size() >= kCallersRemembered && !last_errors_.count(caller)) last_errors_.erase(last_errors_.begin());
    last_errors_[caller] = error;
  }

  // Refused with the reason, as every failure is.
  template <class Srv>
  void refuse(const std::string& name, const std::string& why = "a problem's robots are fixed when it opens: give them in the problem file") {
    serve<Srv>(name, [why](const typename Srv::Request&, typename Srv::Response&) { throw kautham::Error("not supported: " + why); });
  }

  void opened() {
    apply_default_time_limit();
    cap_planning_time();
    publisher_.opened();
    ROS_INFO("kautham_node: opened %s (%d robot(s), %d obstacle(s), %d controls)", kautham::excerpt(session_.scene().spec().file, kMessageLength).c_str(),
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
    serve<OpenProblem>("OpenProblem", [this](const OpenProblem::Request& req, OpenProblem::Response& res) {
      session_.open(kautham::read_problem(req.problem, req.dir));
      opened();
      res.response = true;
    });
    serve<OpenProblemStream>("OpenProblemStream", [this](const OpenProblemStream::Request& req, OpenProblemStream::Response& res) {
      session_.open(kautham::read_problem_text(req.problem, {}));
      opened();
      res.response = true;
    });
    serve<CloseProblem>("CloseProblem", [this](const CloseProblem::Request&, CloseProblem::Response&) { session_.close(); });
    serve<ProblemOpened>("ProblemOpened", [this](const ProblemOpened::Request&, ProblemOpened::Response& res) { res.response = session_.is_open(); });
    serve<SetPlannerByName>("SetPlannerByName", [this](const SetPlannerByName::Request& req, SetPlannerByName::Response& res) {
      session_.set_planner(req.name);
      cap_planning_time();
      res.response = true;
    });
    serve<SetPlannerParameter>("SetPlannerParameter", [this](const SetPlannerParameter::Request& req, SetPlannerParameter::Response& res) {
      session_.set_parameter(req.parameter, req.value);
      cap_planning_time();
      res.response = true;
    });
    serve<SetQuery>("SetQuery", [this](const SetQuery::Request& req, SetQuery::Response& res) {
      session_.set_query(doubles(req.init, "init"), doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<SetInit>("SetInit", [this](const SetInit::Request& req, SetInit::Response& res) {
      session_.set_init(doubles(req.init, "init"));
      res.response = true;
    });
    serve<SetGoal>("SetGoal", [this](const SetGoal::Request& req, SetGoal::Response& res) {
      session_.set_goal(doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<Solve>("Solve", [this](const Solve::Request&, Solve::Response& res) {
      const kautham::PlanOutcome& out = session_.solve();
      ROS_INFO("kautham_node: %s", out.message.c_str());
      res.response = true;
    });
    serve<GetPath>("GetPath", [this](const GetPath::Request&, GetPath::Response& res) {
      for (const std::vector<double>& row : session_.path_rows()) {
        fVector v;
        v.v = floats(row);
        res.response.push_back(v);
      }
    });
    serve<PlanMotion>("PlanMotion", [this](const PlanMotion::Request& req, PlanMotion::Response& res) {
      if (!req.controls.empty()) session_.use_controls(session_.robot_controls_file(req.controls), nullptr, nullptr);
      session_.set_query(req.init, req.goal);
      session_.set_robots_config(req.init);
      put_path(session_.path_rows(), res);
      session_.set_robots_config(req.goal);
      res.response = true;
    });
    serve<PathDofNames>("PathDofNames", [this](const PathDofNames::Request&, PathDofNames::Response& res) {
      res.dofnames = session_.scene().row_names();
    });
    serve<SetRobotsConfig>("SetRobotsConfig", [this](const SetRobotsConfig::Request& req, SetRobotsConfig::Response& res) {
      for (const kautham::RobotState& s : session_.set_robots_config(doubles(req.controls, "controls"))) res.config.push_back(robconf_of(s));
      res.response = true;
    });
    serve<SetRobControls>("SetRobControls", [this](const SetRobControls::Request& req, SetRobControls::Response& res) {
      const std::vector<double> init = doubles(req.init, "init"), goal = doubles(req.goal, "goal");
      session_.use_controls(session_.robot_controls_file(req.controls), &init, &goal);
      res.response = true;
    });
    serve<SetRobControlsNoQuery>("SetRobControlsNoQuery", [this](const SetRobControlsNoQuery::Request& req, SetRobControlsNoQuery::Response& res) {
      session_.use_controls(session_.robot_controls_file(req.controls), nullptr, nullptr);
      res.response = true;
    });
    serve<SetRobControls>("SetRobControlsStream", [this](const SetRobControls::Request& req, SetRobControls::Response& res) {
      const std::vector<double> init = doubles(req.init, "init"), goal = doubles(req.goal, "goal");
      session_.use_controls(session_.robot_controls_text(req.controls), &init, &goal);
      res.response = true;
    });
    serve<SetDefaultRobControls>("SetDefaultRobControls", [this](const SetDefaultRobControls::Request& req, SetDefaultRobControls::Response& res) {
      session_.use_default_controls(doubles(req.init, "init"), doubles(req.goal, "goal"));
      res.response = true;
    });
    serve<SetObsControls>("SetObsControls", [this](const SetObsControls::Request& req, SetObsControls::Response& res) {
      const std::vector<double> values = doubles(req.initObs, "initObs");
      session_.use_obstacle_controls(session_.obstacle_controls_file(req.controls), values.empty() ? nullptr : &values);
      res.response = true;
    });
    serve<SetObsControls>("SetObsControlsStream", [this](const SetObsControls::Request& req, SetObsControls::Response& res) {
      const std::vector<double> values = doubles(req.initObs, "initObs");
      session_.use_obstacle_controls(session_.obstacle_controls_text(req.controls), values.empty() ? nullptr : &values);
      res.response = true;
    });
    serve<SetInitObs>("SetInitObs", [this](const SetInitObs::Request& req, SetInitObs::Response& res) {
      session_.set_obstacle_controls(doubles(req.initObs, "initObs"));
      res.response = true;
    });
    serve<SetObstaclesConfig>("SetObstaclesConfig", [this](const SetObstaclesConfig::Request& req, SetObstaclesConfig::Response& res) {
      session_.set_obstacle_controls(doubles(req.config, "config"));
      res.response = true;
    });
    serve<SetFixedObsControls>("SetFixedObsControls", [this](const SetFixedObsControls::Request&, SetFixedObsControls::Response& res) {
      session_.use_obstacle_controls(session_.scene().obstacle_parametrisation().no_controls(), nullptr);
      res.response = true;
    });
    serve<CheckCollision>("CheckCollision", [this](const CheckCollision::Request& req, CheckCollision::Response& res) {
      const kautham::CollisionReport c = session_.check(doubles(req.config, "config"));
      res.response = true;
      res.collisionFree = c.free;
      res.msg = c.describe();
      res.collidingRob = c.free ? 0 : static_cast<uint32_t>(c.robot);
      res.collidedObs = c.other;
    });
    serve<ObsPos>("SetObstaclePos", [this](const ObsPos::Request& req, ObsPos::Response& res) {
      session_.set_obstacle_pose(req.obsname, requested_pose(req.setPos, "setPos"));
      res.getPos = floats(kautham::axis_angle_of(session_.obstacle_pose(req.obsname)));
      res.response = true;
    });
    serve<ObsPos>("GetObstaclePos", [this](const ObsPos::Request& req, ObsPos::Response& res) {
      res.getPos = floats(kautham::axis_angle_of(session_.obstacle_pose(req.obsname)));
      res.response = true;
    });
    serve<RobPos>("SetRobotPos", [this](const RobPos::Request& req, RobPos::Response& res) {
      const int r = session_.robot(req.index);
      session_.set_robot_home(r, kautham::pose_from_quaternion(doubles(req.setPos, "setPos"), "setPos"));
      res.getPos = robot_pose(r);
      res.response = true;
    });
    serve<RobPos>("GetRobotPos", [this](const RobPos::Request& req, RobPos::Response& res) {
      res.getPos = robot_pose(session_.robot(req.index));
      res.response = true;
    });
    serve<RobPos>("GetRobotHomePos", [this](const RobPos::Request& req, RobPos::Response& res) {
      res.getPos = floats(kautham::quaternion_of(session_.scene().robot_home(session_.robot(req.index))));
      res.response = true;
    });
    serve<AttachObstacle2RobotLink>("AttachObstacle2RobotLink", [this](const AttachObstacle2RobotLink::Request& req, AttachObstacle2RobotLink::Response& res) {
      const int robot = session_.robot(req.robot);
      session_.attach(robot, session_.link(robot, static_cast<long long>(req.link)), req.obs);
      res.response = true;
    });
    serve<DetachObstacle>("DetachObstacle", [this](const DetachObstacle::Request& req, DetachObstacle::Response& res) {
      session_.detach(req.obsname);
      res.response = true;
    });
    serve<Checkpoint>("Checkpoint", [this](const Checkpoint::Request&, Checkpoint::Response& res) { res.response = session_.checkpoint(); });
    serve<Rollback>("Rollback", [this](const Rollback::Request& req, Rollback::Response& res) {
      session_.rollback(req.id);
      res.response = true;
    });
    serve<AddObstacle>("AddObstacle", [this](const AddObstacle::Request& req, AddObstacle::Response& res) {
      res.response = session_.add_obstacle(req.obsname, req.scale, requested_pose(req.home, "home"));
    });
    serve<LoadObstacles>("LoadObstacles", [this](const LoadObstacles::Request& req, LoadObstacles::Response& res) {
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
    serve<RemoveObstacle>("RemoveObstacle", [this](const RemoveObstacle::Request& req, RemoveObstacle::Response& res) {
      session_.remove_obstacle(req.obsname);
      res.response = true;
    });
    serve<FindIK>("FindIK", [this](const FindIK::Request& req, FindIK::Response& res) {
      const kautham::IKResult r = session_.find_ik(session_.robot(req.robIndx), -1, kautham::pose_from_quaternion(doubles(req.pos, "pos"), "pos"),
                                                   doubles(req.conf, "conf"), ik_time());
      res.conf = floats(r.controls);
      res.response = true;
    });
    serve<FindLinkIK>("FindLinkIK", [this](const FindLinkIK::Request& req, FindLinkIK::Response& res) {
      const int robot = session_.robot(req.robIndx);
      const int link = req.link.empty() ? session_.ik_link(robot) : session_.link(robot, req.link);
      if (!(req.time_limit >= 0)) throw kautham::Error("time_limit must be a number >= 0 (0: ~ik_time)");
      res.link = session_.scene().robot(robot).links[link].name;  // told on failure too
      const kautham::IKResult r = session_.find_ik(robot, link, kautham::pose_from_quaternion(doubles(req.pos, "pos"), "pos"),
                                                   doubles(req.conf, "conf"), ik_time(req.time_limit));
      res.conf = floats(r.controls);
      res.message = r.message;
      res.response = true;
    });
    serve<GetLinkPose>("GetLinkPose", [this](const GetLinkPose::Request& req, GetLinkPose::Response& res) {
      const int robot = session_.robot(req.robot), link = session_.link(robot, req.link);
      const std::vector<double> config = doubles(req.config, "config");
      res.pose = floats(kautham::quaternion_of(session_.link_pose(robot, link, config)));
      res.index = link;
      if (!req.obstacle.empty()) res.gap = session_.gripper_gap(robot, link, req.obstacle, config);
      res.response = true;
    });
    serve<ControlsOf>("ControlsOf", [this](const ControlsOf::Request& req, ControlsOf::Response& res) {
      if (req.joints.size() != req.values.size())
        throw kautham::Error("joints and values: " + std::to_string(req.joints.size()) + " names, " + std::to_string(req.values.size()) +
                             " values; one value per joint expected");
      std::vector<std::pair<std::string, double>> joints;
      for (size_t k = 0; k < req.joints.size(); ++k) joints.emplace_back(req.joints[k], req.values[k]);
      std::optional<kautham::BasePose> base;
      if (req.move_base) base = kautham::BasePose{req.x, req.y, req.yaw, session_.robot(req.robot)};
      const kautham::ControlsOf answer = kautham::controls_of(session_.scene().parametrisation(), joints, base, &session_.robot_states());
      res.controls = answer.controls;
      res.differences = answer.differences;
      res.response = true;
    });
    serve<GetShapes>("GetShapes", [this](const GetShapes::Request& req, GetShapes::Response& res) {
      static const char* kinds[] = {"box", "cylinder", "sphere", "mesh"};
      static const char* types[] = {"fixed", "revolute", "prismatic"};
      const kautham::ShapeSet set = session_.shapes(req.robot, req.name, doubles(req.config, "config"));
      for (const kautham::FramedShape& f : set.shapes) {
        res.links.push_back(f.link);
        res.kinds.push_back(kinds[static_cast<int>(f.shape.kind)]);
        res.sizes.insert(res.sizes.end(), f.shape.size.data(), f.shape.size.data() + 3);
        const std::array<double, 7> pose = kautham::quaternion_of(f.pose);
        res.poses.insert(res.poses.end(), pose.begin(), pose.end());
        res.vertex_counts.push_back(f.mesh.vertices.size());
        for (const fcl::Vector3d& v : f.mesh.vertices) res.vertices.insert(res.vertices.end(), {v.x(), v.y(), v.z()});
        res.triangle_counts.push_back(f.mesh.triangles.size());
        for (const fcl::Triangle& t : f.mesh.triangles)
          res.triangles.insert(res.triangles.end(), {static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]), static_cast<uint32_t>(t[2])});
      }
      for (const kautham::FramedJoint& j : set.joints) {
        res.joint_links.push_back(j.link);
        res.joint_types.push_back(types[static_cast<int>(j.type)]);
        res.joint_axes.insert(res.joint_axes.end(), {j.axis.x(), j.axis.y(), j.axis.z()});
        res.joint_limits.insert(res.joint_limits.end(), {j.lower, j.upper});
        res.joint_values.push_back(j.value);
      }
      res.response = true;
    });
    serve<GetLastPlanComputationTime>("GetLastPlanComputationTime",
                                      [this](const GetLastPlanComputationTime::Request&, GetLastPlanComputationTime::Response& res) {
                                        res.time = session_.last_planning_time();
                                      });
    serve<Connect>("Connect", [this](const Connect::Request& req, Connect::Response& res) {
      res.response = session_.connects(doubles(req.sample1, "sample1"), doubles(req.sample2, "sample2"));
    });
    serve<GetNumVertices>("GetNumVertices", [this](const GetNumVertices::Request&, GetNumVertices::Response& res) {
      res.num = static_cast<int32_t>(session_.planner_graph_size().first);
    });
    serve<GetNumEdges>("GetNumEdges", [this](const GetNumEdges::Request&, GetNumEdges::Response& res) {
      res.num = static_cast<int32_t>(session_.planner_graph_size().second);
    });
    serve<ClearSampleSet>("ClearSampleSet", [this](const ClearSampleSet::Request&, ClearSampleSet::Response& res) {
      session_.clear_planner_data();
      res.response = true;
    });
    for (const char* name : {"SetPlanner", "SetPlannerStream"})
      serve<SetPlanner>(name, [this](const SetPlanner::Request& req, SetPlanner::Response& res) {
        session_.set_planner(kautham::read_planner(req.planner, session_.scene().spec().search_dirs));
        cap_planning_time();
        res.response = true;
      });
    refuse<AddRobot>("AddRobot");
    refuse<RemoveRobot>("RemoveRobot");
    refuse<LoadRobots>("LoadRobots");
    serve<VisualizeScene>("VisualizeScene", [this](const VisualizeScene::Request& req, VisualizeScene::Response& res) {
      session_.scene();  // a problem is open
      if (req.guisliders) ROS_WARN("kautham_node: VisualizeScene: no sliders here; move the robots with SetRobotsConfig");
      if (!req.rvizfile.empty()) ROS_INFO("kautham_node: rviz -d %s", kautham::excerpt(flextamp_nodes::rviz_config(req.rvizfile), kMessageLength).c_str());
      res.response = true;
    });
    serve<GetObstaclesNames>("GetObstaclesNames", [this](const GetObstaclesNames::Request&, GetObstaclesNames::Response& res) {
      for (int i = 0; i < session_.scene().num_obstacles(); ++i) res.obsnames.push_back(session_.scene().obstacle_name(i));
    });
    serve<GetLastError>("GetLastError", [this](const GetLastError::Request&, GetLastError::Response& res, const std::string& caller) {
      std::lock_guard<std::mutex> lock(errors_mutex_);
      const auto error = last_errors_.find(caller);
      res.message = error == last_errors_.end() ? "" : error->second;
    });
    serve<LeaseScene>("LeaseScene", [this](const LeaseScene::Request& req, LeaseScene::Response& res, const std::string& caller) {
      const SceneLease::Clock::time_point now = SceneLease::Clock::now();
      res.idle_time = std::min(req.idle_time > 0 ? req.idle_time : param("lease_idle_time", 60.0), param("max_lease_idle_time", 600.0));
      if (!(res.idle_time > 0)) throw kautham::Error("idle_time must be a number of seconds > 0 (0: ~lease_idle_time)");
      std::lock_guard<std::mutex> lock(lease_mutex_);
      try {
        if (req.release) lease_.release(caller, now);
        else lease_.take(caller, res.idle_time, now);
      } catch (const kautham::Error&) {
        res.holder = lease_.holder();
        throw;
      }
      res.holder = lease_.holder();
      res.response = true;
    });
  }

  // A path as PlanMotion and PlanPath give it: the rows one after the other, and the planning time.
  template <class Result>
  void put_path(const std::vector<std::vector<double>>& rows, Result& res) const {
    res.columns = static_cast<uint32_t>(session_.scene().row_names().size());
    for (const std::vector<double>& row : rows) res.rows.insert(res.rows.end(), row.begin(), row.end());
    res.planning_time = session_.last_planning_time();
  }

  using PlanPathGoal = actionlib::ActionServer<flextamp::PlanPathAction>::GoalHandle;
  // A cancel reaches the plan of its goal at the planner's next iteration (or before it starts).
  void cancel(PlanPathGoal goal) {
    std::lock_guard<std::mutex> lock(canceled_mutex_);
    canceled_.insert(goal.getGoalID().id);
  }
  bool is_canceled(const std::string& id) {
    std::lock_guard<std::mutex> lock(canceled_mutex_);
    return canceled_.count(id) > 0;
  }

  // PlanPath: GetPath as an action, served as GetPath is (lease, locks, reason). The plan runs on
  // a thread of its own while this one sends feedback; a cancel stops it at its next iteration.
  void plan_path(PlanPathGoal goal) {
    goal.setAccepted();
    const std::string id = goal.getGoalID().id;
    const std::string caller = id.substr(0, id.find('-'));  // actionlib's goal ids begin with the client's node name
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    flextamp::PlanPathFeedback feedback;
    flextamp::PlanPathResult res;
    answer("PlanPath", caller, res, [&] {
      std::future<std::vector<std::vector<double>>> planned =
          std::async(std::launch::async, [this, &id] { return session_.path_rows([this, &id] { return is_canceled(id); }); });
      while (planned.wait_for(kFeedbackPeriod) != std::future_status::ready) {
        feedback.elapsed = elapsed();
        goal.publishFeedback(feedback);
      }
      put_path(planned.get(), res);
      res.response = true;
    });
    {
      std::lock_guard<std::mutex> lock(canceled_mutex_);
      canceled_.erase(id);
    }
    const uint8_t status = goal.getGoalStatus().status;
    if (status == actionlib_msgs::GoalStatus::PREEMPTING || status == actionlib_msgs::GoalStatus::RECALLING) {
      res.message = "canceled" + (res.response ? std::string(" after the path was found (it stays the session's: GetPath)") : ": " + res.message);
      goal.setCanceled(res, res.message);
    } else if (res.response) {
      goal.setSucceeded(res);
    } else {
      goal.setAborted(res, res.message);
    }
  }

  double param(const std::string& name, double fallback) const {
    double value = fallback;
    nh_.param(name, value, fallback);
    return value;
  }

  // The most time one request may take (IK, planning), so that no caller holds the planner or a
  // change of the scene longer: ~max_time_limit (s, default 60). A request asking more is given the cap, with a warning.
  double capped(double seconds, const std::string& what) {
    const double cap = param("max_time_limit", 60.0);
    if (seconds <= cap) return seconds;
    ROS_WARN("kautham_node: %s %g s is more than ~max_time_limit: %g s used", what.c_str(), seconds, cap);
    return cap;
  }

  double ik_time(double requested = 0) { return capped(requested > 0 ? requested : param("ik_time", 1.0), "IK time_limit"); }

  // After the planner or its parameters change: its _Max Planning Time within the cap.
  void cap_planning_time() {
    const double limit = session_.planner().max_time(), cap = capped(limit, "_Max Planning Time");
    if (cap < limit) session_.set_parameter("_Max Planning Time", std::to_string(cap));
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
  // Lock order: session, planner, then lease or errors.
  std::shared_mutex session_mutex_;  // the session: reads shared, changes exclusive
  std::mutex planner_mutex_;         // the planner and the solution: one plan at a time
  std::mutex lease_mutex_;
  SceneLease lease_;
  std::mutex errors_mutex_;
  std::map<std::string, std::string> last_errors_;  // per caller, for its GetLastError
  std::mutex canceled_mutex_;
  std::set<std::string> canceled_;  // PlanPath goals canceled (ids; dropped when their plan ends)
  actionlib::ActionServer<flextamp::PlanPathAction> plan_path_;  // last: its goals use all of the above
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "kautham_node");
  ros::NodeHandle private_nh("~");
  KauthamNode node(private_nh);
  int threads = 4;
  private_nh.param("threads", threads, 4);
  // Several threads: a long plan does not hold up the other services or the joint-state timer.
  ros::AsyncSpinner spinner(std::max(threads, 1));
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
