#pragma once
// A bright spot as the detector reports it: what the 4-DOF pose needs from a target.
#include <opencv2/core/types.hpp>

namespace vg::pose4 {

struct Spot {
  cv::Point2d centroid;  // image pixels (OpenCV convention: origin at the top-left pixel centre)
  double area{0};        // pixels
  double peak{0};        // brightest pixel value (DN)
};

// Builds a Spot from any detector target with area/peak and a centre (or centroid) member,
// e.g. vg::detect::Target.
template <class Target>
Spot spot_from(const Target& t) {
  cv::Point2d c;
  if constexpr (requires { t.centre; })
    c = cv::Point2d(t.centre.x, t.centre.y);
  else
    c = cv::Point2d(t.centroid.x, t.centroid.y);
  return Spot{c, static_cast<double>(t.area), static_cast<double>(t.peak)};
}

}  // namespace vg::pose4
