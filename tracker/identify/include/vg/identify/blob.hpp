#pragma once
// A detected bright spot, as identification needs it.
#include <opencv2/core/types.hpp>

namespace vg::identify {

struct Blob {
  cv::Point2d centroid;  // image pixels
  double area{0};        // pixels
  double peak{0};        // brightest pixel value (DN)
};

// Builds a Blob from any detector target with centroid/area/peak members (e.g. vg::detect).
template <class Target>
Blob blob_from(const Target& t) {
  return Blob{cv::Point2d(t.centroid.x, t.centroid.y), static_cast<double>(t.area),
              static_cast<double>(t.peak)};
}

}  // namespace vg::identify
