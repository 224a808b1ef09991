#pragma once
// Settings shared by every detector.
#include <cstddef>
#include <limits>

namespace vg::detect {

enum class Connectivity { four = 4, eight = 8 };

enum class Refinement {
  none,      // the detector's own centre (blob: binary centroid; Red-Blue: the junction of
             // the half-pixel run centres, the thesis's quarter-pixel claim)
  binary,    // centroid of the target's bright pixels: best for large flat targets
  weighted,  // background-subtracted intensity-weighted centroid over the target's window:
             // best for spots (LEDs, laser dots), whose profile carries the sub-pixel centre
};

struct DetectParams {
  int threshold{128};  // a pixel is bright when its value is strictly greater
  int min_area{1};     // targets with fewer bright pixels are dropped (noise)
  int max_area{std::numeric_limits<int>::max()};  // larger ones too (saturated areas)
  // At most this many targets are returned; the others are counted in Detections::found.
  std::size_t max_targets{1024};
  Connectivity connectivity{Connectivity::eight};  // blob detector only
  Refinement refinement{Refinement::weighted};
  // Weighted refinement: the window is the target's box grown by this many pixels; the
  // background is this value, or (when negative) the mean of the window's outer ring.
  int refine_margin{1};
  int background{-1};
  bool reject_border{false};  // drop targets whose box touches the edge of the searched area
};

}  // namespace vg::detect
