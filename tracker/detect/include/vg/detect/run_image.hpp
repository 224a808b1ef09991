#pragma once
// Run-length encoding of the bright pixels (value > threshold) of an image area: the building
// block of both detectors. Rows are scanned with SIMD blocks of 64 pixels that are skipped in
// one test when dark, so the cost is one read of the area plus work per run.
#include <cstddef>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace vg::detect {

struct Run {
  int x0;  // first bright pixel (full-image column)
  int x1;  // last bright pixel, inclusive
  int y;   // full-image row
};

class RunImage {
 public:
  // Encodes `area` of a CV_8UC1 image (the caller has validated both). Buffers are reused.
  void encode(const cv::Mat& image, const cv::Rect& area, int threshold);

  [[nodiscard]] std::size_t size() const noexcept { return runs_.size(); }
  [[nodiscard]] const Run& operator[](std::size_t i) const noexcept { return runs_[i]; }
  // Index range [row_begin(y), row_begin(y + 1)) of the runs of full-image row y.
  [[nodiscard]] int row_begin(int y) const noexcept {
    return row_begin_[static_cast<std::size_t>(y - y0_)];
  }
  // Pointer to the first run of full-image row y (y may be end_row(): one past the last run).
  [[nodiscard]] const Run* row_data(int y) const noexcept { return runs_.data() + row_begin(y); }
  [[nodiscard]] int first_row() const noexcept { return y0_; }
  [[nodiscard]] int end_row() const noexcept { return y0_ + rows_; }
  // The run of row y that contains column x, or -1.
  [[nodiscard]] int find(int y, int x) const noexcept;
  // The first run of row y that overlaps columns [x0, x1], or -1.
  [[nodiscard]] int find_overlap(int y, int x0, int x1) const noexcept;

 private:
  std::vector<Run> runs_;
  std::vector<int> row_begin_;
  int y0_{0};
  int rows_{0};
};

}  // namespace vg::detect
