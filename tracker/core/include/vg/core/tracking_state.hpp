#pragma once
// Whether a device has a pose for a frame (docs/design.md 5: tracking / lost / initialising, e.g.
// while the focal length or the screen is being calibrated). One enum for the device
// processors and the published samples; header-only and free of OpenCV (target vg_core_state)
// so that the sample model (vg_record) can use it without the image types.
#include <optional>
#include <string_view>

namespace vg {

enum class TrackingState { Tracking, Lost, Initialising };

// "tracking" / "lost" / "initialising" (the JSONL spelling), and back (nullopt if unknown).
constexpr const char* to_string(TrackingState s) noexcept {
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

constexpr std::optional<TrackingState> tracking_state_from_string(std::string_view text) noexcept {
  if (text == "tracking") return TrackingState::Tracking;
  if (text == "lost") return TrackingState::Lost;
  if (text == "initialising") return TrackingState::Initialising;
  return std::nullopt;
}

}  // namespace vg
