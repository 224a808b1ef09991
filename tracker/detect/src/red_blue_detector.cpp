#include "vg/detect/red_blue_detector.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "refine.hpp"

namespace vg::detect {

RedBlueDetector::RedBlueDetector(const DetectParams& params) : Detector(params) {}

namespace {

bool touches(const Run& a, const Run& b) { return a.x0 <= b.x1 + 1 && b.x0 <= a.x1 + 1; }

}  // namespace

void RedBlueDetector::find(const cv::Mat& image, const cv::Rect& area) {
  runs_.encode(image, area, params().threshold);
  const auto width = static_cast<std::size_t>(area.width);
  column_start_.assign(width, 0);
  column_last_.assign(width, std::numeric_limits<int>::min());
  claimed_.assign(runs_.size(), 0);

  // Vertical scan lines, followed row by row from the horizontal runs: a column's vertical
  // run opens where the column turns bright and closes (a blue mark at its centre) on the
  // first row where it is dark again. The row after the last closes every open run.
  for (int y = runs_.first_row(); y <= runs_.end_row(); ++y) {
    if (y < runs_.end_row()) {
      for (int k = runs_.row_begin(y); k < runs_.row_begin(y + 1); ++k) {
        const Run& run = runs_[static_cast<std::size_t>(k)];
        for (int x = run.x0; x <= run.x1; ++x) {
          const auto c = static_cast<std::size_t>(x - area.x);
          if (column_last_[c] != y - 1) column_start_[c] = y;
          column_last_[c] = y;
        }
      }
    }
    if (y == runs_.first_row()) continue;
    for (int k = runs_.row_begin(y - 1); k < runs_.row_begin(y); ++k) {
      const Run& run = runs_[static_cast<std::size_t>(k)];
      for (int x = run.x0; x <= run.x1; ++x) {
        const auto c = static_cast<std::size_t>(x - area.x);
        if (column_last_[c] != y) close_column(image, area, x, column_start_[c], y - 1);
      }
    }
  }
}

void RedBlueDetector::close_column(const cv::Mat& image, const cv::Rect& area, int x, int y_top,
                                   int y_bottom) {
  // The blue mark sits at row (y_top + y_bottom) / 2, on a half pixel when the sum is odd:
  // look for a red mark (a horizontal run centred on this column) on the rows it touches.
  const int blue2 = y_top + y_bottom;
  for (const int row : {blue2 / 2, (blue2 + 1) / 2}) {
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
