#include "scene_lease.h"

#include <cmath>

#include "error.h"
#include "xml_input.h"

namespace flextamp_nodes {

namespace {
std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}
// Caller names come from the connection header, which the caller writes.
std::string name_of(const std::string& caller) { return kautham::excerpt(caller, 64); }
}  // namespace

void SceneLease::expire(Clock::time_point now) {
  if (held_ && std::chrono::duration<double>(now - held_->last).count() > held_->idle) {
    lapsed_[held_->caller] = held_->idle;
    held_.reset();
  }
}

std::string SceneLease::refusal(Clock::time_point now) const {
  const double left = held_->idle - std::chrono::duration<double>(now - held_->last).count();
  return std::string(kPrefix) + "the scene is leased to " + name_of(held_->caller) +
         " (LeaseScene): changes from other callers are refused until it gives it back or makes no request for " +
         seconds(held_->idle) + " (" + seconds(std::max(left, 0.0)) + " from now at the earliest)";
}

void SceneLease::admit(const std::string& caller, const std::string& service, bool changes, Clock::time_point now) {
  expire(now);
  if (const auto lost = lost_.find(caller); lost != lost_.end())
    throw kautham::Error(std::string(kPrefix) + "the scene is no longer yours: " + lost->second +
                         "; take a lease again (LeaseScene) and start again");
  if (!held_) {
    if (const auto lapsed = lapsed_.find(caller); lapsed != lapsed_.end()) {  // nobody changed it: still the caller's
      held_ = Held{caller, lapsed->second, now};
      lapsed_.erase(lapsed);
    }
  }
  if (held_ && held_->caller != caller) {
    if (changes) throw kautham::Error(refusal(now));
    return;
  }
  if (held_) {
    held_->last = now;
  } else if (changes) {
    for (const auto& [former, idle] : lapsed_)
      lost_[former] = "your lease lapsed after " + seconds(idle) + " without a request and " + name_of(caller) + " called " + service;
    lapsed_.clear();
  }
}

void SceneLease::served(const std::string& caller, Clock::time_point now) {
  if (held_ && held_->caller == caller) held_->last = now;
}

void SceneLease::take(const std::string& caller, double idle, Clock::time_point now) {
  expire(now);
  if (held_ && held_->caller != caller) throw kautham::Error(refusal(now));
  held_ = Held{caller, idle, now};
  lapsed_.erase(caller);
  lost_.erase(caller);
}

void SceneLease::release(const std::string& caller, Clock::time_point now) {
  expire(now);
  lapsed_.erase(caller);
  if (const auto lost = lost_.find(caller); lost != lost_.end()) {
    const std::string what = lost->second;
    lost_.erase(lost);
    throw kautham::Error(std::string(kPrefix) + "the scene was not yours throughout: " + what);
  }
  if (held_ && held_->caller == caller) held_.reset();
}

}  // namespace flextamp_nodes
