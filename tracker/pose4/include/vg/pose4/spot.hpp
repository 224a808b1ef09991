#pragma once
// A bright spot as the detector reports it: what the 4-DOF pose needs from a target.
#include <opencv2/core/types.hpp>

namespace vg::pose4 {

struct Spot {
  cv::Point2d centroid;  // image pixels (OpenCV convention: origin at the top-left pixel centre)
  double area{0};        // pixels
  double peak{0};        // brightest pixel value (DN)
};

// Builds a Spot from any detector target with centroid/area/peak members (e.g. vg::detect).
template <class Target>
Spot spot_from(const Target& t) {
  return Spot{cv::Point2d(t.centroid.x, t.centroid.y), static_cast<double>(t.area),
              static_cast<double>(t.peak)};
}

}  // namespace vg::pose4
