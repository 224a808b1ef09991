#pragma once
// Monotonic time: every frame and sample carries CLOCK_MONOTONIC nanoseconds (docs/design.md 4),
// the same clock V4L2 uses for its buffer timestamps, so latency is measurable end to end.
#include <cstdint>
#include <ctime>
#include <optional>
#include <string>

namespace vg {

using Nanos = std::int64_t;

inline Nanos monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

inline Nanos realtime_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The clock the capture stamps a process publishes are on (docs/fusion.md, "Time base"):
// CLOCK_MONOTONIC (the default: one machine, or namespaces of one kernel), or CLOCK_REALTIME,
// which machines keep in step with PTP or chrony (--clock realtime of vg-tracker and vg-fuse).
// Inside a process every figure stays on CLOCK_MONOTONIC; only published stamps change.
enum class StampClock { Monotonic, Realtime };

inline const char* to_string(StampClock c) noexcept {
  return c == StampClock::Realtime ? "realtime" : "monotonic";
}

inline std::optional<StampClock> parse_stamp_clock(const std::string& text) {
  if (text == "monotonic") return StampClock::Monotonic;
  if (text == "realtime") return StampClock::Realtime;
  return std::nullopt;
}

inline Nanos now_on(StampClock c) noexcept {
  return c == StampClock::Realtime ? realtime_now_ns() : monotonic_now_ns();
}

// A CLOCK_MONOTONIC time of this machine on `c`: itself, or moved by the two clocks' offset now
// (read each time: chrony slews CLOCK_REALTIME, never CLOCK_MONOTONIC's rate much).
inline Nanos on_clock(StampClock c, Nanos monotonic_ns) noexcept {
  if (c == StampClock::Monotonic) return monotonic_ns;
  const Nanos mono = monotonic_now_ns();
  return monotonic_ns + (realtime_now_ns() - mono);
}

}  // namespace vg
