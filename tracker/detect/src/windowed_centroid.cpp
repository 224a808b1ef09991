#include "vg/detect/windowed_centroid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define VG_WINDOWED_CENTROID_X86 1
#endif

namespace vg::detect {
namespace {

constexpr int kMaxSide = 129;  // window side limit (sigma up to 16 px)
// After a Newton step of h px, the centre is within kNewtonBound h^2 / s of the fixed point
// (s: the window's sigma). Measured (error x s / h^2, steps of 0.02-0.3 px): at most 0.24 on
// noisy discs of radius 0.6-1 px (s = 0.8), 0.07 at radius 3-4, 0.13 on the 6-DOF rate
// bench's LEDs with the float sums' ~1e-5 px included; twice that as the bound, asserted by
// windowed_centroid_test.cpp (NewtonStepErrorIsQuadraticAndBounded).
constexpr double kNewtonBound = 0.5;

// The integers x with (x - cx)^2 + dy2 <= r2 (< r2 when strict): an interval [lo, hi], empty
// when lo > hi, from sqrt. `origin` is an integer left of every end, so that truncation is
// floor. A pixel within rounding of the circle (|d2 - r2| ~ 1e-13 px^2) may fall on either
// side, as it may in any evaluation of the test.
struct Span {
  int lo, hi;
};
static_assert(sizeof(Span) == 2 * sizeof(int));  // stored two at a time by disc_spans_avx2
inline Span disc_span(double cx, double dy2, double r2, bool strict, int origin) {
  const double half = std::sqrt(std::max(r2 - dy2, 0.0));
  const double a = cx - half - origin, b = cx + half - origin;
  const int fa = static_cast<int>(a), fb = static_cast<int>(b);
  // lo = ceil(a) (strict: floor(a) + 1), hi = floor(b) (strict: ceil(b) - 1).
  const bool a_int = static_cast<double>(fa) == a, b_int = static_cast<double>(fb) == b;
  const int lo = origin + fa + static_cast<int>(strict || !a_int);
  const int hi = origin + fb - static_cast<int>(strict && b_int);
  return {r2 - dy2 >= 0 ? lo : 1, r2 - dy2 >= 0 ? hi : 0};
}

#if VG_WINDOWED_CENTROID_X86
bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

// The four 64-bit lanes of a comparison's mask as four 32-bit lanes.
__attribute__((target("avx2"))) inline __m128i mask_lanes32(__m256d m) {
  return _mm_castps_si128(_mm_shuffle_ps(_mm_castpd_ps(_mm256_castpd256_pd128(m)),
                                         _mm_castpd_ps(_mm256_extractf128_pd(m, 1)),
                                         _MM_SHUFFLE(2, 0, 2, 0)));
}

// disc_span of the rows k = 0, 4, 8, ... (row k: y = y0 + ystep k, dy2 = (y - cy)^2) four rows
// per instruction: on each lane the same operations in the same order (IEEE sqrt, truncation, the
// same comparisons), so the same integers. Returns the first row left to the scalar loop.
__attribute__((target("avx2"))) int disc_spans_avx2(Span* out, int rows, int y0, int ystep,
                                                    double cx, double cy, double r2, bool strict,
                                                    int origin) {
  const __m256d vcx = _mm256_set1_pd(cx), vcy = _mm256_set1_pd(cy), vr2 = _mm256_set1_pd(r2);
  const __m256d vorigin = _mm256_set1_pd(origin), zero = _mm256_setzero_pd();
  const __m128i vo = _mm_set1_epi32(origin), one = _mm_set1_epi32(1);
  const __m128i vstrict = _mm_set1_epi32(strict ? -1 : 0), all = _mm_set1_epi32(-1);
  const __m128i lanes = _mm_setr_epi32(0, ystep, 2 * ystep, 3 * ystep);
  int k = 0;
  for (; k + 3 < rows; k += 4) {
    const __m256d y = _mm256_cvtepi32_pd(_mm_add_epi32(_mm_set1_epi32(y0 + ystep * k), lanes));
    const __m256d dy = _mm256_sub_pd(y, vcy);
    const __m256d rest = _mm256_sub_pd(vr2, _mm256_mul_pd(dy, dy));
    const __m256d half = _mm256_sqrt_pd(_mm256_max_pd(rest, zero));
    const __m256d a = _mm256_sub_pd(_mm256_sub_pd(vcx, half), vorigin);
    const __m256d b = _mm256_sub_pd(_mm256_add_pd(vcx, half), vorigin);
    const __m128i fa = _mm256_cvttpd_epi32(a), fb = _mm256_cvttpd_epi32(b);
    const __m128i a_int = mask_lanes32(_mm256_cmp_pd(_mm256_cvtepi32_pd(fa), a, _CMP_EQ_OQ));
    const __m128i b_int = mask_lanes32(_mm256_cmp_pd(_mm256_cvtepi32_pd(fb), b, _CMP_EQ_OQ));
    const __m128i in = mask_lanes32(_mm256_cmp_pd(rest, zero, _CMP_GE_OQ));
    // lo = origin + fa + (strict || !a_int), hi = origin + fb - (strict && b_int); empty: 1, 0.
    const __m128i lo_add = _mm_and_si128(_mm_or_si128(vstrict, _mm_xor_si128(a_int, all)), one);
    const __m128i hi_sub = _mm_and_si128(_mm_and_si128(vstrict, b_int), one);
    const __m128i lo = _mm_add_epi32(_mm_add_epi32(vo, fa), lo_add);
    const __m128i hi = _mm_sub_epi32(_mm_add_epi32(vo, fb), hi_sub);
    const __m128i lo_or_empty = _mm_or_si128(_mm_and_si128(in, lo), _mm_andnot_si128(in, one));
    const __m128i hi_or_empty = _mm_and_si128(in, hi);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k),
                     _mm_unpacklo_epi32(lo_or_empty, hi_or_empty));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k + 2),
                     _mm_unpackhi_epi32(lo_or_empty, hi_or_empty));
  }
  return k;
}
#endif

// How many of values[0, n) are <= v; values[n, n + 16) must be 255 and v < 255.
int count_at_most(const std::uint8_t* values, int n, std::uint8_t v) {
#if VG_WINDOWED_CENTROID_X86
  const __m128i limit = _mm_set1_epi8(static_cast<char>(v)), zero = _mm_setzero_si128();
  int count = 0;
  for (int i = 0; i < n;) {
    // Per-byte counters (0xFF per hit subtracted), summed before they can overflow.
    __m128i hits = zero;
    for (int k = 0; k < 255 && i < n; ++k, i += 16) {
      const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(values + i));
      hits = _mm_sub_epi8(hits, _mm_cmpeq_epi8(_mm_min_epu8(x, limit), x));
    }
    const __m128i sums = _mm_sad_epu8(hits, zero);
    count += _mm_cvtsi128_si32(sums) + _mm_cvtsi128_si32(_mm_srli_si128(sums, 8));
  }
  return count;
#else
  int count = 0;
  for (int i = 0; i < n; ++i) count += values[i] <= v;
  return count;
#endif
}

// Median of the pixels in the ring r0 <= |x - c| <= r1 (0 when the ring is empty) on every
// ystep-th row from the top one: per row the outer disc's span less the hole's, so no
// per-pixel test. The spans of all rows first (no
// dependency between rows, so their latencies overlap), then the pixels gathered, then the
// median searched from `hint` (any value; the result does not depend on it, only the number of
// counts: two when the hint is the median, eight by bisection from nothing).
int ring_median(const cv::Mat& image, cv::Point2d c, double r0, double r1, int hint,
                bool avx2_spans, int ystep) {
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r1)));
  const int y1 = std::min(image.rows - 1, static_cast<int>(std::ceil(c.y + r1)));
  const int origin = static_cast<int>(std::floor(c.x - r1)) - 2;
  const double r0s = r0 * r0, r1s = r1 * r1;
  std::array<Span, kMaxSide + 8> outer, hole;  // rows: 2 r1 + 2 at most
  const int rows = std::min((y1 - y0) / ystep + 1, static_cast<int>(outer.size()));
  int first = 0;
#if !VG_WINDOWED_CENTROID_X86
  (void)avx2_spans;
#else
  if (avx2_spans && has_avx2()) {
    first = disc_spans_avx2(outer.data(), rows, y0, ystep, c.x, c.y, r1s, false, origin);
    disc_spans_avx2(hole.data(), rows, y0, ystep, c.x, c.y, r0s, true, origin);
  }
#endif
  for (int k = first; k < rows; ++k) {
    const int y = y0 + ystep * k;
    const double dy2 = (y - c.y) * (y - c.y);
    outer[static_cast<std::size_t>(k)] = disc_span(c.x, dy2, r1s, false, origin);
    hole[static_cast<std::size_t>(k)] = disc_span(c.x, dy2, r0s, true, origin);
  }
  // The ring's pixels gathered row span by row span (32-byte copies where the image buffer
  // allows, the span's length kept), then counted.
  std::array<std::uint8_t, 8 * (kMaxSide + 8) * 4 + 64> ring;  // NOLINT: written before read
  int n = 0;
  auto gather = [&](const std::uint8_t* row, int xa, int xb) {
    xa = std::max(xa, 0), xb = std::min(xb, image.cols - 1);
    const int len = xb - xa + 1;
    if (len <= 0) return;
    if (len <= 32 && row + xa + 32 <= image.datalimit) {
      std::memcpy(ring.data() + n, row + xa, 32);
    } else {
      std::memcpy(ring.data() + n, row + xa, static_cast<std::size_t>(len));
    }
    n += len;
  };
  for (int k = 0; k < rows; ++k) {
    const Span o = outer[static_cast<std::size_t>(k)], h = hole[static_cast<std::size_t>(k)];
    const std::uint8_t* row = image.ptr<std::uint8_t>(y0 + ystep * k);
    if (h.lo > h.hi) {
      gather(row, o.lo, o.hi);
    } else {
      gather(row, o.lo, std::min(o.hi, h.lo - 1));
      gather(row, std::max(o.lo, h.hi + 1), o.hi);
    }
  }
  if (n == 0) return 0;
  // The median: the smallest v with at least half the values <= v. Each test a count over the
  // buffer (16 values at a time; the padding of 255 never counts, as v < 255 is counted).
  std::memset(ring.data() + n, 255, 16);
  const auto half_at_most = [&](int v) {
    return v >= 255 || 2 * count_at_most(ring.data(), n, static_cast<std::uint8_t>(v)) >= n;
  };
  // [lo, hi] brackets the median: galloping from the hint, then bisection.
  int lo = 0, hi = 255;
  if (hint >= 0 && hint < 255) {
    if (half_at_most(hint)) {
      hi = hint;
      for (int step = 1;; step *= 2) {
        const int probe = hi - step;
        if (probe < 0) break;
        if (!half_at_most(probe)) {
          lo = probe + 1;
          break;
        }
        hi = probe;
      }
    } else {
      lo = hint + 1;
      for (int step = 1;; step *= 2) {
        const int probe = lo + step - 1;
        if (probe >= 255) break;
        if (half_at_most(probe)) {
          hi = probe;
          break;
        }
        lo = probe + 1;
      }
    }
  }
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (half_at_most(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

// w[i] = exp(-(i - c)^2 k) for i in [i0, i1], by the recurrence w[i + 1] = w[i] r[i],
// r[i + 1] = r[i] q with q = exp(-2k): two exp() per axis instead of one per pixel. Both axes
// in one loop, so that the two recurrences' multiplication latencies overlap.
void gaussian_weights_xy(double* wx, int i0, int i1, double cx, double* wy, int j0, int j1,
                         double cy, double k, double q) {
  double xi = std::exp(-(i0 - cx) * (i0 - cx) * k), rx = std::exp(-(2 * (i0 - cx) + 1) * k);
  double yj = std::exp(-(j0 - cy) * (j0 - cy) * k), ry = std::exp(-(2 * (j0 - cy) + 1) * k);
  const int n = std::min(i1 - i0, j1 - j0);
  for (int m = 0; m <= n; ++m) {
    wx[i0 + m] = xi, wy[j0 + m] = yj;
    xi *= rx, yj *= ry;
    rx *= q, ry *= q;
  }
  for (int i = i0 + n + 1; i <= i1; ++i) wx[i] = xi, xi *= rx, rx *= q;
  for (int j = j0 + n + 1; j <= j1; ++j) wy[j] = yj, yj *= ry, ry *= q;
}

// The window's column sums, in float: for each column i in [i0, i1] of the rows
// top[0], top[step], ... (n rows), s0[i] = sum_j a[j] v(j, i), s1 with b[j], s2 with c[j],
// accumulated row by row from 0 (mul, then add: every path below gives the same bits).
struct ColumnSums {
  const std::uint8_t* top;
  std::size_t step;
  int first;  // the first column wanted
  int rows;
  const float *a, *b, *c;
  float *s0, *s1, *s2;
};

void column_sums_scalar(const ColumnSums& k, int i, int i1) {
  for (; i <= i1; ++i) {
    float x0 = 0, x1 = 0, x2 = 0;
    const std::uint8_t* p = k.top + i;
    for (int j = 0; j < k.rows; ++j, p += k.step) {
      const float v = *p;
      x0 += k.a[j] * v;
      x1 += k.b[j] * v;
      x2 += k.c[j] * v;
    }
    k.s0[i] = x0, k.s1[i] = x1, k.s2[i] = x2;
  }
}

#if VG_WINDOWED_CENTROID_X86
// Four columns at a time, the three sums in registers over all rows.
int column_sums_sse2(const ColumnSums& k, int i, int i1) {
  for (; i + 3 <= i1 || (i <= i1 && i1 - 3 >= k.first); i += 4) {
    i = std::min(i, i1 - 3);  // the last block overlaps the one before: same bits, no tail
    __m128 x0 = _mm_setzero_ps(), x1 = _mm_setzero_ps(), x2 = _mm_setzero_ps();
    const __m128i zero = _mm_setzero_si128();
    const std::uint8_t* p = k.top + i;
    for (int j = 0; j < k.rows; ++j, p += k.step) {
      std::int32_t four;
      std::memcpy(&four, p, 4);
      const __m128 v = _mm_cvtepi32_ps(
          _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(four), zero), zero));
      x0 = _mm_add_ps(x0, _mm_mul_ps(_mm_set1_ps(k.a[j]), v));
      x1 = _mm_add_ps(x1, _mm_mul_ps(_mm_set1_ps(k.b[j]), v));
      x2 = _mm_add_ps(x2, _mm_mul_ps(_mm_set1_ps(k.c[j]), v));
    }
    _mm_storeu_ps(k.s0 + i, x0);
    _mm_storeu_ps(k.s1 + i, x1);
    _mm_storeu_ps(k.s2 + i, x2);
  }
  return i;
}

// Eight columns at a time (AVX2, no FMA: the same rounding as the paths above).
__attribute__((target("avx2"))) int column_sums_avx2(const ColumnSums& k, int i, int i1) {
  for (; i + 7 <= i1 || (i <= i1 && i1 - 7 >= k.first); i += 8) {
    i = std::min(i, i1 - 7);  // the last block overlaps the one before: same bits, no tail
    __m256 x0 = _mm256_setzero_ps(), x1 = _mm256_setzero_ps(), x2 = _mm256_setzero_ps();
    const std::uint8_t* p = k.top + i;
    for (int j = 0; j < k.rows; ++j, p += k.step) {
      const __m256 v = _mm256_cvtepi32_ps(
          _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
      x0 = _mm256_add_ps(x0, _mm256_mul_ps(_mm256_set1_ps(k.a[j]), v));
      x1 = _mm256_add_ps(x1, _mm256_mul_ps(_mm256_set1_ps(k.b[j]), v));
      x2 = _mm256_add_ps(x2, _mm256_mul_ps(_mm256_set1_ps(k.c[j]), v));
    }
    _mm256_storeu_ps(k.s0 + i, x0);
    _mm256_storeu_ps(k.s1 + i, x1);
    _mm256_storeu_ps(k.s2 + i, x2);
  }
  return i;
}

#endif

void column_sums(const ColumnSums& k, int i0, int i1, detail::ColumnIsa isa) {
  int i = i0;
#if VG_WINDOWED_CENTROID_X86
  if (isa == detail::ColumnIsa::Best && has_avx2()) i = column_sums_avx2(k, i, i1);
  if (isa != detail::ColumnIsa::Scalar) i = column_sums_sse2(k, i, i1);
#else
  (void)isa;
#endif
  column_sums_scalar(k, i, i1);
}

// The window's moments over the columns [i0, i1] from the column sums, less the background
// (b times the sums of the row weights: bw, bwy, bwy2). Two accumulators per moment, for the
// columns at even and odd offsets from i0, added at the end: two columns per SSE2 instruction,
// and the plain C++ path the same operations in the same order (the same bits).
struct Moments {
  double sw, swx, swy, swr2;
  double swxx, swxy, swyy;  // the second moments apart (for Newton's step)
};
struct MomentInputs {
  const double* wx;
  const float *col_w, *col_wy, *col_wy2;
  double cx, bw, bwy, bwy2;
};
Moments window_moments(const MomentInputs& in, int i0, int i1, bool simd) {
  double acc[7][2] = {};
  int i = i0;
#if VG_WINDOWED_CENTROID_X86
  const int pairs_end = simd ? i1 : i0;  // without: every column to the plain loop
  __m128d s0 = _mm_setzero_pd(), s1 = s0, s2 = s0, s3 = s0, s4 = s0, s5 = s0, s6 = s0;
  const __m128d bw = _mm_set1_pd(in.bw), bwy = _mm_set1_pd(in.bwy), bwy2 = _mm_set1_pd(in.bwy2);
  for (; i + 1 <= pairs_end; i += 2) {
    const __m128d dx = _mm_sub_pd(_mm_set_pd(i + 1, i), _mm_set1_pd(in.cx));
    const __m128d w = _mm_loadu_pd(in.wx + i);
    // Two floats by an unaligned 64-bit load (movq): f + i is only 4-byte aligned.
    auto two = [i](const float* f) {
      return _mm_cvtps_pd(
          _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(f + i))));
    };
    const __m128d cw = _mm_sub_pd(two(in.col_w), bw);
    const __m128d cwy = _mm_sub_pd(two(in.col_wy), bwy);
    const __m128d cwy2 = _mm_sub_pd(two(in.col_wy2), bwy2);
    const __m128d wdx = _mm_mul_pd(w, dx), dx2cw = _mm_mul_pd(_mm_mul_pd(dx, dx), cw);
    s0 = _mm_add_pd(s0, _mm_mul_pd(w, cw));
    s1 = _mm_add_pd(s1, _mm_mul_pd(wdx, cw));
    s2 = _mm_add_pd(s2, _mm_mul_pd(w, cwy));
    s3 = _mm_add_pd(s3, _mm_mul_pd(w, _mm_add_pd(dx2cw, cwy2)));
    s4 = _mm_add_pd(s4, _mm_mul_pd(w, dx2cw));
    s5 = _mm_add_pd(s5, _mm_mul_pd(wdx, cwy));
    s6 = _mm_add_pd(s6, _mm_mul_pd(w, cwy2));
  }
  _mm_storeu_pd(acc[0], s0);
  _mm_storeu_pd(acc[1], s1);
  _mm_storeu_pd(acc[2], s2);
  _mm_storeu_pd(acc[3], s3);
  _mm_storeu_pd(acc[4], s4);
  _mm_storeu_pd(acc[5], s5);
  _mm_storeu_pd(acc[6], s6);
#else
  (void)simd;
#endif
  for (; i <= i1; ++i) {
    const int lane = (i - i0) & 1;
    const double dx = i - in.cx;
    const double w = in.wx[i];
    const double cw = static_cast<double>(in.col_w[i]) - in.bw;
    const double cwy = static_cast<double>(in.col_wy[i]) - in.bwy;
    const double cwy2 = static_cast<double>(in.col_wy2[i]) - in.bwy2;
    const double wdx = w * dx, dx2cw = dx * dx * cw;
    acc[0][lane] += w * cw;
    acc[1][lane] += wdx * cw;
    acc[2][lane] += w * cwy;
    acc[3][lane] += w * (dx2cw + cwy2);
    acc[4][lane] += w * dx2cw;
    acc[5][lane] += wdx * cwy;
    acc[6][lane] += w * cwy2;
  }
  return {acc[0][0] + acc[0][1], acc[1][0] + acc[1][1], acc[2][0] + acc[2][1],
          acc[3][0] + acc[3][1], acc[4][0] + acc[4][1], acc[5][0] + acc[5][1],
          acc[6][0] + acc[6][1]};
}

}  // namespace

namespace detail {

std::optional<WindowedCentroid> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                                  double area_px, const WindowedCentroidParams& p,
                                                  ColumnIsa isa, int background_hint) {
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
  const int background = ring_median(image, start, reach, reach + 2, background_hint,
                                     isa == detail::ColumnIsa::Best, std::max(1, p.ring_row_step));
  const double b = background;
  const double inv2s2 = 1 / (2 * s * s);
  const double q = std::exp(-2 * inv2s2);
  cv::Point2d c = start;
  std::array<double, kMaxSide> wx, wy;  // written before read
  std::array<float, kMaxSide> fw, fwdy, fwdy2, col_w, col_wy, col_wy2;
  for (int it = 0; it < p.iterations; ++it) {
    // The gaussian window is separable: one row and one column of weights per iteration,
    // cut at `reach` (its weight there is exp(-8)). Coordinates relative to the patch corner.
    const double cx = c.x - px0, cy = c.y - py0;
    const int i0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
    const int i1 = std::min(side - 1, static_cast<int>(std::ceil(cx + reach)));
    const int j0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
    const int j1 = std::min(side - 1, static_cast<int>(std::ceil(cy + reach)));
    gaussian_weights_xy(wx.data(), i0, i1, cx, wy.data(), j0, j1, cy, inv2s2, q);
    // Column sums first (over the rows, of wy, wy dy and wy dy^2 times the image): no
    // reduction chain across columns. The background b comes off afterwards, as b times the
    // sums of the weights alone. In float, at most 2 reach + 1 terms per column, so the
    // relative error stays ~1e-6 (the centre moves by ~1e-5 px at most, three orders below
    // the noise of an LED centre).
    double sum_wy = 0, sum_wydy = 0, sum_wydy2 = 0;
    for (int j = j0; j <= j1; ++j) {
      const double dy = j - cy;
      const double w = wy[j], wdy = w * dy, wdy2 = wdy * dy;
      sum_wy += w, sum_wydy += wdy, sum_wydy2 += wdy2;
      fw[j - j0] = static_cast<float>(w);
      fwdy[j - j0] = static_cast<float>(wdy);
      fwdy2[j - j0] = static_cast<float>(wdy2);
    }
    const ColumnSums sums{image.ptr<std::uint8_t>(py0 + j0) + px0,
                          image.step[0],
                          i0,
                          j1 - j0 + 1,
                          fw.data(),
                          fwdy.data(),
                          fwdy2.data(),
                          col_w.data(),
                          col_wy.data(),
                          col_wy2.data()};
    column_sums(sums, i0, i1, isa);
    const Moments m = window_moments({wx.data(), col_w.data(), col_wy.data(), col_wy2.data(), cx,
                                      b * sum_wy, b * sum_wydy, b * sum_wydy2},
                                     i0, i1, isa != detail::ColumnIsa::Scalar);
    const double sw = m.sw, swx = m.swx, swy = m.swy, swr2 = m.swr2;
    if (!(sw > 0)) return std::nullopt;
    // Gain of the step: for a gaussian spot of sigma p under the window of sigma s the
    // windowed centroid moves by s^2 / (s^2 + p^2) of the offset; q = (windowed second
    // moment) / s^2 = p^2 / (s^2 + p^2) gives the gain 1 / (1 - q) that cancels it in one
    // step (2 for a matched window). The fixed point, the spot's centre, does not depend on it.
    const double moment = std::clamp(swr2 / sw / 2 / (s * s), 0.0, 0.5);
    const double gain = 1 / (1 - moment);
    cv::Point2d step(gain * swx / sw, gain * swy / sw);
    // Newton's step on the window's first moments (they vanish at the fixed point): their
    // derivatives in c are the second moments, d(swx)/dcx = swxx / s^2 - sw and so on, so the
    // 2x2 Jacobian J costs no pixel more. The gain step above is J's value for a round
    // gaussian spot; J itself also has the spot's ellipticity and tilt, and the error after
    // the step is quadratic in its size h: at most newton_bound h^2 / s (measured).
    bool newton = false;
    if (p.newton_stop_px > 0) {
      const double inv_s2 = 1 / (s * s);
      const double jxx = m.swxx * inv_s2 - sw, jyy = m.swyy * inv_s2 - sw, jxy = m.swxy * inv_s2;
      const double det = jxx * jyy - jxy * jxy;
      if (jxx < 0 && det > 0) {  // negative definite: the moments' zero is a true centre
        step = {-(jyy * swx - jxy * swy) / det, -(jxx * swy - jxy * swx) / det};
        newton = true;
      }
    }
    c += step;
    if (cv::norm(c - start) > s + 1) return std::nullopt;
    if (std::abs(step.x) < p.tolerance_px && std::abs(step.y) < p.tolerance_px) break;
    if (newton && kNewtonBound * (step.x * step.x + step.y * step.y) / s <= p.newton_stop_px) break;
  }
  return WindowedCentroid{c, background};
}

std::optional<cv::Point2d> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                             double area_px, const WindowedCentroidParams& p,
                                             ColumnIsa isa) {
  if (const auto w = windowed_centroid(image, start, area_px, p, isa, -1)) return w->centre;
  return std::nullopt;
}

}  // namespace detail

std::optional<cv::Point2d> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                             double area_px, const WindowedCentroidParams& p) {
  return detail::windowed_centroid(image, start, area_px, p, detail::ColumnIsa::Best);
}

std::optional<WindowedCentroid> windowed_centroid_with_background(const cv::Mat& image,
                                                                  cv::Point2d start, double area_px,
                                                                  int background_hint,
                                                                  const WindowedCentroidParams& p) {
  return detail::windowed_centroid(image, start, area_px, p, detail::ColumnIsa::Best,
                                   background_hint);
}

}  // namespace vg::detect
