#include "components.hpp"

#include <algorithm>

namespace vg::detect::detail {

int Components::merge(int a, int b) {
  if (a == b) return a;
  if (b < a) std::swap(a, b);
  Component& to = parts_[static_cast<std::size_t>(a)];
  Component& from = parts_[static_cast<std::size_t>(b)];
  from.parent = a;
  to.sum_x2 += from.sum_x2;
  to.sum_y += from.sum_y;
  to.area += from.area;
  to.x0 = std::min(to.x0, from.x0);
  to.y0 = std::min(to.y0, from.y0);
  to.x1 = std::max(to.x1, from.x1);
  to.y1 = std::max(to.y1, from.y1);
  to.peak.merge(from.peak);
  return a;
}

void Components::label(const cv::Mat& image, const RunImage& runs, int grow) {
  const std::size_t n = runs.size();
  if (label_.size() < n) label_.resize(n);
  if (parts_.size() < n) parts_.resize(n);  // at most one component per run; kept across frames
  count_ = 0;
  if (n == 0) return;
  const Run* run_at = &runs[0];
  int* label_of = label_.data();
  Component* parts = parts_.data();
  const int cols = image.cols;
  // The runs are visited in raster order; rows without runs cost nothing.
  int y = runs.first_row() - 2;  // row of the current run
  int row_start = 0;             // its first run
  int i = 0;                     // first run of the row above that may touch it
  int prev_end = 0;              // end of the runs of the row above (i == prev_end: none)
  const std::uint8_t* row = nullptr;
  for (int j = 0; j < static_cast<int>(n); ++j) {
    const Run run = run_at[j];
    if (run.y != y) {
      i = run.y == y + 1 ? row_start : j;
      prev_end = j;
      row_start = j;
      y = run.y;
      row = image.ptr<std::uint8_t>(y);
    }
    while (i < prev_end && run_at[i].x1 + grow < run.x0) ++i;
    int c = -1;
    for (int k = i; k < prev_end && run_at[k].x0 <= run.x1 + grow; ++k) {
      const int r = root(label_of[k]);
      c = c < 0 ? r : merge(c, r);
    }
    if (c < 0) {
      c = static_cast<int>(count_++);
      parts[c] = Component{0, 0, 0, run.x0, run.y, run.x1, run.y, c, {}};
    }
    label_of[j] = c;
    Component& p = parts[c];
    const int len = run.x1 - run.x0 + 1;
    p.area += len;
    p.sum_x2 += static_cast<std::int64_t>(len) * (run.x0 + run.x1);
    p.sum_y += static_cast<std::int64_t>(len) * run.y;
    p.x0 = std::min(p.x0, run.x0);
    p.x1 = std::max(p.x1, run.x1);
    p.y1 = run.y;
    p.peak.add(row, run.x0, run.x1, cols);
  }
}

}  // namespace vg::detect::detail
