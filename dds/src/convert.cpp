#include "vg/dds/convert.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace vg::dds {
namespace {

using record::TrackingState;

vg_msg_TrackingState to_wire(TrackingState s) {
  switch (s) {
    case TrackingState::Tracking:
      return vg_msg_TRACKING;
    case TrackingState::Lost:
      return vg_msg_LOST;
    case TrackingState::Initialising:
      return vg_msg_INITIALISING;
  }
  return vg_msg_LOST;
}

TrackingState from_wire(vg_msg_TrackingState s) {
  switch (s) {
    case vg_msg_TRACKING:
      return TrackingState::Tracking;
    case vg_msg_INITIALISING:
      return TrackingState::Initialising;
    case vg_msg_LOST:
      break;
  }
  return TrackingState::Lost;
}

template <std::size_t N>
void copy_string(char (&dst)[N], const std::string& src) {
  // validate() has checked the length; a bounded copy keeps this safe regardless.
  const std::size_t n = std::min(src.size(), N - 1);
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

template <std::size_t N>
std::string read_string(const char (&src)[N]) {
  return std::string(src, strnlen(src, N));
}

template <class Wire>
record::SampleHeader get_header(const Wire& w) {
  return {read_string(w.device_id), w.frame, w.capture_ns, w.publish_ns};
}

template <std::size_t N>
void put(double (&dst)[N], const std::optional<std::array<double, N>>& src) {
  for (std::size_t i = 0; i < N; ++i) dst[i] = src ? (*src)[i] : 0.0;
}

template <std::size_t N>
std::array<double, N> get(const double (&src)[N]) {
  std::array<double, N> out{};
  std::copy(src, src + N, out.begin());
  return out;
}

template <class S>
S checked(S s) {
  record::validate(s);
  return s;
}

// The wire struct of a valid sample with its header filled in (the rest zero).
// Throws record::InvalidSample.
template <class S>
WireOfT<S> wire_with_header(const S& s) {
  record::validate(s);
  WireOfT<S> w{};
  copy_string(w.device_id, s.header.device);
  w.frame = s.header.frame;
  w.capture_ns = s.header.capture_ns;
  w.publish_ns = s.header.publish_ns;
  return w;
}

// What pose6 and pose4 have in common: header, state, LED count, position.
template <class S>
WireOfT<S> pose_to_wire(const S& s) {
  WireOfT<S> w = wire_with_header(s);
  w.state = to_wire(s.state);
  put(w.position_m, s.position_m);
  w.leds_seen = static_cast<std::uint16_t>(s.leds);
  return w;
}

template <class S, class Wire>
S pose_from_wire(const Wire& w) {
  S s;
  s.header = get_header(w);
  s.state = from_wire(w.state);
  s.leds = w.leds_seen;
  if (s.state == TrackingState::Tracking) s.position_m = get(w.position_m);
  return s;
}

}  // namespace

vg_msg_Pose6 to_wire(const record::Pose6Sample& s) {
  vg_msg_Pose6 w = pose_to_wire(s);
  put(w.quaternion_wxyz, s.quaternion_wxyz);
  put(w.euler_deg, s.euler_deg);
  w.reproj_px = s.reproj_px.value_or(0.0);
  return w;
}

record::Pose6Sample from_wire(const vg_msg_Pose6& w) {
  auto s = pose_from_wire<record::Pose6Sample>(w);
  if (s.state == TrackingState::Tracking) {
    s.quaternion_wxyz = get(w.quaternion_wxyz);
    s.euler_deg = get(w.euler_deg);
    s.reproj_px = w.reproj_px;
  }
  return checked(std::move(s));
}

vg_msg_Pose4 to_wire(const record::Pose4Sample& s) {
  vg_msg_Pose4 w = pose_to_wire(s);
  w.roll_deg = s.roll_deg.value_or(0.0);
  return w;
}

record::Pose4Sample from_wire(const vg_msg_Pose4& w) {
  auto s = pose_from_wire<record::Pose4Sample>(w);
  if (s.state == TrackingState::Tracking) s.roll_deg = w.roll_deg;
  return checked(std::move(s));
}

vg_msg_Trigger to_wire(const record::TriggerSample& s) {
  vg_msg_Trigger w = wire_with_header(s);
  w.pressed = s.pressed;
  return w;
}

record::TriggerSample from_wire(const vg_msg_Trigger& w) {
  return checked(record::TriggerSample{get_header(w), w.pressed});
}

vg_msg_Cursor to_wire(const record::CursorSample& s) {
  vg_msg_Cursor w = wire_with_header(s);
  w.visible = s.visible;
  put(w.screen_px, s.screen_px);
  put(w.normalised, s.normalised);
  return w;
}

record::CursorSample from_wire(const vg_msg_Cursor& w) {
  record::CursorSample s;
  s.header = get_header(w);
  s.visible = w.visible;
  if (s.visible) {
    s.screen_px = get(w.screen_px);
    s.normalised = get(w.normalised);
  }
  return checked(std::move(s));
}

vg_msg_Screen to_wire(const record::ScreenSample& s) {
  vg_msg_Screen w = wire_with_header(s);
  for (std::size_t i = 0; i < 4; ++i) {
    w.corners_px[2 * i] = s.corners_px[i][0];
    w.corners_px[2 * i + 1] = s.corners_px[i][1];
  }
  std::copy(s.homography.begin(), s.homography.end(), w.homography);
  w.camera_width = static_cast<std::uint32_t>(s.camera_width);
  w.camera_height = static_cast<std::uint32_t>(s.camera_height);
  w.screen_width = static_cast<std::uint32_t>(s.screen_width);
  w.screen_height = static_cast<std::uint32_t>(s.screen_height);
  return w;
}

record::ScreenSample from_wire(const vg_msg_Screen& w) {
  record::ScreenSample s;
  s.header = get_header(w);
  for (std::size_t i = 0; i < 4; ++i)
    s.corners_px[i] = {w.corners_px[2 * i], w.corners_px[2 * i + 1]};
  s.homography = get(w.homography);
  const auto to_int = [](std::uint32_t v) {
    return static_cast<int>(std::min<std::uint32_t>(v, 1u << 30));
  };
  s.camera_width = to_int(w.camera_width);
  s.camera_height = to_int(w.camera_height);
  s.screen_width = to_int(w.screen_width);
  s.screen_height = to_int(w.screen_height);
  if (s.camera_width == 0 || s.camera_height == 0) {
    throw record::InvalidSample("camera_size", "0 x 0: a tracker always sends its camera's size");
  }
  return checked(std::move(s));
}

namespace {

// The counters and rates, spelled alike in record::StatusSample and vg_msg_Status.
template <class To, class From>
void copy_status_figures(To& to, const From& from) {
  to.frames_in = from.frames_in;
  to.frames_processed = from.frames_processed;
  to.capture_rate_hz = from.capture_rate_hz;
  to.algorithm_rate_hz = from.algorithm_rate_hz;
  to.processing_us = from.processing_us;
  to.latency_us = from.latency_us;
}

}  // namespace

vg_msg_Status to_wire(const record::StatusSample& s) {
  record::validate(s);
  vg_msg_Status w{};
  copy_string(w.device_id, s.header.device);
  w.stamp_ns = s.header.publish_ns;
  w.state = to_wire(s.state);
  copy_status_figures(w, s);
  copy_string(w.message, s.message);
  return w;
}

record::StatusSample from_wire(const vg_msg_Status& w) {
  record::StatusSample s;
  // The status topic carries no frame or capture stamp: frame = frames processed.
  s.header = {read_string(w.device_id),
              static_cast<std::int64_t>(std::min<std::uint64_t>(w.frames_processed, INT64_MAX)), 0,
              w.stamp_ns};
  s.state = from_wire(w.state);
  copy_status_figures(s, w);
  s.message = read_string(w.message);
  return checked(std::move(s));
}

}  // namespace vg::dds
