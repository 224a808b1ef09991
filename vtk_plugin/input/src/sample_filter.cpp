#include "vg/input/sample_filter.hpp"

#include <cmath>

#include "vg/record/validate.hpp"

namespace vg::input {

namespace {

template <std::size_t N>
double norm(const std::array<double, N>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

std::optional<std::string> check_position(const std::optional<std::array<double, 3>>& p,
                                          const Limits& limits) {
  if (!p || norm(*p) <= limits.max_position_m) return std::nullopt;
  return "position_m: " + std::to_string(norm(*p)) + " m from the camera (limit " +
         std::to_string(limits.max_position_m) + " m)";
}

}  // namespace

std::optional<std::string> SampleFilter::check(const record::Sample& sample) const {
  try {
    record::validate(sample);
  } catch (const record::InvalidSample& e) {
    return std::string(e.what());
  }
  return check_limits(sample);
}

std::optional<std::string> SampleFilter::check_limits(const record::Sample& sample) const {
  if (const auto* p6 = std::get_if<record::Pose6Sample>(&sample))
    return check_position(p6->position_m, limits_);
  if (const auto* p4 = std::get_if<record::Pose4Sample>(&sample))
    return check_position(p4->position_m, limits_);
  if (const auto* c = std::get_if<record::CursorSample>(&sample); c && c->screen_px) {
    const auto& px = *c->screen_px;
    const double m = limits_.cursor_margin_px;
    if (px[0] < -m || px[1] < -m || px[0] > limits_.screen_width_px + m ||
        px[1] > limits_.screen_height_px + m)
      return "screen_px: far outside the screen";
  }
  return std::nullopt;
}

}  // namespace vg::input
