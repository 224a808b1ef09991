#pragma once
// Small helpers the ROI modes of the device processors share (internal to vg_device).
#include <cmath>

#include <opencv2/core/types.hpp>

namespace vg::device::detail {

inline double norm(cv::Point2d p) { return std::sqrt(p.x * p.x + p.y * p.y); }

// A blob touching a window edge that is not the image's edge may extend past the window: the
// window was too small to see the whole spot.
inline bool cut_by(const cv::Rect& box, const cv::Rect& window, const cv::Size& image) {
  return (box.x <= window.x && window.x > 0) || (box.y <= window.y && window.y > 0) ||
         (box.x + box.width >= window.x + window.width && window.x + window.width < image.width) ||
         (box.y + box.height >= window.y + window.height &&
          window.y + window.height < image.height);
}

}  // namespace vg::device::detail
