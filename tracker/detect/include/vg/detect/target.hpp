#pragma once
// One detected bright target (an LED, a laser spot, an inverted calibration square): what the
// detector finds and what identification (vg::identify) and the 4-DOF pose (vg::pose4) read.
#include <cstdint>

#include <opencv2/core/types.hpp>

namespace vg::detect {

struct Target {
  // Sub-pixel centre in OpenCV image coordinates: (0, 0) is the centre of the top-left pixel.
  // A refinement (windowed centroid, spot fit) may replace the detector's centre.
  cv::Point2d centre;
  int area{0};           // pixels above the threshold
  cv::Rect bbox;         // of the pixels above the threshold, in full-image coordinates
  std::uint8_t peak{0};  // brightest pixel value of the target (DN)
};

}  // namespace vg::detect
