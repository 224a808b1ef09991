#pragma once
// Scripted motions of a device: per-frame pose and trigger state, as a function of (possibly
// fractional) frame time so motion blur can sample inside the exposure.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vg/synth/pose.hpp"

namespace vg::synth {

struct MotionSample {
  Pose pose;
  bool trigger{false};
};

class Motion {
 public:
  using Function = std::function<MotionSample(double frame_time)>;

  Motion() = default;  // a static frontal pose at 0.5 m, endless
  Motion(std::string name, std::int64_t frame_count, Function at);

  // frame_time in frames (frame k's exposure starts at k); frame_count < 0: endless.
  MotionSample at(double frame_time) const { return at_(frame_time); }
  std::int64_t frame_count() const { return frame_count_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_{"static"};
  std::int64_t frame_count_{-1};
  Function at_{[](double) { return MotionSample{}; }};
};

Motion static_motion(const Pose& pose, std::int64_t frame_count = -1);

// The thesis's accuracy grid (1.4): points x points positions spaced uniformly over
// [-half_extent, +half_extent] in X and Y on planes parallel to the image at each depth, the
// orientation fixed; each position held for frames_per_point frames. Row-major per depth
// (X fastest), depths in the given order.
struct GridSpec {
  int points{5};
  double half_extent_x_m{0.1};
  double half_extent_y_m{0.075};
  std::vector<double> depths_m{0.3, 0.5, 0.7};
  double rx_deg{0.0}, ry_deg{0.0}, rz_deg{0.0};
  int frames_per_point{1};
  // > 0: the half extents are those at this depth and scale with depth (the same field of
  // view at every depth, so a grid that keeps the device in view at one depth does at all).
  double extent_reference_depth_m{0.0};
};
Motion grid_motion(const GridSpec& spec);
// Position of grid point `index` (0-based, index < points^2 * depths).
Pose grid_pose(const GridSpec& spec, std::int64_t index);

// Smooth trajectory: position and orientation follow Lissajous curves around a centre pose.
// Position amplitude per axis (m) and frequency ratios; orientation amplitude (deg) per axis.
// `speed_scale` multiplies every frequency; the base period is period_frames frames.
struct LissajousSpec {
  Pose centre{Pose::from_euler_deg(0, 0, 0, {0.0, 0.0, 0.5})};
  std::array<double, 3> amplitude_m{0.08, 0.06, 0.05};
  std::array<double, 3> frequency{3.0, 2.0, 1.0};
  std::array<double, 3> angle_amplitude_deg{15.0, 15.0, 20.0};
  std::array<double, 3> angle_frequency{1.0, 2.0, 3.0};
  double period_frames{600.0};
  // Trigger: pressed for trigger_on frames out of every trigger_period frames (0: never).
  int trigger_period{0};
  int trigger_on{0};
};
Motion lissajous_motion(const LissajousSpec& spec, std::int64_t frame_count);

// Peak linear speed (m/s) of a Lissajous motion at `fps` frames per second.
double lissajous_peak_speed(const LissajousSpec& spec, double fps);

}  // namespace vg::synth
