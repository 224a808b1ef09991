#pragma once
// Whether a device processor has a pose for a frame (DESIGN.md 5: tracking / lost /
// initialising, e.g. while the focal length or the screen is being calibrated).
#include <string_view>

namespace vg::device {

enum class TrackingState { Tracking, Lost, Initialising };

constexpr std::string_view to_string(TrackingState s) {
  switch (s) {
    case TrackingState::Tracking:
      return "tracking";
    case TrackingState::Lost:
      return "lost";
    case TrackingState::Initialising:
      return "initialising";
  }
  return "lost";
}

}  // namespace vg::device
