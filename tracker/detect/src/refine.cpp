#include "refine.hpp"

#include <algorithm>

namespace vg::detect::detail {
namespace {

// Mean of the outer ring of `w`, over pixels at or below the threshold.
int ring_background(const cv::Mat& image, const cv::Rect& w, int threshold) {
  std::int64_t sum = 0;
  int count = 0;
  auto take = [&](int x, int y) {
    const int v = image.at<std::uint8_t>(y, x);
    if (v <= threshold) {
      sum += v;
      ++count;
    }
  };
  const int x1 = w.x + w.width - 1;
  const int y1 = w.y + w.height - 1;
  for (int x = w.x; x <= x1; ++x) {
    take(x, w.y);
    if (y1 != w.y) take(x, y1);
  }
  for (int y = w.y + 1; y < y1; ++y) {
    take(w.x, y);
    if (x1 != w.x) take(x1, y);
  }
  if (count == 0) return std::clamp(threshold, 0, 255);
  return static_cast<int>((sum + count / 2) / count);
}

}  // namespace

std::optional<cv::Point2d> weighted_centroid(const cv::Mat& image, const cv::Rect& box,
                                             const cv::Rect& limit, const DetectParams& params) {
  const int m = std::max(params.refine_margin, 0);
  const cv::Rect w = cv::Rect(box.x - m, box.y - m, box.width + 2 * m, box.height + 2 * m) & limit;
  if (w.empty()) return std::nullopt;
  const int t = params.threshold;
  const int b = params.background >= 0 ? params.background : ring_background(image, w, t);
  const int bx1 = box.x + box.width;
  std::int64_t sw = 0;
  std::int64_t swx = 0;
  std::int64_t swy = 0;
  for (int y = w.y; y < w.y + w.height; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    const bool in_box_rows = y >= box.y && y < box.y + box.height;
    std::int64_t row_w = 0;
    std::int64_t row_wx = 0;
    for (int x = w.x; x < w.x + w.width; ++x) {
      const int v = row[x];
      const bool inside = in_box_rows && x >= box.x && x < bx1;
      if (!inside && v > t) continue;  // another target's pixel
      const int wt = v - b;
      row_w += wt;
      row_wx += static_cast<std::int64_t>(wt) * x;
    }
    sw += row_w;
    swx += row_wx;
    swy += row_w * y;
  }
  if (sw <= 0) return std::nullopt;
  return cv::Point2d(static_cast<double>(swx) / static_cast<double>(sw),
                     static_cast<double>(swy) / static_cast<double>(sw));
}

std::uint8_t run_peak(const cv::Mat& image, const Run& run) {
  const std::uint8_t* row = image.ptr<std::uint8_t>(run.y);
  std::uint8_t peak = 0;
  for (int x = run.x0; x <= run.x1; ++x) peak = std::max(peak, row[x]);
  return peak;
}

}  // namespace vg::detect::detail
