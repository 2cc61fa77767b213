// ff_node: the task planner as ROS services. A translation layer: request -> ff::plan_* -> response.
//   /FFPlan            flextamp/Plan      (file paths; the original FF service's type and fields)
//   ~PlanPDDL          flextamp/PlanPDDL  (paths or PDDL text, by ff::pddl::is_text; exclusions,
//                                         executed prefix and facts; plan, status, message, timings)
//   ~DescribeDomain    flextamp/DescribeDomain (what a domain declares: types, predicates, actions)
// Parameters: ~time_limit (s, default 60), ~max_time_limit (s, default 300: the most a request
// may ask), ~memory_limit_mb (MiB per plan, default 1536), ~max_concurrent_plans (default 2),
// ~search (a name of ff::search_names(), default "ehc").
// Requests are served by several threads: up to ~max_concurrent_plans plan at once, each within
// its time and memory limits; a request beyond that is refused at once with the reason.
// Files named in requests are read when they are regular files (anywhere the node may read);
// devices, FIFOs and directories are refused.
#include <ros/ros.h>

#include <algorithm>
#include <atomic>

#include "ff/pddl.h"
#include "ff/planner.h"
#include "flextamp/DescribeDomain.h"
#include "flextamp/Plan.h"
#include "flextamp/PlanPDDL.h"

namespace {

class FFNode {
 public:
  // Parameters are read once, here: handlers run on several threads.
  FFNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
    private_nh.param("max_concurrent_plans", max_plans_, 2);
    if (max_plans_ < 1) max_plans_ = 1;
    private_nh.param("time_limit", default_time_limit_, 60.0);
    private_nh.param("max_time_limit", max_time_limit_, 300.0);
    private_nh.param("memory_limit_mb", memory_limit_mb_, 1536.0);
    private_nh.param<std::string>("search", default_search_, ff::search_names()[0].name);
    plan_service_ = nh.advertiseService("/FFPlan", &FFNode::plan, this);
    plan_pddl_service_ = private_nh.advertiseService("PlanPDDL", &FFNode::plan_pddl, this);
    describe_service_ = private_nh.advertiseService("DescribeDomain", &FFNode::describe_domain, this);
    ROS_INFO("ff_node: serving /FFPlan, %s and %s (%d plans at once)", plan_pddl_service_.getService().c_str(),
             describe_service_.getService().c_str(), max_plans_);
  }
  int max_plans() const { return max_plans_; }

 private:
  // A place among the plans running at once, held while a request is served; taken() is false
  // when all were in use.
  class Slot {
   public:
    explicit Slot(FFNode& node) : node_(node), taken_(++node.running_ <= node.max_plans_) {}
    ~Slot() { --node_.running_; }
    bool taken() const { return taken_; }

   private:
    FFNode& node_;
    bool taken_;
  };

  std::string busy_message() const {
    return "busy: " + std::to_string(max_plans_) + " plans are running (~max_concurrent_plans); try again later";
  }

  ff::PlanOptions options(double time_limit, const std::string& search, std::string& error) const {
    ff::PlanOptions o;
    if (!(time_limit >= 0))  // NaN or negative: a mistake, not "the default" (ff -t NaN is a usage error too)
      error = "time_limit must be a number of seconds >= 0 (0: ~time_limit), got " + std::to_string(time_limit);
    // A request may ask less time than the node allows, not more (1e300 and inf included).
    o.time_limit = std::min(time_limit > 0 ? time_limit : default_time_limit_, max_time_limit_);
    o.memory_limit_mb = memory_limit_mb_;
    o.progress = [](const std::string& line) { ROS_DEBUG("ff_node: %s", line.c_str()); };
    const std::string mode = search.empty() ? default_search_ : search;
    if (const ff::SearchName* s = ff::find_search(mode)) o.mode = s->mode;
    else if (error.empty()) error = "unknown search " + ff::quoted(mode) + ": expected " + ff::known_search_names();
    return o;
  }

  // Messages name request paths and text: printable and at most this long in answers and logs.
  static constexpr size_t kMessageLength = 1000;

  static void log(const ff::PlanResult& r) {
    for (const std::string& w : r.warnings) ROS_WARN("ff_node: %s", ff::printable(w, kMessageLength).c_str());
    if (r.status == ff::PlanStatus::Solved)
      ROS_INFO("ff_node: %s (%zu facts, %zu actions, %ld states, %.3f s)", ff::printable(r.message, kMessageLength).c_str(), r.facts, r.actions,
               r.evaluated_states, r.parse_time + r.ground_time + r.search_time);
    else
      ROS_ERROR("ff_node: %s: %s", ff::to_string(r.status), ff::printable(r.message, kMessageLength).c_str());
  }

  static std::string text_of(const std::string& s, ff::Budget& reading) { return ff::pddl::is_text(s) ? s : ff::pddl::read_file(s, &reading); }
  static std::string name_of(const std::string& s, const char* text_name) { return ff::pddl::is_text(s) ? std::string(text_name) : s; }

  ff::PlanResult run(const std::string& domain, const std::string& problem, const ff::PlanOptions& o) {
    ff::PlanResult failed;
    try {
      if (!ff::pddl::is_text(domain) && !ff::pddl::is_text(problem)) return ff::plan_files(domain, problem, o);
      ff::Budget reading(0, o.memory_limit_mb);  // a path next to PDDL text: its size counts as in plan_files
      return ff::plan_text(text_of(domain, reading), text_of(problem, reading), o, name_of(domain, "<domain>"), name_of(problem, "<problem>"));
    } catch (const ff::Error& e) {
      failed.message = e.what();
    } catch (const ff::LimitReached& e) {
      failed.status = ff::PlanStatus::MemoryLimit;
      failed.message = e.what();
    } catch (const std::exception& e) {  // the node must survive the request
      failed.message = std::string("internal error: ") + e.what();
    }
    return failed;
  }

  bool plan(flextamp::Plan::Request& req, flextamp::Plan::Response& res) {
    Slot slot(*this);
    if (!slot.taken()) {
      ROS_WARN("ff_node: /FFPlan refused: %s", busy_message().c_str());
      res.response = false;
      return true;
    }
    std::string error;
    const ff::PlanOptions o = options(0, "", error);
    const ff::PlanResult r = run(req.domain, req.problem, o);
    log(r);
    res.response = r.status == ff::PlanStatus::Solved;
    res.plan = r.plan;
    return true;
  }

  bool plan_pddl(flextamp::PlanPDDL::Request& req, flextamp::PlanPDDL::Response& res) {
    Slot slot(*this);
    std::string error = slot.taken() ? "" : busy_message();
    ff::PlanOptions o = options(req.time_limit, req.search, error);
    o.excluded_actions = req.exclude;
    o.allowed_actions = req.allowed;
    o.prefix = req.prefix;
    if (!req.fact_steps.empty() && req.fact_steps.size() != req.facts.size() && error.empty())
      error = "fact_steps has " + std::to_string(req.fact_steps.size()) + " entries for " + std::to_string(req.facts.size()) +
              " facts: one per fact, or none (every fact in the initial state)";
    for (size_t i = 0; i < req.facts.size(); ++i) o.facts.push_back({req.facts[i], req.fact_steps.empty() ? 0 : req.fact_steps[i]});
    if (!error.empty()) {
      ROS_ERROR("ff_node: %s", error.c_str());
      res.success = false;
      res.status = slot.taken() ? ff::to_string(ff::PlanStatus::InputError) : "busy";
      res.message = error;
      return true;
    }
    const ff::PlanResult r = run(req.domain, req.problem, o);
    log(r);
    res.success = r.status == ff::PlanStatus::Solved;
    res.status = ff::to_string(r.status);
    res.plan = r.plan;
    res.message = ff::printable(r.message, kMessageLength);
    res.parse_time = r.parse_time;
    res.ground_time = r.ground_time;
    res.search_time = r.search_time;
    res.evaluated_states = r.evaluated_states;
    return true;
  }

  // Parsing the domain alone, within the node's limits; no place among the plans is taken (no grounding, no search).
  bool describe_domain(flextamp::DescribeDomain::Request& req, flextamp::DescribeDomain::Response& res) {
    res.success = false;
    try {
      ff::Budget reading(default_time_limit_, memory_limit_mb_);
      ff::pddl::Task task;
      ff::pddl::parse_domain(text_of(req.domain, reading), name_of(req.domain, "<domain>"), task, &reading);
      if (!req.problem.empty()) ff::pddl::parse_problem(text_of(req.problem, reading), name_of(req.problem, "<problem>"), task, &reading);
      describe(task, res);
      res.success = true;
      res.message = "domain " + task.domain_name + ": " + std::to_string(task.actions.size()) + " actions, " +
                    std::to_string(task.predicates.size()) + " predicates, " + std::to_string(task.types.size()) + " types";
    } catch (const ff::Error& e) {
      res.message = e.what();
    } catch (const ff::LimitReached& e) {
      res.message = e.what();
    } catch (const std::exception& e) {  // the node must survive the request
      res.message = std::string("internal error: ") + e.what();
    }
    res.message = ff::printable(res.message, kMessageLength);
    if (!res.success) ROS_ERROR("ff_node: DescribeDomain: %s", res.message.c_str());
    return true;
  }

  static std::string type_text(const ff::pddl::Task& task, const std::vector<int>& types) {
    if (types.size() == 1) return task.types[types[0]].name;
    std::string text = "(either";
    for (int t : types) text += " " + task.types[t].name;
    return text + ")";
  }

  static void describe(const ff::pddl::Task& task, flextamp::DescribeDomain::Response& res) {
    res.name = task.domain_name;
    for (const ff::pddl::Type& t : task.types) {
      res.types.push_back(t.name);
      res.type_parents.push_back(t.parent < 0 ? "" : task.types[t.parent].name);
    }
    for (const ff::pddl::Predicate& p : task.predicates) {
      res.predicates.push_back(p.name);
      res.predicate_arities.push_back(p.arg_types.size());
    }
    for (const ff::pddl::Action& a : task.actions) {
      flextamp::ActionSignature signature;
      signature.name = a.name;
      for (int i = 0; i < a.num_parameters; ++i) {
        signature.parameters.push_back(a.variables[i].name.substr(1));  // without '?'
        signature.parameter_types.push_back(type_text(task, a.variables[i].types));
      }
      res.actions.push_back(signature);
    }
    for (const ff::pddl::Atom& atom : task.init) {
      std::string text = "(" + task.predicates[atom.predicate].name;
      for (int o : atom.args) text += " " + task.objects[o].name;
      res.init.push_back(text + ")");
    }
    for (const ff::pddl::Object& o : task.objects) res.objects.push_back(o.name);
  }

  ros::ServiceServer plan_service_, plan_pddl_service_, describe_service_;
  int max_plans_ = 2;
  double default_time_limit_ = 60, max_time_limit_ = 300, memory_limit_mb_ = 1536;
  std::string default_search_;
  std::atomic<int> running_{0};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ff_node");
  ros::NodeHandle nh, private_nh("~");
  FFNode node(nh, private_nh);
  // One thread more than plans may run, so that a caller beyond them is answered (refused) at once.
  ros::AsyncSpinner spinner(node.max_plans() + 1);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
