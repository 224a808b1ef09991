#include "vg/pose4/windowed_centroid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace vg::pose4 {
namespace {

constexpr int kMaxSide = 129;  // window side limit (sigma up to 16 px)

// Median of the pixels in the ring [r0, r1] around c (0 when the ring is empty).
double ring_median(const cv::Mat& image, cv::Point2d c, double r0, double r1) {
  std::array<int, 256> hist{};
  int n = 0;
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r1)));
  const int x1 = std::min(image.cols - 1, static_cast<int>(std::ceil(c.x + r1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r1)));
  const int y1 = std::min(image.rows - 1, static_cast<int>(std::ceil(c.y + r1)));
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
      if (d2 >= r0 * r0 && d2 <= r1 * r1) ++hist[row[x]], ++n;
    }
  }
  if (n == 0) return 0;
  int acc = 0;
  for (int v = 0; v < 256; ++v)
    if ((acc += hist[v]) * 2 >= n) return v;
  return 255;
}

}  // namespace

std::optional<cv::Point2d> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                             double area_px, const WindowedCentroidParams& p) {
  if (image.empty() || image.type() != CV_8UC1 || !std::isfinite(start.x) ||
      !std::isfinite(start.y))
    return std::nullopt;
  const double diameter = 2 * std::sqrt(std::max(area_px, 0.0) / std::numbers::pi);
  const double s = std::max(p.min_sigma_px, p.sigma_per_diameter * diameter);
  const double reach = 4 * s;
  // The iteration may wander up to s + 1 px from the start: cut one patch that covers every
  // window it can use, background subtracted, once.
  const int half = static_cast<int>(std::ceil(reach + s + 1));
  const int side = 2 * half + 1;
  if (side > kMaxSide) return std::nullopt;
  const int px0 = static_cast<int>(std::lround(start.x)) - half;
  const int py0 = static_cast<int>(std::lround(start.y)) - half;
  if (px0 < 0 || py0 < 0 || px0 + side > image.cols || py0 + side > image.rows) return std::nullopt;
  const double b = ring_median(image, start, reach, reach + 2);
  std::vector<float> patch(static_cast<std::size_t>(side) * side);
  for (int j = 0; j < side; ++j) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(py0 + j) + px0;
    for (int i = 0; i < side; ++i) patch[j * side + i] = static_cast<float>(row[i] - b);
  }
  const double inv2s2 = 1 / (2 * s * s);
  cv::Point2d c = start;
  std::array<double, kMaxSide> wx{}, wy{};
  for (int it = 0; it < p.iterations; ++it) {
    // The gaussian window is separable: one row and one column of weights per iteration,
    // cut at `reach` (its weight there is exp(-8)).
    const double cx = c.x - px0, cy = c.y - py0;
    const int i0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
    const int i1 = std::min(side - 1, static_cast<int>(std::ceil(cx + reach)));
    const int j0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
    const int j1 = std::min(side - 1, static_cast<int>(std::ceil(cy + reach)));
    for (int i = i0; i <= i1; ++i) wx[i] = std::exp(-(i - cx) * (i - cx) * inv2s2);
    for (int j = j0; j <= j1; ++j) wy[j] = std::exp(-(j - cy) * (j - cy) * inv2s2);
    double sw = 0, swx = 0, swy = 0, swr2 = 0;
    for (int j = j0; j <= j1; ++j) {
      const float* row = &patch[j * side];
      double rw = 0, rwx = 0, rwx2 = 0;
      for (int i = i0; i <= i1; ++i) {
        const double w = wx[i] * row[i];
        const double dx = i - cx;
        rw += w;
        rwx += w * dx;
        rwx2 += w * dx * dx;
      }
      const double dy = j - cy;
      sw += wy[j] * rw;
      swx += wy[j] * rwx;
      swy += wy[j] * rw * dy;
      swr2 += wy[j] * (rwx2 + rw * dy * dy);
    }
    if (!(sw > 0)) return std::nullopt;
    // Gain of the step: for a gaussian spot of sigma p under the window of sigma s the
    // windowed centroid moves by s^2 / (s^2 + p^2) of the offset; q = (windowed second
    // moment) / s^2 = p^2 / (s^2 + p^2) gives the gain 1 / (1 - q) that cancels it in one
    // step (2 for a matched window). The fixed point, the spot's centre, does not depend on it.
    const double q = std::clamp(swr2 / sw / 2 / (s * s), 0.0, 0.5);
    const double gain = 1 / (1 - q);
    const cv::Point2d step(gain * swx / sw, gain * swy / sw);
    c += step;
    if (cv::norm(c - start) > s + 1) return std::nullopt;
    if (std::abs(step.x) < p.tolerance_px && std::abs(step.y) < p.tolerance_px) break;
  }
  return c;
}

}  // namespace vg::pose4
