#pragma once
// Brightest pixel of a set of runs (internal header). With SSE2 the running maximum is kept
// as 16 lanes: each run costs a load, a mask and a max (overlapping loads for long runs, max
// being idempotent), and the lanes are reduced once per target.
#include <algorithm>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "vg/detect/run.hpp"

namespace vg::detect::detail {

#if defined(__SSE2__)
class PeakAcc {
 public:
  // Pixels x0..x1 of `row`; `cols` is the width of the image row (reads stay inside it).
  void add(const std::uint8_t* row, int x0, int x1, int cols) {
    const int len = x1 - x0 + 1;
    if (len >= 16) {
      for (int x = x0; x + 16 <= x1 + 1; x += 16) acc_ = _mm_max_epu8(acc_, load(row + x));
      acc_ = _mm_max_epu8(acc_, load(row + x1 - 15));
    } else if (x0 + 16 <= cols) {
      const __m128i keep =
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(kFirstBytes + 16 - len));
      acc_ = _mm_max_epu8(acc_, _mm_and_si128(load(row + x0), keep));
    } else {  // a short run near the right edge of the image: one pixel at a time
      std::uint8_t m = 0;
      for (int x = x0; x <= x1; ++x) m = std::max(m, row[x]);
      acc_ = _mm_max_epu8(acc_, _mm_cvtsi32_si128(m));
    }
  }
  void merge(const PeakAcc& other) { acc_ = _mm_max_epu8(acc_, other.acc_); }
  [[nodiscard]] std::uint8_t value() const {
    __m128i m = _mm_max_epu8(acc_, _mm_srli_si128(acc_, 8));
    m = _mm_max_epu8(m, _mm_srli_si128(m, 4));
    m = _mm_max_epu8(m, _mm_srli_si128(m, 2));
    m = _mm_max_epu8(m, _mm_srli_si128(m, 1));
    return static_cast<std::uint8_t>(_mm_cvtsi128_si32(m) & 0xFF);
  }

 private:
  static __m128i load(const std::uint8_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  }
  // 16 x 0xFF then 16 x 0: the 16 bytes from (16 - len) keep the first len lanes.
  alignas(16) static constexpr std::uint8_t kFirstBytes[32] = {
      0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
      0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0,    0,    0,    0,    0,    0,
      0,    0,    0,    0,    0,    0,    0,    0,    0,    0};
  __m128i acc_{_mm_setzero_si128()};
};
#else
class PeakAcc {
 public:
  void add(const std::uint8_t* row, int x0, int x1, int /*cols*/) {
    for (int x = x0; x <= x1; ++x) peak_ = std::max(peak_, row[x]);
  }
  void merge(const PeakAcc& other) { peak_ = std::max(peak_, other.peak_); }
  [[nodiscard]] std::uint8_t value() const { return peak_; }

 private:
  std::uint8_t peak_{0};
};
#endif

}  // namespace vg::detect::detail
