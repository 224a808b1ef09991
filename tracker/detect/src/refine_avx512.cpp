// The weighted refinement's sums with AVX-512BW: four window rows of 16 pixels per register,
// the bright/kept/margin masks in mask registers. The same integer sums as the reference
// loop (refine.cpp), so the same centre. Nothing else lives here (see run_scan.hpp).
#include <immintrin.h>

#include "window_sums.hpp"

#if defined(__GNUC__) && !defined(__clang__)
// GCC 12 warns inside its own AVX-512 headers (the self-initialised _mm*_undefined_* values
// that casts, extracts and reductions use): a known false positive, silenced for this file.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace vg::detect::detail {
namespace {

// Each pixel's column in its window row (x relative to the window), four rows of 16.
alignas(64) constexpr std::uint8_t kLane[64] = {
    0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 0,  1,  2,  3, 4,  5,
    6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 0,  1,  2,  3,  4,  5,  6,  7,  8,  9, 10, 11,
    12, 13, 14, 15, 0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15};

// The bits of columns [x0, x1) of a 16-pixel row, repeated for the four rows of a register.
inline std::uint64_t four_rows_of(int x0, int x1) {
  const std::uint64_t row = ((std::uint64_t{1} << x1) - 1) & ~((std::uint64_t{1} << x0) - 1);
  return row * 0x0001000100010001ull;
}

// Rows y.. y + 3 of the window (16 bytes each) in one register; rows past the window's n
// rows are read again from row y and masked out by the caller.
inline __m512i load4(const std::uint8_t* p, int n, std::size_t stride) {
  const std::size_t s1 = n > 1 ? stride : 0;
  const std::size_t s2 = n > 2 ? 2 * stride : 0;
  const std::size_t s3 = n > 3 ? 3 * stride : 0;
  __m512i v = _mm512_castsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  v = _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s1)), 1);
  v = _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s2)), 2);
  return _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s3)), 3);
}

// The bits of the box's pixels among rows y.. y + 3 (box4: the box's columns, four times).
inline std::uint64_t box_bits(const WindowJob& j, int y, std::uint64_t box4) {
  const int b0 = j.box_y0 - y < 0 ? 0 : (j.box_y0 - y > 4 ? 4 : j.box_y0 - y);
  const int b1 = j.box_y1 - y < 0 ? 0 : (j.box_y1 - y > 4 ? 4 : j.box_y1 - y);
  return b1 > b0 ? (box4 >> (16 * (4 - (b1 - b0)))) << (16 * b0) : 0;
}

// Calls f(y, v, cols, in_box) for each group of four window rows from y: v the pixels, cols
// the bits of the window's pixels among them, in_box those of the box's.
template <class F>
inline void for_each_four_rows(const WindowJob& j, F&& f) {
  const std::uint64_t cols4 = four_rows_of(0, j.width);
  const std::uint64_t box4 = four_rows_of(j.box_x0, j.box_x1);
  const int y_end = j.y + j.height;
  for (int y = j.y; y < y_end; y += 4) {
    const int n = y_end - y < 4 ? y_end - y : 4;  // rows past the window are masked out
    const __m512i v = load4(j.first + static_cast<std::size_t>(y - j.y) * j.stride, n, j.stride);
    f(y, v, cols4 >> (16 * (4 - n)), box_bits(j, y, box4));
  }
}

// Pairs of 32-bit sums added into the 64-bit lanes that hold them.
inline __m512i widen_to_64(__m512i v) {
  return _mm512_add_epi64(_mm512_srli_epi64(v, 32),
                          _mm512_and_si512(v, _mm512_set1_epi64(0xFFFFFFFF)));
}

// Two accumulators interleaved per 128-bit lane: {a0 + a1, b0 + b1, a2 + a3, b2 + b3, ...}.
inline __m512i pair_sums(__m512i a, __m512i b) {
  return _mm512_add_epi64(_mm512_unpacklo_epi64(a, b), _mm512_unpackhi_epi64(a, b));
}

// The sums of an isolated window (no pixel outside the box above the threshold), four rows
// at a time: every pixel of the window carries a weight, so the counts and coordinate sums
// are those of the rectangle and only the pixel sums remain (v over the window and over its
// margin, v x, v y).
class IsolatedSums {
 public:
  explicit IsolatedSums(const WindowJob& j)
      : level_(_mm512_set1_epi8(static_cast<char>(j.threshold + 1))) {}

  // Rows y.. y + 3 (v), cols: the window's pixels among them, in_box: the box's.
  [[gnu::always_inline]] void add(int y, __m512i v, std::uint64_t cols, std::uint64_t in_box) {
    const __m512i zero = _mm512_setzero_si512();
    const __m512i row_of_lane = _mm512_set_epi64(3, 3, 2, 2, 1, 1, 0, 0);
    const std::uint64_t margin = cols & ~in_box;
    bright_margin_ |= _mm512_mask_cmpge_epu8_mask(margin, v, level_);
    const __m512i kv = _mm512_maskz_mov_epi8(cols, v);
    const __m512i row_v = _mm512_sad_epu8(kv, zero);
    v_ = _mm512_add_epi64(v_, row_v);
    vy_ = _mm512_add_epi64(
        vy_, _mm512_mul_epu32(row_v, _mm512_add_epi64(row_of_lane, _mm512_set1_epi64(y))));
    mv_ = _mm512_add_epi64(mv_, _mm512_sad_epu8(_mm512_maskz_mov_epi8(margin, v), zero));
    vx_ = _mm512_add_epi32(
        vx_, _mm512_madd_epi16(
                 _mm512_maddubs_epi16(kv, _mm512_load_si512(static_cast<const void*>(kLane))),
                 _mm512_set1_epi16(1)));
  }

  // False (s untouched) when some margin pixel was bright. The four sums in one reduction
  // tree: {v, mv} and {vx, vy}.
  bool finish(const WindowJob& j, WindowSums& s) const {
    if (bright_margin_ != 0) return false;
    const __m512i p1 = pair_sums(v_, mv_);
    const __m512i p2 = pair_sums(widen_to_64(vx_), vy_);
    const __m512i folded =
        _mm512_add_epi64(_mm512_shuffle_i64x2(p1, p2, 0x44), _mm512_shuffle_i64x2(p1, p2, 0xEE));
    const __m512i total = _mm512_add_epi64(folded, _mm512_shuffle_i64x2(folded, folded, 0xB1));
    alignas(64) std::int64_t sum[8];
    _mm512_store_si512(static_cast<void*>(sum), total);
    const std::int64_t w = j.width;
    const std::int64_t h = j.height;
    const std::int64_t box_pixels =
        static_cast<std::int64_t>(j.box_x1 - j.box_x0) * (j.box_y1 - j.box_y0);
    s.n = w * h;
    s.margin_n = s.n - box_pixels;
    s.sum_v = sum[0];
    s.margin_v = sum[1];
    s.sum_vx = sum[4] + s.sum_v * j.x;
    s.sum_vy = sum[5];
    s.sum_x = h * (w * (2 * static_cast<std::int64_t>(j.x) + w - 1) / 2);  // h x (x + .. + x+w-1)
    s.sum_ny = w * (h * (2 * static_cast<std::int64_t>(j.y) + h - 1) / 2);
    return true;
  }

 private:
  __m512i level_;
  __m512i v_{_mm512_setzero_si512()}, mv_{_mm512_setzero_si512()};
  __m512i vy_{_mm512_setzero_si512()}, vx_{_mm512_setzero_si512()};
  std::uint64_t bright_margin_{0};
};

// Any window: the groups of four rows from for_each_four_rows.
bool isolated_window_sums(const WindowJob& j, WindowSums& s) {
  IsolatedSums sums(j);
  for_each_four_rows(j, [&](int y, __m512i v, std::uint64_t cols, std::uint64_t in_box) {
    sums.add(y, v, cols, in_box);
  });
  return sums.finish(j, s);
}

// The sixteen bits of each of the (up to four) rows set in `rows`, in a four-row register.
constexpr std::uint64_t row_bits(unsigned rows) {
  std::uint64_t m = 0;
  for (int k = 0; k < 4; ++k) m |= ((rows >> k) & 1u) != 0 ? std::uint64_t{0xFFFF} << (16 * k) : 0;
  return m;
}
alignas(64) constexpr std::uint64_t kRowBits[16] = {
    row_bits(0),  row_bits(1),  row_bits(2),  row_bits(3), row_bits(4),  row_bits(5),
    row_bits(6),  row_bits(7),  row_bits(8),  row_bits(9), row_bits(10), row_bits(11),
    row_bits(12), row_bits(13), row_bits(14), row_bits(15)};

// Windows of at most 12 rows (the usual spot): the groups of four rows unrolled, every row's
// pointer and every group's masks worked out before the loads (in for_each_four_rows they are
// about twice the vector work); the four sums of a group share one reduction tree.
bool isolated_small_window_sums(const WindowJob& j, WindowSums& s) {
  const int h = j.height;
  const std::uint64_t cols4 = four_rows_of(0, j.width);
  const std::uint64_t box4 = four_rows_of(j.box_x0, j.box_x1);
  const unsigned live = (1u << h) - 1;
  const int b0 = j.box_y0 - j.y < 0 ? 0 : (j.box_y0 - j.y > 12 ? 12 : j.box_y0 - j.y);
  const int b1 = j.box_y1 - j.y < 0 ? 0 : (j.box_y1 - j.y > 12 ? 12 : j.box_y1 - j.y);
  const unsigned box_rows = b1 > b0 ? ((1u << b1) - 1) & ~((1u << b0) - 1) : 0;
  const auto row = [&](int r) {  // rows past the window: the first again (masked out)
    return reinterpret_cast<const __m128i*>(j.first +
                                            static_cast<std::size_t>(r < h ? r : 0) * j.stride);
  };
  IsolatedSums sums(j);
  // Inlined by force: as a call (GCC's choice) it cost ~0.4 us a frame at 165 targets.
  const auto group = [&](int g) __attribute__((always_inline)) {
    __m512i v = _mm512_castsi128_si512(_mm_loadu_si128(row(4 * g)));
    v = _mm512_inserti32x4(v, _mm_loadu_si128(row(4 * g + 1)), 1);
    v = _mm512_inserti32x4(v, _mm_loadu_si128(row(4 * g + 2)), 2);
    v = _mm512_inserti32x4(v, _mm_loadu_si128(row(4 * g + 3)), 3);
    sums.add(j.y + 4 * g, v, cols4 & kRowBits[(live >> (4 * g)) & 15u],
             box4 & kRowBits[(box_rows >> (4 * g)) & 15u]);
  };
  group(0);
  if (h > 4) group(1);
  if (h > 8) group(2);
  return sums.finish(j, s);
}

}  // namespace

void window_sums_avx512(const WindowJob& j, WindowSums& s) {
  if (j.height <= 12 ? isolated_small_window_sums(j, s) : isolated_window_sums(j, s)) return;
  const __m512i xrel = _mm512_load_si512(static_cast<const void*>(kLane));
  const __m512i zero = _mm512_setzero_si512();
  const __m512i ones8 = _mm512_set1_epi8(1);
  const __m512i ones16 = _mm512_set1_epi16(1);
  const __m512i level = _mm512_set1_epi8(static_cast<char>(j.threshold + 1));
  // 64-bit lanes 2k and 2k + 1 hold the sums of row k of the four.
  const __m512i row_of_lane = _mm512_set_epi64(3, 3, 2, 2, 1, 1, 0, 0);
  __m512i acc_v = zero, acc_n = zero, acc_x = zero, acc_vy = zero, acc_ny = zero;
  __m512i acc_mv = zero, acc_vx = zero;
  std::int64_t margin_n = 0;
  for_each_four_rows(j, [&](int y, __m512i v, std::uint64_t cols, std::uint64_t in_box) {
    const std::uint64_t bright = _mm512_cmpge_epu8_mask(v, level);
    const std::uint64_t keep = cols & ~(bright & ~in_box);
    const std::uint64_t margin = keep & ~in_box;
    const __m512i kv = _mm512_maskz_mov_epi8(keep, v);
    const __m512i yy = _mm512_add_epi64(row_of_lane, _mm512_set1_epi64(y));
    const __m512i row_v = _mm512_sad_epu8(kv, zero);
    const __m512i row_n = _mm512_sad_epu8(_mm512_maskz_mov_epi8(keep, ones8), zero);
    acc_v = _mm512_add_epi64(acc_v, row_v);
    acc_n = _mm512_add_epi64(acc_n, row_n);
    acc_vy = _mm512_add_epi64(acc_vy, _mm512_mul_epu32(row_v, yy));
    acc_ny = _mm512_add_epi64(acc_ny, _mm512_mul_epu32(row_n, yy));
    acc_x = _mm512_add_epi64(acc_x, _mm512_sad_epu8(_mm512_maskz_mov_epi8(keep, xrel), zero));
    acc_mv = _mm512_add_epi64(acc_mv, _mm512_sad_epu8(_mm512_maskz_mov_epi8(margin, v), zero));
    margin_n += __builtin_popcountll(margin);
    // v * x (x < 16) in 16-bit pairs, then 32-bit sums.
    acc_vx = _mm512_add_epi32(acc_vx, _mm512_madd_epi16(_mm512_maddubs_epi16(kv, xrel), ones16));
  });
  // The seven sums in one reduction tree: pairs of accumulators interleaved per 128-bit lane,
  // then the four 128-bit lanes folded, leaving {v, n, x, vy, ny, mv, vx, 0}.
  const __m512i vx64 = widen_to_64(acc_vx);
  const auto pair = pair_sums;
  const __m512i vn = pair(acc_v, acc_n);
  const __m512i xvy = pair(acc_x, acc_vy);
  const __m512i nymv = pair(acc_ny, acc_mv);
  const __m512i vx0 = pair(vx64, zero);
  // 128-bit lanes [A0 A1 A2 A3] of a and [B0 B1 B2 B3] of b -> [A0+A2 A1+A3 B0+B2 B1+B3].
  const auto fold = [](__m512i a, __m512i b) {
    return _mm512_add_epi64(_mm512_shuffle_i64x2(a, b, 0x44), _mm512_shuffle_i64x2(a, b, 0xEE));
  };
  const __m512i ab = fold(vn, xvy);
  const __m512i cd = fold(nymv, vx0);
  const __m512i all =
      _mm512_add_epi64(_mm512_shuffle_i64x2(ab, cd, 0x88), _mm512_shuffle_i64x2(ab, cd, 0xDD));
  alignas(64) std::int64_t sum[8];
  _mm512_store_si512(static_cast<void*>(sum), all);
  s.margin_n = margin_n;
  s.margin_v = sum[5];
  s.n = sum[1];
  s.sum_v = sum[0];
  s.sum_vx = sum[6] + s.sum_v * j.x;
  s.sum_x = sum[2] + s.n * j.x;
  s.sum_vy = sum[3];
  s.sum_ny = sum[4];
}

}  // namespace vg::detect::detail
