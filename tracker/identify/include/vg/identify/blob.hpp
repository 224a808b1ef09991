#pragma once
// A detected bright spot, as identification needs it.
#include <opencv2/core/types.hpp>

namespace vg::identify {

struct Blob {
  cv::Point2d centroid;  // image pixels
  double area{0};        // pixels
  double peak{0};        // brightest pixel value (DN)
};

// Builds a Blob from any detector target with area/peak and a centre (or centroid) member,
// e.g. vg::detect::Target.
template <class Target>
Blob blob_from(const Target& t) {
  cv::Point2d c;
  if constexpr (requires { t.centre; })
    c = cv::Point2d(t.centre.x, t.centre.y);
  else
    c = cv::Point2d(t.centroid.x, t.centroid.y);
  return Blob{c, static_cast<double>(t.area), static_cast<double>(t.peak)};
}

}  // namespace vg::identify
