#include "refine.hpp"

#include <algorithm>

namespace vg::detect::detail {
namespace {

// Sum and count of the pixels at or below `threshold` in [x0, x1) of one row.
struct Dim {
  std::int64_t sum{0};
  int count{0};
};
void add_dim(const std::uint8_t* row, int x0, int x1, int threshold, Dim& d) {
  for (int x = x0; x < x1; ++x) {
    const int v = row[x];
    const int keep = v <= threshold ? 1 : 0;
    d.sum += keep * v;
    d.count += keep;
  }
}

// Mean of the outer ring of `w`, over pixels at or below the threshold.
int ring_background(const cv::Mat& image, const cv::Rect& w, int threshold) {
  Dim d;
  const int x_end = w.x + w.width;
  const int y_last = w.y + w.height - 1;
  add_dim(image.ptr<std::uint8_t>(w.y), w.x, x_end, threshold, d);
  if (y_last != w.y) add_dim(image.ptr<std::uint8_t>(y_last), w.x, x_end, threshold, d);
  for (int y = w.y + 1; y < y_last; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    add_dim(row, w.x, w.x + 1, threshold, d);
    if (w.width > 1) add_dim(row, x_end - 1, x_end, threshold, d);
  }
  if (d.count == 0) return std::clamp(threshold, 0, 255);
  return static_cast<int>((d.sum + d.count / 2) / d.count);
}

// Sums of v and v * x over [x0, x1) of one row; `only_dim` leaves out pixels above the
// threshold (the margin, where they belong to other targets).
struct Moments {
  std::int64_t n{0};
  std::int64_t sum_v{0};
  std::int64_t sum_vx{0};
  std::int64_t sum_x{0};
};
inline __attribute__((always_inline)) void add_row(const std::uint8_t* row, int x0, int x1,
                                                   bool only_dim, int threshold, Moments& m) {
  int n = 0;
  int sv = 0;
  std::int64_t svx = 0;
  std::int64_t sx = 0;
  if (only_dim) {
    for (int x = x0; x < x1; ++x) {
      const int v = row[x];
      const int keep = v <= threshold ? 1 : 0;
      n += keep;
      sv += keep * v;
      svx += static_cast<std::int64_t>(keep * v) * x;
      sx += keep * x;
    }
  } else {
    int svx_rel = 0;  // relative to x0: fits an int for any row of a 8-bit image
    for (int x = x0; x < x1; ++x) {
      sv += row[x];
      svx_rel += row[x] * (x - x0);
    }
    n = x1 - x0;
    svx = svx_rel + static_cast<std::int64_t>(sv) * x0;
    sx = (static_cast<std::int64_t>(x0 + x1 - 1) * n) / 2;
  }
  m.n += n;
  m.sum_v += sv;
  m.sum_vx += svx;
  m.sum_x += sx;
}

}  // namespace

std::optional<cv::Point2d> weighted_centroid(const cv::Mat& image, const cv::Rect& box,
                                             const cv::Rect& limit, const DetectParams& params) {
  const int m = std::max(params.refine_margin, 0);
  const cv::Rect w = cv::Rect(box.x - m, box.y - m, box.width + 2 * m, box.height + 2 * m) & limit;
  if (w.empty()) return std::nullopt;
  const int t = params.threshold;
  const cv::Rect inner = box & w;
  const int w_end = w.x + w.width;
  const int in_end = inner.x + inner.width;
  // One pass collects the raw sums; the weights v - b enter afterwards, since
  // sum (v - b) = sum v - n b, sum (v - b) x = sum v x - b sum x (and likewise for y).
  Moments margin;  // pixels outside the box at or below the threshold
  Moments all;
  std::int64_t sum_vy = 0;
  std::int64_t sum_ny = 0;
  for (int y = w.y; y < w.y + w.height; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    Moments r;
    if (y >= inner.y && y < inner.y + inner.height) {
      add_row(row, w.x, inner.x, true, t, r);
      add_row(row, in_end, w_end, true, t, r);
      margin.n += r.n;
      margin.sum_v += r.sum_v;
      add_row(row, inner.x, in_end, false, t, r);
    } else {
      add_row(row, w.x, w_end, true, t, r);
      margin.n += r.n;
      margin.sum_v += r.sum_v;
    }
    all.n += r.n;
    all.sum_v += r.sum_v;
    all.sum_vx += r.sum_vx;
    all.sum_x += r.sum_x;
    sum_vy += r.sum_v * y;
    sum_ny += r.n * y;
  }
  // The background: given, else the mean of the margin (the window's outer ring when the
  // margin is 1 pixel), else (no margin) the box's own outer ring.
  std::int64_t b = params.background;
  if (b < 0) {
    if (m == 0) {
      b = ring_background(image, w, t);
    } else if (margin.n > 0) {
      b = (margin.sum_v + margin.n / 2) / margin.n;
    } else {
      b = std::clamp(t, 0, 255);
    }
  }
  const std::int64_t sw = all.sum_v - all.n * b;
  const std::int64_t swx = all.sum_vx - b * all.sum_x;
  const std::int64_t swy = sum_vy - b * sum_ny;
  if (sw <= 0) return std::nullopt;
  const cv::Point2d c(static_cast<double>(swx) / static_cast<double>(sw),
                      static_cast<double>(swy) / static_cast<double>(sw));
  // Signed weights can put the centre of a ragged, faint target anywhere: a centre outside
  // the target's own box is not a refinement, keep the detector's centre then.
  if (c.x < box.x - 0.5 || c.x > box.x + box.width - 0.5 || c.y < box.y - 0.5 ||
      c.y > box.y + box.height - 0.5) {
    return std::nullopt;
  }
  return c;
}

std::uint8_t run_peak(const cv::Mat& image, const Run& run) {
  const std::uint8_t* row = image.ptr<std::uint8_t>(run.y);
  std::uint8_t peak = 0;
  for (int x = run.x0; x <= run.x1; ++x) peak = std::max(peak, row[x]);
  return peak;
}

}  // namespace vg::detect::detail
