#pragma once
// Connected components of the runs of a RunImage (internal header, shared by both
// detectors): one pass in raster order joins each run to the runs of the row above that it
// touches (union-find, the smaller index stays the root) and adds its pixels to the
// component's sums at once, so each component's area, box, moments and peak are ready when
// the pass ends.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "run_peak.hpp"
#include "vg/detect/run_image.hpp"
#include "vg/detect/target.hpp"

namespace vg::detect::detail {

struct Component {
  std::int64_t sum_x2;  // sum over pixels of 2x (integer run centres)
  std::int64_t sum_y;
  int area;
  int x0, y0, x1, y1;
  int parent;  // itself for a root; merged parts point towards their root
  PeakAcc peak;

  [[nodiscard]] cv::Rect box() const { return {x0, y0, x1 - x0 + 1, y1 - y0 + 1}; }
  [[nodiscard]] cv::Point2d centroid() const {
    return {static_cast<double>(sum_x2) / (2.0 * area), static_cast<double>(sum_y) / area};
  }
};

// The target a component makes: its area, box and peak, centred on its binary centroid.
inline Target target_of(const Component& part) {
  Target t;
  t.area = part.area;
  t.bbox = part.box();
  t.peak = part.peak.value();
  t.centre = part.centroid();
  return t;
}

class Components {
 public:
  // grow: 0 joins runs whose columns overlap (4-connectivity), 1 also diagonal ones (8).
  void label(const cv::Mat& image, const RunImage& runs, int grow);

  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] bool is_root(std::size_t c) const noexcept {
    return parts_[c].parent == static_cast<int>(c);
  }
  [[nodiscard]] const Component& operator[](std::size_t c) const noexcept { return parts_[c]; }
  // The root component of run `r` (valid after label()).
  [[nodiscard]] int of_run(std::size_t r) { return root(label_[r]); }

 private:
  int root(int c) {
    while (parts_[static_cast<std::size_t>(c)].parent != c) {
      int& p = parts_[static_cast<std::size_t>(c)].parent;
      p = parts_[static_cast<std::size_t>(p)].parent;  // path halving
      c = p;
    }
    return c;
  }
  int merge(int a, int b);

  std::vector<Component> parts_;  // the first count_ are this frame's
  std::size_t count_{0};
  std::vector<int> label_;  // per run
};

}  // namespace vg::detect::detail
