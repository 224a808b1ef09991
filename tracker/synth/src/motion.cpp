#include "vg/synth/motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace vg::synth {

Motion::Motion(std::string name, std::int64_t frame_count, Function at)
    : name_(std::move(name)), frame_count_(frame_count), at_(std::move(at)) {
  if (!at_) throw std::invalid_argument("motion '" + name_ + "' has no pose function");
}

Motion static_motion(const Pose& pose, std::int64_t frame_count) {
  return Motion("static", frame_count, [pose](double) { return MotionSample{pose, false}; });
}

Pose grid_pose(const GridSpec& spec, std::int64_t index) {
  const std::int64_t per_plane = static_cast<std::int64_t>(spec.points) * spec.points;
  const auto depth = static_cast<std::size_t>(index / per_plane);
  const std::int64_t within = index % per_plane;
  const double col = static_cast<double>(within % spec.points);
  const double row = static_cast<double>(within / spec.points);
  const double step = spec.points > 1 ? 2.0 / (spec.points - 1) : 0.0;
  const double z = spec.depths_m.at(depth);
  const double scale =
      spec.extent_reference_depth_m > 0.0 ? z / spec.extent_reference_depth_m : 1.0;
  const double x = spec.points > 1 ? scale * spec.half_extent_x_m * (-1.0 + step * col) : 0.0;
  const double y = spec.points > 1 ? scale * spec.half_extent_y_m * (-1.0 + step * row) : 0.0;
  return Pose::from_euler_deg(spec.rx_deg, spec.ry_deg, spec.rz_deg, {x, y, z});
}

Motion grid_motion(const GridSpec& spec) {
  if (spec.points < 1 || spec.points > 101)
    throw std::invalid_argument("grid: points per side must be in 1..101");
  if (spec.depths_m.empty()) throw std::invalid_argument("grid: at least one depth is needed");
  for (double z : spec.depths_m)
    if (!(z > 0.0) || !std::isfinite(z)) throw std::invalid_argument("grid: depths must be > 0");
  if (spec.frames_per_point < 1) throw std::invalid_argument("grid: frames_per_point must be >= 1");
  if (!(spec.extent_reference_depth_m >= 0.0) || !std::isfinite(spec.extent_reference_depth_m))
    throw std::invalid_argument("grid: extent_reference_depth_m must be >= 0");
  const std::int64_t points = static_cast<std::int64_t>(spec.points) * spec.points *
                              static_cast<std::int64_t>(spec.depths_m.size());
  const std::int64_t frames = points * spec.frames_per_point;
  return Motion("grid", frames, [spec, points](double t) {
    const auto frame = static_cast<std::int64_t>(std::floor(std::max(0.0, t)));
    const std::int64_t index = std::min(points - 1, frame / spec.frames_per_point);
    return MotionSample{grid_pose(spec, index), false};
  });
}

namespace {

MotionSample lissajous_at(const LissajousSpec& s, double t) {
  const double phase = 2.0 * std::numbers::pi * t / s.period_frames;
  constexpr std::array<double, 3> kOffset{std::numbers::pi / 2.0, 0.0, std::numbers::pi / 3.0};
  Eigen::Vector3d dp;
  std::array<double, 3> angle{};
  for (std::size_t i = 0; i < 3; ++i) {
    dp[static_cast<Eigen::Index>(i)] =
        s.amplitude_m[i] * std::sin(s.frequency[i] * phase + kOffset[i]);
    angle[i] = s.angle_amplitude_deg[i] * std::sin(s.angle_frequency[i] * phase + kOffset[2 - i]);
  }
  const Pose wobble = Pose::from_euler_deg(angle[0], angle[1], angle[2], Eigen::Vector3d::Zero());
  MotionSample m;
  m.pose.R = s.centre.R * wobble.R;
  m.pose.t = s.centre.t + dp;
  if (s.trigger_period > 0) {
    const auto frame = static_cast<std::int64_t>(std::floor(std::max(0.0, t)));
    m.trigger = frame % s.trigger_period < s.trigger_on;
  }
  return m;
}

}  // namespace

Motion lissajous_motion(const LissajousSpec& spec, std::int64_t frame_count) {
  if (!(spec.period_frames > 0.0) || !std::isfinite(spec.period_frames))
    throw std::invalid_argument("lissajous: period_frames must be > 0");
  if (spec.trigger_period < 0 || spec.trigger_on < 0)
    throw std::invalid_argument("lissajous: trigger period and on-time must be >= 0");
  return Motion("lissajous", frame_count, [spec](double t) { return lissajous_at(spec, t); });
}

double lissajous_peak_speed(const LissajousSpec& spec, double fps) {
  double peak = 0.0;
  const int samples = 4000;
  const double dt = spec.period_frames / samples;
  Eigen::Vector3d prev = lissajous_at(spec, 0.0).pose.t;
  for (int k = 1; k <= samples; ++k) {
    const Eigen::Vector3d p = lissajous_at(spec, k * dt).pose.t;
    peak = std::max(peak, (p - prev).norm() / dt * fps);
    prev = p;
  }
  return peak;
}

}  // namespace vg::synth
