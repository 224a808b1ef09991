#pragma once
// The output of the 4-DOF pose: position of the LED midpoint and roll, or a lost state.
#include <array>
#include <optional>
#include <string_view>

#include <opencv2/core/matx.hpp>

namespace vg::pose4 {

struct Pose4 {
  cv::Vec3d position_m;  // camera frame (x right, y down, z forward), metres
  double roll_rad{0};    // A->B direction about camera z from image +u
};

enum class LostReason {
  None,
  TooFewLeds,     // fewer than two plausible LEDs
  TooManyLeds,    // more than two plausible LEDs and no one pair chosen: refuse to guess
  MarkAmbiguous,  // marked device, but neither spot is clearly the marked one
  Degenerate,     // the two spots coincide or project outside the valid model
};

std::string_view to_string(LostReason reason);

struct Quality {
  int spots_in{0};              // spots given to the estimator
  int plausible_leds{0};        // spots that belong to a plausible pair
  double baseline_px{0};        // distance between the two spots (distorted image)
  double area_ratio{0};         // larger / smaller spot area (>= 1)
  double peak_ratio{0};         // brighter / dimmer peak (>= 1)
  bool full_roll_range{false};  // roll in (-180, 180] (marked LED found), else (-90, 90]
  // When the device's LED diameter is known: depth from the apparent spot size, and the tilt
  // (yaw/pitch out of the image plane) that explains its disagreement with the baseline depth.
  std::optional<double> size_depth_m;
  std::optional<double> tilt_from_size_rad;
};

struct Result {
  std::optional<Pose4> pose;  // present only when tracking
  LostReason reason{LostReason::None};
  Quality quality;
  std::array<int, 2> spot_index{-1, -1};  // indices of A and B in the input spots

  bool tracking() const { return pose.has_value(); }
};

}  // namespace vg::pose4
