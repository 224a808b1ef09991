#include "vg/input/device_health.hpp"

namespace vg::input {

const char* to_string(DeviceState state) noexcept {
  switch (state) {
    case DeviceState::NeverSeen:
      return "no samples";
    case DeviceState::Initialising:
      return "initialising";
    case DeviceState::Tracking:
      return "tracking";
    case DeviceState::Lost:
      return "lost";
  }
  return "?";
}

void DeviceHealth::on_sample(record::TrackingState state, Clock::time_point now) {
  // A timeout that elapsed before this sample was a loss episode of its own.
  if (!in_lost_ && reported_ == DeviceState::Tracking && now - last_sample_ > lost_after_) {
    ++episodes_;
  }
  last_sample_ = now;
  tracker_gone_ = false;
  switch (state) {
    case record::TrackingState::Tracking:
      reported_ = DeviceState::Tracking;
      in_lost_ = false;
      break;
    case record::TrackingState::Initialising:
      reported_ = DeviceState::Initialising;
      break;
    case record::TrackingState::Lost:
      if (!in_lost_) ++episodes_;
      reported_ = DeviceState::Lost;
      in_lost_ = true;
      break;
  }
}

void DeviceHealth::on_tracker_gone() {
  if (reported_ == DeviceState::NeverSeen) return;
  if (!in_lost_) ++episodes_;
  in_lost_ = true;
  tracker_gone_ = true;
}

DeviceState DeviceHealth::state(Clock::time_point now) const {
  if (reported_ == DeviceState::NeverSeen) return reported_;
  if (tracker_gone_ || in_lost_) return DeviceState::Lost;
  if (now - last_sample_ > lost_after_) return DeviceState::Lost;
  return reported_;
}

std::uint64_t DeviceHealth::lost_episodes(Clock::time_point now) const {
  const bool timed_out =
      !in_lost_ && reported_ == DeviceState::Tracking && now - last_sample_ > lost_after_;
  return episodes_ + (timed_out ? 1 : 0);
}

}  // namespace vg::input
