#pragma once
// Small builders of valid samples for the input tests.
#include <string>

#include "vg/record/samples.hpp"

namespace vg::input::testing {

inline record::Pose6Sample pose6(const std::string& device, std::int64_t frame, double x,
                                 double y = 0, double z = 0.6) {
  record::Pose6Sample s;
  s.header.device = device;
  s.header.frame = frame;
  s.header.capture_ns = frame * 16'666'667;
  s.state = record::TrackingState::Tracking;
  s.position_m = {x, y, z};
  s.quaternion_wxyz = {1, 0, 0, 0};
  s.euler_deg = {0, 0, 0};
  s.leds = 5;
  s.reproj_px = 0.1;
  return s;
}

inline record::TriggerSample trigger(const std::string& device, std::int64_t frame, bool pressed) {
  record::TriggerSample s;
  s.header.device = device;
  s.header.frame = frame;
  s.header.capture_ns = frame * 16'666'667;
  s.pressed = pressed;
  return s;
}

inline record::CursorSample cursor(const std::string& device, std::int64_t frame, double x,
                                   double y) {
  record::CursorSample s;
  s.header.device = device;
  s.header.frame = frame;
  s.header.capture_ns = frame * 16'666'667;
  s.visible = true;
  s.screen_px = {x, y};
  s.normalised = {x / 1024.0, y / 768.0};
  return s;
}

}  // namespace vg::input::testing
