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

WindowSums window_sums_avx512(const WindowJob& j) {
  alignas(64) static constexpr std::uint8_t kLane[64] = {
      0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 0,  1,  2,  3, 4,  5,
      6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 0,  1,  2,  3,  4,  5,  6,  7,  8,  9, 10, 11,
      12, 13, 14, 15, 0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15};
  const __m512i xrel = _mm512_load_si512(static_cast<const void*>(kLane));
  const __m512i zero = _mm512_setzero_si512();
  const __m512i ones8 = _mm512_set1_epi8(1);
  const __m512i ones16 = _mm512_set1_epi16(1);
  const __m512i level = _mm512_set1_epi8(static_cast<char>(j.threshold + 1));
  // 64-bit lanes 2k and 2k + 1 hold the sums of row k of the four.
  const __m512i row_of_lane = _mm512_set_epi64(3, 3, 2, 2, 1, 1, 0, 0);
  const std::uint64_t cols16 = (std::uint64_t{1} << j.width) - 1;
  const std::uint64_t box16 =
      ((std::uint64_t{1} << j.box_x1) - 1) & ~((std::uint64_t{1} << j.box_x0) - 1);
  const std::uint64_t cols4 = cols16 * 0x0001000100010001ull;  // the row mask, four times
  const std::uint64_t box4 = box16 * 0x0001000100010001ull;
  __m512i acc_v = zero, acc_n = zero, acc_x = zero, acc_vy = zero, acc_ny = zero;
  __m512i acc_mv = zero, acc_vx = zero;
  std::int64_t margin_n = 0;
  const int y_end = j.y + j.height;
  for (int y = j.y; y < y_end; y += 4) {
    // Rows past the window are read again from row y and masked out.
    const int n = y_end - y < 4 ? y_end - y : 4;
    const std::uint8_t* p = j.first + static_cast<std::size_t>(y - j.y) * j.stride;
    const std::size_t s1 = n > 1 ? j.stride : 0;
    const std::size_t s2 = n > 2 ? 2 * j.stride : 0;
    const std::size_t s3 = n > 3 ? 3 * j.stride : 0;
    __m512i v = _mm512_castsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
    v = _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s1)), 1);
    v = _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s2)), 2);
    v = _mm512_inserti32x4(v, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + s3)), 3);
    const std::uint64_t cols = cols4 >> (16 * (4 - n));
    // Box rows among the four: [b0, b1) relative to y.
    const int b0 = j.box_y0 - y < 0 ? 0 : (j.box_y0 - y > 4 ? 4 : j.box_y0 - y);
    const int b1 = j.box_y1 - y < 0 ? 0 : (j.box_y1 - y > 4 ? 4 : j.box_y1 - y);
    const std::uint64_t in_box = b1 > b0 ? (box4 >> (16 * (4 - (b1 - b0)))) << (16 * b0) : 0;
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
  }
  WindowSums s;
  s.margin_n = margin_n;
  s.margin_v = _mm512_reduce_add_epi64(acc_mv);
  s.n = _mm512_reduce_add_epi64(acc_n);
  s.sum_v = _mm512_reduce_add_epi64(acc_v);
  s.sum_vx = _mm512_reduce_add_epi32(acc_vx) + s.sum_v * j.x;
  s.sum_x = _mm512_reduce_add_epi64(acc_x) + s.n * j.x;
  s.sum_vy = _mm512_reduce_add_epi64(acc_vy);
  s.sum_ny = _mm512_reduce_add_epi64(acc_ny);
  return s;
}

}  // namespace vg::detect::detail
