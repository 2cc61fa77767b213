// Time and memory limits of one planning call, checked by every stage: reading, parsing,
// grounding and search. Re-entrant: each call has its own.
#pragma once
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace ff {

// Seconds or MiB above this (or not finite) mean "no limit": 1e10 s would overflow the clock.
constexpr double kNoLimitAbove = 1e9;

class Deadline {
 public:
  explicit Deadline(double seconds);  // <= 0, NaN, infinite or above kNoLimitAbove: none
  bool passed() const;

 private:
  bool active_;
  std::chrono::steady_clock::time_point at_;
};

// Thrown by a stage that reaches a limit; plan_* turn it into PlanStatus::TimeLimit/MemoryLimit.
class LimitReached : public std::runtime_error {
 public:
  enum class Kind { Time, Memory };
  LimitReached(Kind kind, const char* stage)
      : std::runtime_error(std::string(kind == Kind::Time ? "time" : "memory") + " limit reached while " + stage),
        kind_(kind), stage_(stage) {}
  Kind kind() const { return kind_; }
  const char* stage() const { return stage_; }  // "parsing", "grounding", ...

 private:
  Kind kind_;
  const char* stage_;
};

// The deadline and a memory estimate: stages charge the bytes of what they build (parse trees,
// atoms, ground actions, formulas being expanded) and tick in their loops.
class Budget {
 public:
  Budget(double seconds, double memory_mb);  // memory_mb <= 0, NaN, infinite or huge: none
  const Deadline& deadline() const { return deadline_; }
  size_t memory_limit_bytes() const { return memory_limit_; }  // 0: none
  size_t charged_bytes() const { return charged_; }

  // Cheap enough for inner loops: looks at the clock every 1024th call.
  void tick(const char* stage) {
    if ((++ticks_ & 1023) == 0 && deadline_.passed()) throw LimitReached(LimitReached::Kind::Time, stage);
  }
  void charge(size_t bytes, const char* stage) {
    charged_ += bytes;
    if (memory_limit_ && charged_ > memory_limit_)
      throw LimitReached(LimitReached::Kind::Memory, stage);
  }
  void release(size_t bytes) { charged_ = bytes > charged_ ? 0 : charged_ - bytes; }

 private:
  Deadline deadline_;
  size_t memory_limit_;
  size_t charged_ = 0;
  unsigned long ticks_ = 0;
};

}  // namespace ff
