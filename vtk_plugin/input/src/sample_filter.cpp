#include "vg/input/sample_filter.hpp"

#include <cmath>

#include "vg/record/validate.hpp"

namespace vg::input {

namespace {

template <std::size_t N>
bool all_finite(const std::array<double, N>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

template <std::size_t N>
double norm(const std::array<double, N>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

// Checks the record contract itself too, so the filter holds even for samples that did not
// come through the DDS layer's validation.
std::optional<std::string> check_position(const std::optional<std::array<double, 3>>& p,
                                          const Limits& limits) {
  if (!p) return std::nullopt;
  if (!all_finite(*p)) return "position_m: not finite";
  if (norm(*p) > limits.max_position_m) {
    return "position_m: " + std::to_string(norm(*p)) + " m from the camera (limit " +
           std::to_string(limits.max_position_m) + " m)";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> SampleFilter::check(const record::Sample& sample) const {
  try {
    record::validate(sample);
  } catch (const record::InvalidSample& e) {
    return std::string(e.what());
  }
  if (const auto* p6 = std::get_if<record::Pose6Sample>(&sample)) {
    if (auto why = check_position(p6->position_m, limits_)) return why;
    if (p6->quaternion_wxyz && !all_finite(*p6->quaternion_wxyz)) {
      return "quaternion_wxyz: not finite";
    }
    if (p6->quaternion_wxyz && std::abs(norm(*p6->quaternion_wxyz) - 1.0) > 1e-2) {
      return "quaternion_wxyz: not a unit quaternion";
    }
    if (p6->state == record::TrackingState::Tracking && (!p6->position_m || !p6->quaternion_wxyz)) {
      return "tracking pose6 without position_m or quaternion_wxyz";
    }
  } else if (const auto* p4 = std::get_if<record::Pose4Sample>(&sample)) {
    if (auto why = check_position(p4->position_m, limits_)) return why;
    if (p4->roll_deg && !std::isfinite(*p4->roll_deg)) return "roll_deg: not finite";
    if (p4->state == record::TrackingState::Tracking && (!p4->position_m || !p4->roll_deg)) {
      return "tracking pose4 without position_m or roll_deg";
    }
  } else if (const auto* c = std::get_if<record::CursorSample>(&sample)) {
    if (c->screen_px) {
      const auto& px = *c->screen_px;
      if (!all_finite(px)) return "screen_px: not finite";
      const double m = limits_.cursor_margin_px;
      if (px[0] < -m || px[1] < -m || px[0] > limits_.screen_width_px + m ||
          px[1] > limits_.screen_height_px + m) {
        return "screen_px: far outside the screen";
      }
    } else if (c->visible) {
      return "visible cursor without screen_px";
    }
  } else if (const auto* s = std::get_if<record::ScreenSample>(&sample)) {
    if (!all_finite(s->homography)) return "homography: not finite";
    if (s->screen_width <= 0 || s->screen_height <= 0) return "screen size: not positive";
  }
  return std::nullopt;
}

}  // namespace vg::input
