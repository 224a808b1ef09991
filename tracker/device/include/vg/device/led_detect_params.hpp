#pragma once
// The LED detection defaults the 4-DOF and 6-DOF mice share (default_mouse4d_processing and
// default_mouse6d_processing start from them): the measurement protocol's threshold of 25 DN,
// at least 2 bright pixels (a lone hot or noisy pixel is not an LED), at most 5000 (a lamp or
// a window), 64 targets at most, intensity-weighted centres.
#include "vg/detect/detect_params.hpp"

namespace vg::device {

inline detect::DetectParams default_led_detect_params() {
  detect::DetectParams p;
  p.threshold = 25;
  p.min_area = 2;
  p.max_area = 5000;
  p.max_targets = 64;
  p.refinement = detect::Refinement::weighted;
  return p;
}

}  // namespace vg::device
