#include "refine.hpp"

#include "vg/detect/run_image.hpp"
#include "window_sums.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

WindowSums sums_scalar(const cv::Mat& image, const cv::Rect& w, const cv::Rect& inner, int t) {
  WindowSums s;
  const int w_end = w.x + w.width;
  const int in_end = inner.x + inner.width;
  for (int y = w.y; y < w.y + w.height; ++y) {
    const std::uint8_t* row = image.ptr<std::uint8_t>(y);
    Moments r;
    if (y >= inner.y && y < inner.y + inner.height) {
      add_row(row, w.x, inner.x, true, t, r);
      add_row(row, in_end, w_end, true, t, r);
      s.margin_n += r.n;
      s.margin_v += r.sum_v;
      add_row(row, inner.x, in_end, false, t, r);
    } else {
      add_row(row, w.x, w_end, true, t, r);
      s.margin_n += r.n;
      s.margin_v += r.sum_v;
    }
    s.n += r.n;
    s.sum_v += r.sum_v;
    s.sum_vx += r.sum_vx;
    s.sum_x += r.sum_x;
    s.sum_vy += r.sum_v * y;
    s.sum_ny += r.n * y;
  }
  return s;
}

#if defined(__SSE2__)
// The same sums, one 16-byte load per window row: needs w.width <= 16, 16 readable bytes
// from w.x on every row (w.x + 16 <= image.cols) and 0 <= t <= 254. Per row, the kept pixels
// are the window's columns minus the bright ones outside the box; x is taken relative to w.x
// (0..15) so v * x fits 16-bit products summed by pmaddwd.
WindowSums sums_sse2(const cv::Mat& image, const cv::Rect& w, const cv::Rect& inner, int t) {
  alignas(16) std::uint8_t lane[16];
  alignas(16) std::uint8_t window_cols[16];
  alignas(16) std::uint8_t box_cols[16];
  for (int i = 0; i < 16; ++i) {
    lane[i] = static_cast<std::uint8_t>(i);
    window_cols[i] = i < w.width ? 0xFF : 0;
    const int x = w.x + i;
    box_cols[i] = x >= inner.x && x < inner.x + inner.width ? 0xFF : 0;
  }
  const __m128i zero = _mm_setzero_si128();
  const __m128i ones = _mm_set1_epi8(1);
  const __m128i level = _mm_set1_epi8(static_cast<char>(t + 1));
  const __m128i xrel = _mm_load_si128(reinterpret_cast<const __m128i*>(lane));
  const __m128i xrel_lo = _mm_unpacklo_epi8(xrel, zero);
  const __m128i xrel_hi = _mm_unpackhi_epi8(xrel, zero);
  const __m128i cols = _mm_load_si128(reinterpret_cast<const __m128i*>(window_cols));
  const __m128i box_row = _mm_load_si128(reinterpret_cast<const __m128i*>(box_cols));
  __m128i acc_v = zero, acc_n = zero, acc_x = zero, acc_vy = zero, acc_ny = zero;
  __m128i acc_mv = zero, acc_mn = zero, acc_vx = zero;
  for (int y = w.y; y < w.y + w.height; ++y) {
    const __m128i v =
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(image.ptr<std::uint8_t>(y) + w.x));
    const __m128i in_box = y >= inner.y && y < inner.y + inner.height ? box_row : zero;
    const __m128i bright = _mm_cmpeq_epi8(_mm_max_epu8(v, level), v);
    const __m128i keep = _mm_andnot_si128(_mm_andnot_si128(in_box, bright), cols);
    const __m128i margin = _mm_andnot_si128(in_box, keep);
    const __m128i kv = _mm_and_si128(v, keep);
    const __m128i row_v = _mm_sad_epu8(kv, zero);
    const __m128i row_n = _mm_sad_epu8(_mm_and_si128(keep, ones), zero);
    const __m128i yy = _mm_set1_epi32(y);
    acc_v = _mm_add_epi64(acc_v, row_v);
    acc_n = _mm_add_epi64(acc_n, row_n);
    acc_vy = _mm_add_epi64(acc_vy, _mm_mul_epu32(row_v, yy));
    acc_ny = _mm_add_epi64(acc_ny, _mm_mul_epu32(row_n, yy));
    acc_x = _mm_add_epi64(acc_x, _mm_sad_epu8(_mm_and_si128(keep, xrel), zero));
    acc_mv = _mm_add_epi64(acc_mv, _mm_sad_epu8(_mm_and_si128(v, margin), zero));
    acc_mn = _mm_add_epi64(acc_mn, _mm_sad_epu8(_mm_and_si128(margin, ones), zero));
    acc_vx = _mm_add_epi32(acc_vx, _mm_madd_epi16(_mm_unpacklo_epi8(kv, zero), xrel_lo));
    acc_vx = _mm_add_epi32(acc_vx, _mm_madd_epi16(_mm_unpackhi_epi8(kv, zero), xrel_hi));
  }
  const auto sum64 = [](__m128i a) {
    alignas(16) std::int64_t h[2];
    _mm_store_si128(reinterpret_cast<__m128i*>(h), a);
    return h[0] + h[1];
  };
  alignas(16) std::int32_t vx[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(vx), acc_vx);
  WindowSums s;
  s.margin_n = sum64(acc_mn);
  s.margin_v = sum64(acc_mv);
  s.n = sum64(acc_n);
  s.sum_v = sum64(acc_v);
  const std::int64_t sum_vx_rel = static_cast<std::int64_t>(vx[0]) + vx[1] + vx[2] + vx[3];
  s.sum_vx = sum_vx_rel + s.sum_v * w.x;
  s.sum_x = sum64(acc_x) + s.n * w.x;
  s.sum_vy = sum64(acc_vy);
  s.sum_ny = sum64(acc_ny);
  return s;
}
#endif

std::optional<cv::Point2d> centroid_from(const WindowSums& s, const cv::Mat& image,
                                         const cv::Rect& w, const cv::Rect& box,
                                         const DetectParams& params, int m) {
  const int t = params.threshold;
  // The background: given, else the mean of the margin (the window's outer ring when the
  // margin is 1 pixel), else (no margin) the box's own outer ring.
  std::int64_t b = params.background;
  if (b < 0) {
    if (m == 0) {
      b = ring_background(image, w, t);
    } else if (s.margin_n > 0) {
      // 32-bit division when the sums allow (the usual case: a small window), same result.
      if (s.margin_v <= INT32_MAX / 2 && s.margin_n <= INT32_MAX / 2) {
        const auto mv = static_cast<std::uint32_t>(s.margin_v);
        const auto mn = static_cast<std::uint32_t>(s.margin_n);
        b = (mv + mn / 2) / mn;
      } else {
        b = (s.margin_v + s.margin_n / 2) / s.margin_n;
      }
    } else {
      b = std::clamp(t, 0, 255);
    }
  }
  const std::int64_t sw = s.sum_v - s.n * b;
  const std::int64_t swx = s.sum_vx - b * s.sum_x;
  const std::int64_t swy = s.sum_vy - b * s.sum_ny;
  if (sw <= 0) return std::nullopt;
  // Signed weights can put the centre of a ragged, faint target anywhere: a centre outside
  // the target's own box (to its pixels' outer edges) is not a refinement, keep the
  // detector's centre then. Decided in integers, 2 swx / sw against 2 box.x - 1 and so on:
  // exactly the comparison of the quotient, without waiting for the division.
  if (2 * swx < (2 * box.x - 1) * sw || 2 * swx > (2 * (box.x + box.width) - 1) * sw ||
      2 * swy < (2 * box.y - 1) * sw || 2 * swy > (2 * (box.y + box.height) - 1) * sw) {
    return std::nullopt;
  }
  return cv::Point2d(static_cast<double>(swx) / static_cast<double>(sw),
                     static_cast<double>(swy) / static_cast<double>(sw));
}

bool window_sums(const cv::Mat& image, const cv::Rect& box, const cv::Rect& limit,
                 const DetectParams& params, RefineIsa isa, WindowOf& out) {
  const int m = std::max(params.refine_margin, 0);
  // The window (the box grown by m, clipped to the limit) and the box inside it: what
  // cv::Rect's operator& gives, in plain integers (its general form cost ~4 ns per target).
  const int wx0 = std::max(box.x - m, limit.x);
  const int wy0 = std::max(box.y - m, limit.y);
  const int wx1 = std::min(box.x + box.width + m, limit.x + limit.width);
  const int wy1 = std::min(box.y + box.height + m, limit.y + limit.height);
  if (box.width + 2 * m <= 0 || box.height + 2 * m <= 0 || limit.empty() || wx1 <= wx0 ||
      wy1 <= wy0) {
    out.w = cv::Rect();
    return false;
  }
  const cv::Rect w(wx0, wy0, wx1 - wx0, wy1 - wy0);
  out.w = w;
  const int t = params.threshold;
  const int ix0 = std::max(box.x, wx0);
  const int iy0 = std::max(box.y, wy0);
  const int ix1 = std::min(box.x + box.width, wx1);
  const int iy1 = std::min(box.y + box.height, wy1);
  const cv::Rect inner = !box.empty() && ix1 > ix0 && iy1 > iy0
                             ? cv::Rect(ix0, iy0, ix1 - ix0, iy1 - iy0)
                             : cv::Rect();
  // The SIMD sums: windows up to 16 x 4096 with 16 readable bytes per row, thresholds in 0..254.
  const bool simd_fits =
      w.width <= 16 && w.height <= 4096 && w.x + 16 <= image.cols && t >= 0 && t <= 254;
#if defined(VG_DETECT_X86)
  if (isa == RefineIsa::avx512 && simd_fits) {
    const WindowJob job{image.ptr<std::uint8_t>(w.y) + w.x,
                        image.step[0],
                        w.x,
                        w.y,
                        w.width,
                        w.height,
                        inner.x - w.x,
                        inner.x + inner.width - w.x,
                        inner.y,
                        inner.y + inner.height,
                        t};
    window_sums_avx512(job, out.sums);
    return true;
  }
#endif
#if defined(__SSE2__)
  if (isa != RefineIsa::scalar && simd_fits) {
    out.sums = sums_sse2(image, w, inner, t);
    return true;
  }
#endif
  out.sums = sums_scalar(image, w, inner, t);
  return true;
}

}  // namespace

std::optional<cv::Point2d> weighted_centroid(const cv::Mat& image, const cv::Rect& box,
                                             const cv::Rect& limit, const DetectParams& params,
                                             RefineIsa isa) {
  if (isa == RefineIsa::best) isa = resolve_refine_isa();
  if (!refine_supported(isa)) isa = RefineIsa::scalar;
  WindowOf win;
  if (!window_sums(image, box, limit, params, isa, win)) return std::nullopt;
  return centroid_from(win.sums, image, win.w, box, params, std::max(params.refine_margin, 0));
}

void WeightedCentroids::refine(const cv::Mat& image, std::span<Target> targets,
                               const cv::Rect& limit, const DetectParams& params, RefineIsa isa) {
  if (isa == RefineIsa::best) isa = resolve_refine_isa();
  if (!refine_supported(isa)) isa = RefineIsa::scalar;
  // All the sums first, then all the centres: the targets' dependency chains (sums ->
  // background -> divisions) then overlap instead of following one another.
  windows_.resize(targets.size());
  valid_.resize(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    valid_[i] = window_sums(image, targets[i].bbox, limit, params, isa, windows_[i]) ? 1 : 0;
  }
  const int m = std::max(params.refine_margin, 0);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (valid_[i] == 0) continue;
    if (const auto c =
            centroid_from(windows_[i].sums, image, windows_[i].w, targets[i].bbox, params, m)) {
      targets[i].centre = *c;
    } else {
      valid_[i] = 0;
    }
  }
}

RefineIsa resolve_refine_isa() {
  // Follows the row scan's choice (RunImage::default_isa), so one switch selects both.
  switch (RunImage::default_isa()) {
    case ScanIsa::portable:
      return RefineIsa::scalar;
    case ScanIsa::avx512:
      return RefineIsa::avx512;
    default:
      return refine_supported(RefineIsa::sse2) ? RefineIsa::sse2 : RefineIsa::scalar;
  }
}

bool refine_supported(RefineIsa isa) {
  switch (isa) {
    case RefineIsa::best:
    case RefineIsa::scalar:
      return true;
    case RefineIsa::sse2:
#if defined(__SSE2__)
      return true;
#else
      return false;
#endif
    case RefineIsa::avx512:
      return RunImage::supported(ScanIsa::avx512);
  }
  return false;
}

}  // namespace vg::detect::detail
