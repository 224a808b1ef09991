#pragma once
// Parameters of the One Euro filter (Casiez, Roussel, Vogel, CHI 2012): a first-order
// low-pass whose cutoff rises with speed, fc = min_cutoff + beta * |filtered derivative|.
// min_cutoff sets the jitter at rest, beta the lag in motion, d_cutoff smooths the derivative.

namespace vg::filter {

struct OneEuroParams {
  double min_cutoff_hz{1.0};
  double beta{0.0};  // per unit of speed: s/m for position, s/rad for orientation
  double d_cutoff_hz{1.0};
};

// Defaults measured on the reference scenario (docs/filter.md: default pattern at 30 cm,
// 640x480 37 deg camera, 0.05 px centroid noise, 60 Hz): a static device's jitter below
// 0.01 mm and 0.01 deg, lag at 0.5 m/s about 0.5 mm in steady state.
inline constexpr OneEuroParams kDefaultPositionParams{0.3, 300.0, 1.0};
inline constexpr OneEuroParams kDefaultOrientationParams{0.3, 15.0, 1.0};

// A sample more than this after the previous one restarts the filter (the device was lost).
inline constexpr double kDefaultResetGapS = 0.5;

}  // namespace vg::filter
