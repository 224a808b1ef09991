#include "vg/record/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

namespace vg::record {
namespace {

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InvalidSample(field, what);
}

void check_finite(double v, const char* field, double max_abs) {
  require(std::isfinite(v), field, "not a finite number");
  require(std::fabs(v) <= max_abs, field,
          "absurd value " + std::to_string(v) + " (|x| > " + std::to_string(max_abs) + ")");
}

template <std::size_t N>
void check_finite(const std::array<double, N>& a, const char* field, double max_abs) {
  for (double v : a) check_finite(v, field, max_abs);
}

// Bytes of the UTF-8 sequence that starts with `lead`; 0 if no sequence starts with it.
std::size_t utf8_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead >> 5) == 0x6) return 2;
  if ((lead >> 4) == 0xE) return 3;
  if ((lead >> 3) == 0x1E) return 4;
  return 0;
}

// Text that reaches terminals, overlays and file names: UTF-8 without control characters (C0,
// DEL and C1, which terminals take for escape sequences).
void check_text(std::string_view text, const char* field) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8_length(lead);
    require(length > 0 && i + length <= text.size(), field, "not UTF-8 text");
    std::uint32_t code = length == 1 ? lead : lead & (0x7F >> length);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      require((next & 0xC0) == 0x80, field, "not UTF-8 text");
      code = (code << 6) | (next & 0x3F);
    }
    constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    require(code >= kSmallest[length] && code <= 0x10FFFF && (code < 0xD800 || code > 0xDFFF),
            field, "not UTF-8 text");
    if (code < 0x20 || (code >= 0x7F && code <= 0x9F)) {
      char name[8];
      std::snprintf(name, sizeof name, "%04X", static_cast<unsigned>(code));
      require(false, field, std::string("a control character (U+") + name + ") in the text");
    }
    i += length;
  }
}

void check_header(const SampleHeader& h) {
  require(!h.device.empty(), "device", "empty device id");
  require(h.device.size() <= kMaxDeviceIdLength, "device",
          "device id longer than " + std::to_string(kMaxDeviceIdLength) + " characters");
  check_text(h.device, "device");
  require(h.frame >= 0, "frame", "negative frame index");
  require(h.capture_ns >= 0, "stamp_ns", "negative capture stamp");
  require(h.publish_ns >= 0, "publish_ns", "negative publish stamp");
}

void check_unit_quaternion(const std::array<double, 4>& q) {
  check_finite(q, "quaternion_wxyz", 1.0 + kQuaternionNormTolerance);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  require(std::fabs(norm - 1.0) <= kQuaternionNormTolerance, "quaternion_wxyz",
          "not a unit quaternion (norm " + std::to_string(norm) + ")");
}

void check_leds(int leds) {
  require(leds >= 0 && leds <= kMaxLedsSeen, "leds", "LED count not in 0..64");
}

constexpr double kMaxAngleDeg = 360.0;
constexpr double kMaxScreenPx = 1e6;  // screen and camera coordinates
constexpr double kMaxNormalised = 1e3;

}  // namespace

void validate(const Pose6Sample& s) {
  check_header(s.header);
  check_leds(s.leds);
  if (s.state == TrackingState::Tracking) {
    require(s.position_m.has_value(), "position_m", "missing while tracking");
    require(s.quaternion_wxyz.has_value(), "quaternion_wxyz", "missing while tracking");
    require(s.euler_deg.has_value(), "euler_deg", "missing while tracking");
    check_finite(*s.position_m, "position_m", kMaxPositionM);
    check_unit_quaternion(*s.quaternion_wxyz);
    check_finite(*s.euler_deg, "euler_deg", kMaxAngleDeg);
    if (s.reproj_px) {
      check_finite(*s.reproj_px, "reproj_px", kMaxScreenPx);
      require(*s.reproj_px >= 0, "reproj_px", "negative reprojection error");
    }
  } else {
    const char* what = "a pose field on a sample that is not tracking";
    require(!s.position_m, "position_m", what);
    require(!s.quaternion_wxyz, "quaternion_wxyz", what);
    require(!s.euler_deg, "euler_deg", what);
    require(!s.reproj_px, "reproj_px", what);
  }
}

void validate(const Pose4Sample& s) {
  check_header(s.header);
  check_leds(s.leds);
  if (s.state == TrackingState::Tracking) {
    require(s.position_m.has_value(), "position_m", "missing while tracking");
    require(s.roll_deg.has_value(), "roll_deg", "missing while tracking");
    check_finite(*s.position_m, "position_m", kMaxPositionM);
    check_finite(*s.roll_deg, "roll_deg", kMaxAngleDeg);
  } else {
    const char* what = "a pose field on a sample that is not tracking";
    require(!s.position_m, "position_m", what);
    require(!s.roll_deg, "roll_deg", what);
  }
}

void validate(const TriggerSample& s) { check_header(s.header); }

void validate(const CursorSample& s) {
  check_header(s.header);
  if (s.visible) {
    require(s.screen_px.has_value(), "screen_px", "missing on a visible cursor");
    check_finite(*s.screen_px, "screen_px", kMaxScreenPx);
    if (s.normalised) check_finite(*s.normalised, "normalised", kMaxNormalised);
  } else {
    require(!s.screen_px, "screen_px", "a position on an invisible cursor");
    require(!s.normalised, "normalised", "a position on an invisible cursor");
  }
}

void validate(const ScreenSample& s) {
  check_header(s.header);
  for (const auto& c : s.corners_px) check_finite(c, "corners_px", kMaxScreenPx);
  bool any_nonzero = false;
  for (double h : s.homography) {
    require(std::isfinite(h), "homography", "not a finite number");
    any_nonzero = any_nonzero || h != 0.0;
  }
  require(any_nonzero, "homography", "all zero");
  const auto& h = s.homography;
  const double det = h[0] * (h[4] * h[8] - h[5] * h[7]) - h[1] * (h[3] * h[8] - h[5] * h[6]) +
                     h[2] * (h[3] * h[7] - h[4] * h[6]);
  double scale = 0;
  for (double v : h) scale = std::max(scale, std::fabs(v));
  require(std::fabs(det) > 1e-12 * scale * scale * scale, "homography",
          "singular (it maps the camera image onto a line or a point)");
  // 0 x 0: not known (a JSONL record may leave camera_size out); DDS samples always carry it.
  const bool unknown = s.camera_width == 0 && s.camera_height == 0;
  require(unknown || (s.camera_width >= 1 && s.camera_height >= 1 && s.camera_width <= 100000 &&
                      s.camera_height <= 100000),
          "camera_size", "not in 1..100000 (or 0 x 0 when not known)");
  if (!unknown) {
    for (const auto& c : s.corners_px) {
      require(c[0] >= -s.camera_width && c[0] <= 2.0 * s.camera_width && c[1] >= -s.camera_height &&
                  c[1] <= 2.0 * s.camera_height,
              "corners_px", "a corner further than one image size outside the camera image");
    }
  }
  require(s.screen_width > 0 && s.screen_height > 0 && s.screen_width <= 100000 &&
              s.screen_height <= 100000,
          "screen_size", "not in 1..100000");
}

void validate(const StatusSample& s) {
  check_header(s.header);
  const auto rate = [](double v, const char* field) {
    check_finite(v, field, 1e12);
    require(v >= 0, field, "negative");
  };
  rate(s.capture_rate_hz, "capture_rate_hz");
  rate(s.algorithm_rate_hz, "algorithm_rate_hz");
  rate(s.processing_us, "processing_us");
  rate(s.latency_us, "latency_us");
  require(s.message.size() <= 256, "message", "longer than 256 characters");
  check_text(s.message, "message");
}

namespace {

void check_observed_led(const ObservedLed& p) {
  require(p.led >= 0 && p.led < 64, "points", "LED index not in 0..63");
  check_finite(p.model_m, "points", kMaxModelM);
  check_finite(p.normalised, "points", kMaxNormalisedPoint);
  require(std::isfinite(p.sigma) && p.sigma > 0 && p.sigma <= 1.0, "points",
          "sigma not in (0, 1] (normalised units)");
}

void check_observed_leds(const std::vector<ObservedLed>& points) {
  require(points.size() <= kMaxObservedLeds, "points",
          std::to_string(points.size()) + " points, at most " + std::to_string(kMaxObservedLeds));
  std::uint64_t seen = 0;
  for (const ObservedLed& p : points) {
    check_observed_led(p);
    const std::uint64_t bit = std::uint64_t{1} << p.led;
    require((seen & bit) == 0, "points", "LED " + std::to_string(p.led) + " twice");
    seen |= bit;
  }
}

}  // namespace

void validate(const Observation6Sample& s) {
  check_header(s.header);
  require(!s.camera.empty(), "camera", "empty camera id");
  require(s.camera.size() <= kMaxDeviceIdLength, "camera",
          "camera id longer than " + std::to_string(kMaxDeviceIdLength) + " characters");
  check_text(s.camera, "camera");
  check_observed_leds(s.points);
  if (s.state == TrackingState::Tracking) {
    require(s.position_m.has_value(), "position_m", "missing while tracking");
    require(s.quaternion_wxyz.has_value(), "quaternion_wxyz", "missing while tracking");
    check_finite(*s.position_m, "position_m", kMaxPositionM);
    check_unit_quaternion(*s.quaternion_wxyz);
    require(s.points.size() >= 4, "points",
            "a single-view pose from " + std::to_string(s.points.size()) + " points (at least 4)");
  } else {
    const char* what = "a pose field on a sample that is not tracking";
    require(!s.position_m, "position_m", what);
    require(!s.quaternion_wxyz, "quaternion_wxyz", what);
  }
}

void validate(const Sample& sample) {
  std::visit([](const auto& s) { validate(s); }, sample);
}

const char* topic_of(const Sample& sample) noexcept {
  static constexpr const char* kNames[] = {"pose6",  "pose4",  "trigger",     "cursor",
                                           "screen", "status", "observation6"};
  static_assert(std::size(kNames) == std::variant_size_v<Sample>);
  return kNames[sample.index()];
}

}  // namespace vg::record
