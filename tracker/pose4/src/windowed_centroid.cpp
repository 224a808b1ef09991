#include "vg/pose4/windowed_centroid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vg::pose4 {
namespace {

constexpr int kMaxSide = 129;  // window side limit (sigma up to 16 px)

// Median of the pixels in the ring [r0, r1] around c (0 when the ring is empty). Each row is
// visited only over the columns that can be in the ring (bounds from sqrt, one pixel wider),
// and every candidate is tested exactly.
double ring_median(const cv::Mat& image, cv::Point2d c, double r0, double r1) {
  std::array<int, 256> hist{};
  int n = 0;
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r1)));
  const int x1 = std::min(image.cols - 1, static_cast<int>(std::ceil(c.x + r1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r1)));
  const int y1 = std::min(image.rows - 1, static_cast<int>(std::ceil(c.y + r1)));
  const double r0s = r0 * r0, r1s = r1 * r1;
  auto add = [&](const std::uint8_t* row, int xa, int xb, double dy2) {
    for (int x = std::max(xa, x0); x <= std::min(xb, x1); ++x) {
      const double d2 = (x - c.x) * (x - c.x) + dy2;
      if (d2 >= r0s && d2 <= r1s) ++hist[row[x]], ++n;
    }
  };
  for (int y = y0; y <= y1; ++y) {
    const double dy2 = (y - c.y) * (y - c.y);
    if (dy2 > r1s) continue;
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    const double outer = std::sqrt(r1s - dy2);
    const int xa = static_cast<int>(std::floor(c.x - outer)) - 1;
    const int xb = static_cast<int>(std::ceil(c.x + outer)) + 1;
    if (dy2 >= r0s) {
      add(row, xa, xb, dy2);
      continue;
    }
    const double inner = std::sqrt(r0s - dy2);  // |x - c.x| < inner is inside the hole
    add(row, xa, static_cast<int>(std::ceil(c.x - inner)) + 1, dy2);
    add(row, std::max(static_cast<int>(std::floor(c.x + inner)) - 1,
                      static_cast<int>(std::ceil(c.x - inner)) + 2),
        xb, dy2);
  }
  if (n == 0) return 0;
  int acc = 0;
  for (int v = 0; v < 256; ++v)
    if ((acc += hist[v]) * 2 >= n) return v;
  return 255;
}

// w[i] = exp(-(i - c)^2 k) for i in [i0, i1], by the recurrence w[i + 1] = w[i] r[i],
// r[i + 1] = r[i] exp(-2k): three exp() per axis instead of one per pixel.
void gaussian_weights(double* w, int i0, int i1, double c, double k) {
  double wi = std::exp(-(i0 - c) * (i0 - c) * k);
  double ri = std::exp(-(2 * (i0 - c) + 1) * k);
  const double q = std::exp(-2 * k);
  for (int i = i0; i <= i1; ++i) {
    w[i] = wi;
    wi *= ri;
    ri *= q;
  }
}

// cw[i] += a v[i], cwy[i] += b v[i], cwy2[i] += c v[i] for the pixels v of row[i0..i1].
void accumulate_columns(const std::uint8_t* row, int i0, int i1, float a, float b, float c,
                        float* cw, float* cwy, float* cwy2) {
  int i = i0;
#if defined(__SSE2__)
  const __m128 va = _mm_set1_ps(a), vb = _mm_set1_ps(b), vc = _mm_set1_ps(c);
  const __m128i zero = _mm_setzero_si128();
  for (; i + 3 <= i1; i += 4) {
    std::int32_t four;
    std::memcpy(&four, row + i, 4);
    const __m128i bytes = _mm_cvtsi32_si128(four);
    const __m128 v =
        _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero));
    _mm_storeu_ps(cw + i, _mm_add_ps(_mm_loadu_ps(cw + i), _mm_mul_ps(va, v)));
    _mm_storeu_ps(cwy + i, _mm_add_ps(_mm_loadu_ps(cwy + i), _mm_mul_ps(vb, v)));
    _mm_storeu_ps(cwy2 + i, _mm_add_ps(_mm_loadu_ps(cwy2 + i), _mm_mul_ps(vc, v)));
  }
#endif
  for (; i <= i1; ++i) {
    const float v = row[i];
    cw[i] += a * v;
    cwy[i] += b * v;
    cwy2[i] += c * v;
  }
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
  // The iteration may wander up to s + 1 px from the start: the patch of side `side` covers
  // every window it can use, and must lie inside the image.
  const int half = static_cast<int>(std::ceil(reach + s + 1));
  const int side = 2 * half + 1;
  if (side > kMaxSide) return std::nullopt;
  const int px0 = static_cast<int>(std::lround(start.x)) - half;
  const int py0 = static_cast<int>(std::lround(start.y)) - half;
  if (px0 < 0 || py0 < 0 || px0 + side > image.cols || py0 + side > image.rows) return std::nullopt;
  const double b = ring_median(image, start, reach, reach + 2);
  const double inv2s2 = 1 / (2 * s * s);
  cv::Point2d c = start;
  std::array<double, kMaxSide> wx{}, wy{}, col_wd{}, col_wyd{}, col_wy2d{};
  std::array<float, kMaxSide> col_w{}, col_wy{}, col_wy2{};
  for (int it = 0; it < p.iterations; ++it) {
    // The gaussian window is separable: one row and one column of weights per iteration,
    // cut at `reach` (its weight there is exp(-8)). Coordinates relative to the patch corner.
    const double cx = c.x - px0, cy = c.y - py0;
    const int i0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
    const int i1 = std::min(side - 1, static_cast<int>(std::ceil(cx + reach)));
    const int j0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
    const int j1 = std::min(side - 1, static_cast<int>(std::ceil(cy + reach)));
    gaussian_weights(wx.data(), i0, i1, cx, inv2s2);
    gaussian_weights(wy.data(), j0, j1, cy, inv2s2);
    // Column sums first (over the rows, of wy, wy dy and wy dy^2 times the image): the inner
    // loop has no reduction chain. The background b comes off afterwards, as b times the
    // sums of the weights alone.
    // Accumulated in float, four columns at a time (SSE2): at most 2 reach + 1 terms per
    // column, so the relative error stays ~1e-6 (the centre moves by ~1e-5 px at most, three
    // orders below the noise of an LED centre).
    std::fill(col_w.begin() + i0, col_w.begin() + i1 + 1, 0.0f);
    std::fill(col_wy.begin() + i0, col_wy.begin() + i1 + 1, 0.0f);
    std::fill(col_wy2.begin() + i0, col_wy2.begin() + i1 + 1, 0.0f);
    double sum_wy = 0, sum_wydy = 0, sum_wydy2 = 0;
    for (int j = j0; j <= j1; ++j) {
      const std::uint8_t* row = image.ptr<std::uint8_t>(py0 + j) + px0;
      const double dy = j - cy;
      const double w = wy[j], wdy = w * dy, wdy2 = wdy * dy;
      sum_wy += w, sum_wydy += wdy, sum_wydy2 += wdy2;
      accumulate_columns(row, i0, i1, static_cast<float>(w), static_cast<float>(wdy),
                         static_cast<float>(wdy2), col_w.data(), col_wy.data(), col_wy2.data());
    }
    std::array<double, kMaxSide>& cw = col_wd;
    std::array<double, kMaxSide>& cwy = col_wyd;
    std::array<double, kMaxSide>& cwy2 = col_wy2d;
    for (int i = i0; i <= i1; ++i) {
      cw[i] = col_w[i] - b * sum_wy;
      cwy[i] = col_wy[i] - b * sum_wydy;
      cwy2[i] = col_wy2[i] - b * sum_wydy2;
    }
    double sw = 0, swx = 0, swy = 0, swr2 = 0;
    for (int i = i0; i <= i1; ++i) {
      const double dx = i - cx;
      const double w = wx[i];
      sw += w * col_wd[i];
      swx += w * dx * col_wd[i];
      swy += w * col_wyd[i];
      swr2 += w * (dx * dx * col_wd[i] + col_wy2d[i]);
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
