#pragma once
// The 6-DOF LED pattern in device coordinates and the labelled image points of one frame.
// Identification (which blob is which LED) happens elsewhere; this is its output contract.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

enum class Led : int { L1 = 0, L2, L3, L4, L5, Lt };
inline constexpr int kLedCount = 6;
inline constexpr std::array<Led, 4> kCornerLeds{Led::L2, Led::L3, Led::L4, Led::L5};

constexpr int index_of(Led led) { return static_cast<int>(led); }

// LED positions on the device plane (z = 0), metres.
struct PatternGeometry {
  std::array<Eigen::Vector2d, kLedCount> position_m;

  const Eigen::Vector2d& operator[](Led led) const {
    return position_m[static_cast<std::size_t>(index_of(led))];
  }
  // The built-in default of docs/design.md 4 (80 x 60 mm rectangle L2..L5, L1, Lt).
  static PatternGeometry default_pattern();
};

// Image points (pixels) of the LEDs identified in one frame; nullopt when not seen.
struct LedObservations {
  std::array<std::optional<Eigen::Vector2d>, kLedCount> px;

  std::optional<Eigen::Vector2d>& operator[](Led led) {
    return px[static_cast<std::size_t>(index_of(led))];
  }
  const std::optional<Eigen::Vector2d>& operator[](Led led) const {
    return px[static_cast<std::size_t>(index_of(led))];
  }
};

// Matched model (device plane) and image points.
struct Correspondences {
  std::vector<Eigen::Vector2d> model;
  std::vector<Eigen::Vector2d> image;
};

// L2..L5 (required: fails naming the first missing corner), then L1 and Lt when
// `with_interior` and visible (more points for the calibrated pose).
Expected<Correspondences> correspondences(const PatternGeometry& pattern,
                                          const LedObservations& seen, bool with_interior);

}  // namespace vg::pose6
