#pragma once
// Whether a device's samples can be trusted now. A device is lost when its last sample says
// "lost", when no sample came for `lost_after`, or when DDS reports its tracker gone (the
// device's instance has no live writer: lease expired or writer closed). While lost the scene
// holds its last state; the first tracking sample resumes.
#include <chrono>
#include <cstdint>

#include "vg/record/samples.hpp"

namespace vg::input {

enum class DeviceState { NeverSeen, Initialising, Tracking, Lost };

const char* to_string(DeviceState state) noexcept;

class DeviceHealth {
 public:
  using Clock = std::chrono::steady_clock;
  explicit DeviceHealth(Clock::duration lost_after = std::chrono::milliseconds(500))
      : lost_after_(lost_after) {}

  void on_sample(record::TrackingState state, Clock::time_point now);
  void on_tracker_gone();
  DeviceState state(Clock::time_point now) const;
  // Times the device went from usable to lost (a timeout counts once).
  std::uint64_t lost_episodes(Clock::time_point now) const;

 private:
  Clock::duration lost_after_;
  DeviceState reported_{DeviceState::NeverSeen};
  Clock::time_point last_sample_{};
  bool tracker_gone_{false};
  std::uint64_t episodes_{0};  // completed by explicit loss; a pending timeout adds one
  bool in_lost_{false};
};

}  // namespace vg::input
