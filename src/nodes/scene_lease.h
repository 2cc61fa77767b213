// The node's one scene, held by one caller at a time (LeaseScene). Two clients on one node would
// otherwise move each other's objects and robots between their requests and each report paths
// planned in a scene it did not set. Callers are told apart by their ROS node name. A lease lapses
// after `idle` seconds without a request from its holder (a dead client does not lock the node);
// a holder whose lapsed lease was followed by another caller's change is refused until it takes a
// lease again, so that it never reports success on a scene another caller changed.
#pragma once
#include <chrono>
#include <map>
#include <optional>
#include <string>

namespace flextamp_nodes {

class SceneLease {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr const char* kPrefix = "scene lease: ";  // every refusal begins so (clients test for it)

  // Before a request: throws kautham::Error when `caller` may not make it now. `changes`: the
  // request changes the scene, the robots, the planner or the query (reads are served to anyone
  // but a holder who lost the scene).
  void admit(const std::string& caller, const std::string& service, bool changes, Clock::time_point now);
  // After the request: the holder's idle time counts from here (a long Solve is not idleness).
  void served(const std::string& caller, Clock::time_point now);
  // LeaseScene: takes or renews the lease for `idle` seconds of idleness; throws when another holds it.
  void take(const std::string& caller, double idle, Clock::time_point now);
  // LeaseScene release: throws when the caller's scene was changed by another since it took it.
  void release(const std::string& caller, Clock::time_point now);
  std::string holder() const { return held_ ? held_->caller : ""; }

 private:
  struct Held {
    std::string caller;
    double idle;
    Clock::time_point last;
  };
  void expire(Clock::time_point now);
  std::string refusal(Clock::time_point now) const;

  std::optional<Held> held_;
  std::map<std::string, double> lapsed_;      // holders whose lease lapsed with nothing changed since -> their idle time
  std::map<std::string, std::string> lost_;   // former holders whose scene another changed -> what happened
};

}  // namespace flextamp_nodes
