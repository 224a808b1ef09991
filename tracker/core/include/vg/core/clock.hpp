#pragma once
// Monotonic time: every frame and sample carries CLOCK_MONOTONIC nanoseconds (docs/design.md 4),
// the same clock V4L2 uses for its buffer timestamps, so latency is measurable end to end.
#include <cstdint>
#include <ctime>

namespace vg {

using Nanos = std::int64_t;

inline Nanos monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace vg
