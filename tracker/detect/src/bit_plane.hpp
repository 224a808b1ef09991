#pragma once
// The detectors' fast labelling (internal header): the bit-plane flood of
// bit_plane_labels.hpp where the CPU and the frame allow it, with its buffers kept across
// frames. When label() returns false the caller labels the runs (components.hpp) instead;
// both give the same components, sums and order.
#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "bit_plane_labels.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect::detail {

class BitPlane {
 public:
  // Labels `area` of a CV_8UC1 image with `grow` 0 (4-connectivity) or 1 (8), with the
  // Red-Blue middle junctions when asked. False when the flood is not used for this frame:
  // a scan ISA other than AVX-512BW (or no BMI2), a threshold outside 0..254, or a component
  // the lanes cannot hold.
  bool label(const cv::Mat& image, const cv::Rect& area, int threshold, int grow, bool junctions,
             ScanIsa isa);
  [[nodiscard]] std::span<const PlaneComponent> components() const { return {out_.data(), count_}; }

 private:
  std::vector<std::uint64_t> bits_;  // zero between calls
  std::vector<int> rows_;
  std::vector<PlaneComponent> out_;
  std::size_t count_{0};
};

[[nodiscard]] inline cv::Rect box_of(const PlaneComponent& part) {
  return {part.x0, part.y0, part.x1 - part.x0 + 1, part.y1 - part.y0 + 1};
}

// The binary centroid (components.hpp's Component::centroid, the same two divisions).
[[nodiscard]] inline cv::Point2d centroid_of(const PlaneComponent& part) {
  return {static_cast<double>(part.sum_x2) / (2.0 * part.area),
          static_cast<double>(part.sum_y) / part.area};
}

}  // namespace vg::detect::detail
