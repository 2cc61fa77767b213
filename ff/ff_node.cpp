// ff_node: the task planner as ROS services. A translation layer: request -> ff::plan_* -> response.
//   /FFPlan            flextamp/Plan      (file paths; the original FF service's type and fields)
//   ~PlanPDDL          flextamp/PlanPDDL  (paths or PDDL text; plan, error message and timings)
// Parameters: ~time_limit (s, default 60), ~search (a name of ff::search_names(), default "ehc").
#include <ros/ros.h>

#include "ff/pddl.h"
#include "ff/planner.h"
#include "flextamp/Plan.h"
#include "flextamp/PlanPDDL.h"

namespace {

class FFNode {
 public:
  FFNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh) : private_nh_(private_nh) {
    plan_service_ = nh.advertiseService("/FFPlan", &FFNode::plan, this);
    plan_pddl_service_ = private_nh.advertiseService("PlanPDDL", &FFNode::plan_pddl, this);
    ROS_INFO("ff_node: serving /FFPlan and %s", plan_pddl_service_.getService().c_str());
  }

 private:
  ff::PlanOptions options(double time_limit, const std::string& search, std::string& error) const {
    ff::PlanOptions o;
    double default_limit = 60;
    private_nh_.param("time_limit", default_limit, 60.0);
    o.time_limit = time_limit > 0 ? time_limit : default_limit;
    o.progress = [](const std::string& line) { ROS_DEBUG("ff_node: %s", line.c_str()); };
    std::string mode = search;
    if (mode.empty()) private_nh_.param<std::string>("search", mode, ff::search_names()[0].name);
    if (const ff::SearchName* s = ff::find_search(mode)) o.mode = s->mode;
    else error = "unknown search '" + mode + "': expected " + ff::known_search_names();
    return o;
  }

  static void log(const ff::PlanResult& r) {
    for (const std::string& w : r.warnings) ROS_WARN("ff_node: %s", w.c_str());
    if (r.status == ff::PlanStatus::Solved)
      ROS_INFO("ff_node: %s (%zu facts, %zu actions, %ld states, %.3f s)", r.message.c_str(), r.facts, r.actions,
               r.evaluated_states, r.parse_time + r.ground_time + r.search_time);
    else
      ROS_ERROR("ff_node: %s: %s", ff::to_string(r.status), r.message.c_str());
  }

  static bool is_text(const std::string& s) { return s.find("(define") != std::string::npos || s.find("(DEFINE") != std::string::npos; }

  ff::PlanResult run(const std::string& domain, const std::string& problem, const ff::PlanOptions& o) {
    ff::PlanResult failed;
    try {
      if (!is_text(domain) && !is_text(problem)) return ff::plan_files(domain, problem, o);
      auto text_of = [](const std::string& s) { return is_text(s) ? s : ff::pddl::read_file(s); };
      auto name_of = [](const std::string& s, const char* text_name) { return is_text(s) ? std::string(text_name) : s; };
      return ff::plan_text(text_of(domain), text_of(problem), o, name_of(domain, "<domain>"), name_of(problem, "<problem>"));
    } catch (const ff::Error& e) {
      failed.message = e.what();
    } catch (const std::exception& e) {  // e.g. out of memory: the node must survive the request
      failed.message = std::string("internal error: ") + e.what();
    }
    return failed;
  }

  bool plan(flextamp::Plan::Request& req, flextamp::Plan::Response& res) {
    std::string error;
    const ff::PlanOptions o = options(0, "", error);
    const ff::PlanResult r = run(req.domain, req.problem, o);
    log(r);
    res.response = r.status == ff::PlanStatus::Solved;
    res.plan = r.plan;
    return true;
  }

  bool plan_pddl(flextamp::PlanPDDL::Request& req, flextamp::PlanPDDL::Response& res) {
    std::string error;
    const ff::PlanOptions o = options(req.time_limit, req.search, error);
    if (!error.empty()) {
      ROS_ERROR("ff_node: %s", error.c_str());
      res.success = false;
      res.message = error;
      return true;
    }
    const ff::PlanResult r = run(req.domain, req.problem, o);
    log(r);
    res.success = r.status == ff::PlanStatus::Solved;
    res.plan = r.plan;
    res.message = r.message;
    res.parse_time = r.parse_time;
    res.ground_time = r.ground_time;
    res.search_time = r.search_time;
    res.evaluated_states = r.evaluated_states;
    return true;
  }

  ros::NodeHandle& private_nh_;
  ros::ServiceServer plan_service_, plan_pddl_service_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ff_node");
  ros::NodeHandle nh, private_nh("~");
  FFNode node(nh, private_nh);
  ros::spin();
  return 0;
}
