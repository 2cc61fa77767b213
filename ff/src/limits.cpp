#include "ff/limits.h"

#include <cmath>

namespace ff {
namespace {

bool is_limit(double v) { return std::isfinite(v) && v > 0 && v <= kNoLimitAbove; }

}  // namespace

Deadline::Deadline(double seconds)
    : active_(is_limit(seconds)),
      at_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(active_ ? seconds : 0))) {}

bool Deadline::passed() const { return active_ && std::chrono::steady_clock::now() >= at_; }

Budget::Budget(double seconds, double memory_mb)
    : deadline_(seconds), memory_limit_(is_limit(memory_mb) ? static_cast<size_t>(memory_mb * 1048576.0) : 0) {}

}  // namespace ff
