#include "vg/detect/red_blue_detector.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "refine.hpp"

namespace vg::detect {

RedBlueDetector::RedBlueDetector(const DetectParams& params) : Detector(params) {}

namespace {

bool touches(const Run& a, const Run& b) { return a.x0 <= b.x1 + 1 && b.x0 <= a.x1 + 1; }

// Calls f(x0, x1) for every maximal column interval covered by the runs [a, a_end) of one row
// and by none of the runs [b, b_end) of another (both sorted, disjoint).
template <class F>
void for_each_uncovered(const Run* a, const Run* a_end, const Run* b, const Run* b_end, F&& f) {
  for (; a != a_end; ++a) {
    while (b != b_end && b->x1 < a->x0) ++b;
    int x = a->x0;
    for (const Run* k = b; x <= a->x1; ++k) {
      if (k == b_end || k->x0 > a->x1) {
        f(x, a->x1);
        break;
      }
      if (k->x0 > x) f(x, k->x0 - 1);
      x = k->x1 + 1;
    }
  }
}

}  // namespace

void RedBlueDetector::find(const cv::Mat& image, const cv::Rect& area) {
  runs_.encode(image, area, params().threshold);
  column_start_.resize(static_cast<std::size_t>(area.width));
  claimed_.assign(runs_.size(), 0);
  // Red marks: the centre column(s) of every horizontal run (two when the centre is a half
  // pixel). The map is all zero between frames: only the marks set here are cleared below.
  red_stride_ = area.width;
  red_x0_ = area.x;
  red_y0_ = area.y;
  red_.resize(static_cast<std::size_t>(area.width) * static_cast<std::size_t>(area.height), 0);
  for (std::size_t k = 0; k < runs_.size(); ++k) set_red(runs_[k], 1);

  // Vertical scan lines, followed row by row from the horizontal runs: a column's vertical
  // run opens on the row where the column turns bright and closes (a blue mark at its
  // centre) on the first row where it is dark again. Only the columns that change are
  // visited: the parts of this row's runs not covered by the previous row's (openings) and
  // the parts of the previous row's runs not covered by this row's (closings). The row after
  // the last closes every open run.
  const Run* no_runs = nullptr;
  for (int y = runs_.first_row(); y <= runs_.end_row(); ++y) {
    const bool has_prev = y > runs_.first_row();
    const bool has_cur = y < runs_.end_row();
    const Run* prev = has_prev ? runs_.row_data(y - 1) : no_runs;
    const Run* prev_end = has_prev ? runs_.row_data(y) : no_runs;
    const Run* cur = has_cur ? runs_.row_data(y) : no_runs;
    const Run* cur_end = has_cur ? runs_.row_data(y + 1) : no_runs;
    for_each_uncovered(cur, cur_end, prev, prev_end, [&](int x0, int x1) {
      std::fill(column_start_.begin() + (x0 - area.x), column_start_.begin() + (x1 - area.x + 1),
                y);
    });
    for_each_uncovered(prev, prev_end, cur, cur_end, [&](int x0, int x1) {
      for (int x = x0; x <= x1; ++x) {
        close_column(image, area, x, column_start_[static_cast<std::size_t>(x - area.x)], y - 1);
      }
    });
  }
  for (std::size_t k = 0; k < runs_.size(); ++k) set_red(runs_[k], 0);
}

void RedBlueDetector::set_red(const Run& run, std::uint8_t value) {
  const std::size_t row =
      static_cast<std::size_t>(run.y - red_y0_) * static_cast<std::size_t>(red_stride_);
  red_[row + static_cast<std::size_t>((run.x0 + run.x1) / 2 - red_x0_)] = value;
  red_[row + static_cast<std::size_t>((run.x0 + run.x1 + 1) / 2 - red_x0_)] = value;
}

bool RedBlueDetector::is_red(int y, int x) const {
  return red_[static_cast<std::size_t>(y - red_y0_) * static_cast<std::size_t>(red_stride_) +
              static_cast<std::size_t>(x - red_x0_)] != 0;
}

void RedBlueDetector::close_column(const cv::Mat& image, const cv::Rect& area, int x, int y_top,
                                   int y_bottom) {
  // The blue mark sits at row (y_top + y_bottom) / 2, on a half pixel when the sum is odd:
  // look for a red mark (a horizontal run centred on this column) on the rows it touches.
  const int blue2 = y_top + y_bottom;
  for (const int row : {blue2 / 2, (blue2 + 1) / 2}) {
    if (!is_red(row, x)) continue;
    const int k = runs_.find(row, x);
    if (k < 0 || claimed_[static_cast<std::size_t>(k)] != 0) continue;
    const Run& red = runs_[static_cast<std::size_t>(k)];
    const int red2 = red.x0 + red.x1;
    if (std::abs(red2 - 2 * x) > 1) continue;

    // A junction. The target is the chain of horizontal runs through the red run, one per
    // row, each touching the one before (8-connectivity) and preferring the run on this
    // column: exact for convex targets. Claiming the runs stops the neighbouring junctions
    // of the same target (up to 2 x 2 pixels) from reporting it again; a chain that reaches
    // a claimed run is such a repeat (e.g. from a speck on a target's ragged edge).
    int area_px = 0;
    std::int64_t sum_x2 = 0;
    std::int64_t sum_y = 0;
    bool repeat = false;
    int x0 = red.x0;
    int x1 = red.x1;
    int top = row;
    int bottom = row;
    std::uint8_t peak = 0;
    auto take = [&](int index) {
      claimed_[static_cast<std::size_t>(index)] = 1;
      const Run& run = runs_[static_cast<std::size_t>(index)];
      const int len = run.x1 - run.x0 + 1;
      area_px += len;
      sum_x2 += static_cast<std::int64_t>(len) * (run.x0 + run.x1);
      sum_y += static_cast<std::int64_t>(len) * run.y;
      x0 = std::min(x0, run.x0);
      x1 = std::max(x1, run.x1);
      top = std::min(top, run.y);
      bottom = std::max(bottom, run.y);
      peak = std::max(peak, detail::run_peak(image, run));
    };
    take(k);
    for (const int step : {-1, 1}) {
      const Run* prev = &red;
      for (int y = row + step;; y += step) {
        int next = runs_.find(y, x);
        if (next < 0 || !touches(runs_[static_cast<std::size_t>(next)], *prev)) {
          next = runs_.find_overlap(y, prev->x0 - 1, prev->x1 + 1);
        }
        if (next < 0) break;
        if (claimed_[static_cast<std::size_t>(next)] != 0) {
          repeat = true;
          break;
        }
        take(next);
        prev = &runs_[static_cast<std::size_t>(next)];
      }
    }
    if (repeat) return;
    const cv::Rect box(x0, top, x1 - x0 + 1, bottom - top + 1);
    if (!admit(area_px, box, area)) return;
    Target t;
    t.area = area_px;
    t.bbox = box;
    t.peak = peak;
    t.centre = cv::Point2d(red2 / 2.0, blue2 / 2.0);  // the junction (half pixels)
    if (params().refinement == Refinement::binary) {
      t.centre = cv::Point2d(static_cast<double>(sum_x2) / (2.0 * area_px),
                             static_cast<double>(sum_y) / area_px);
    } else if (params().refinement == Refinement::weighted) {
      if (const auto c = detail::weighted_centroid(image, box, area, params())) t.centre = *c;
    }
    targets_.push_back(t);
    return;
  }
}

}  // namespace vg::detect
