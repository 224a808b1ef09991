#include "vg/detect/run_image.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "run_scan.hpp"

namespace vg::detect {
namespace {

using detail::kBlock;

// Bright-pixel masks of 64 pixels: bit i set when p[i] > threshold.
class BlockTest {
 public:
  explicit BlockTest(int threshold) : level_(static_cast<std::uint8_t>(threshold + 1)) {
#if defined(__SSE2__)
    level_v_ = _mm_set1_epi8(static_cast<char>(level_));
#endif
  }

#if defined(__SSE2__)
  // p >= level  <=>  max(p, level) == p  (unsigned bytes).
  [[nodiscard]] std::uint32_t ge16(__m128i v) const {
    return static_cast<std::uint32_t>(
        _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, level_v_), v)));
  }
  static __m128i load(const std::uint8_t* p, int i) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
  }
  [[nodiscard]] bool any(const std::uint8_t* p) const {
    const __m128i m =
        _mm_max_epu8(_mm_max_epu8(load(p, 0), load(p, 1)), _mm_max_epu8(load(p, 2), load(p, 3)));
    return ge16(m) != 0;
  }
  [[nodiscard]] bool any2(const std::uint8_t* p) const {
    const __m128i a =
        _mm_max_epu8(_mm_max_epu8(load(p, 0), load(p, 1)), _mm_max_epu8(load(p, 2), load(p, 3)));
    const __m128i b =
        _mm_max_epu8(_mm_max_epu8(load(p, 4), load(p, 5)), _mm_max_epu8(load(p, 6), load(p, 7)));
    return ge16(_mm_max_epu8(a, b)) != 0;
  }
  [[nodiscard]] bool all(const std::uint8_t* p) const {
    const __m128i m =
        _mm_min_epu8(_mm_min_epu8(load(p, 0), load(p, 1)), _mm_min_epu8(load(p, 2), load(p, 3)));
    return ge16(m) == 0xFFFFu;
  }
  [[nodiscard]] std::uint64_t mask(const std::uint8_t* p) const {
    return static_cast<std::uint64_t>(ge16(load(p, 0))) |
           static_cast<std::uint64_t>(ge16(load(p, 1))) << 16 |
           static_cast<std::uint64_t>(ge16(load(p, 2))) << 32 |
           static_cast<std::uint64_t>(ge16(load(p, 3))) << 48;
  }
#else
  [[nodiscard]] std::uint64_t mask(const std::uint8_t* p) const {
    std::uint64_t m = 0;
    for (int i = 0; i < kBlock; ++i) m |= static_cast<std::uint64_t>(p[i] >= level_) << i;
    return m;
  }
  [[nodiscard]] bool any(const std::uint8_t* p) const { return mask(p) != 0; }
  [[nodiscard]] bool any2(const std::uint8_t* p) const { return any(p) || any(p + kBlock); }
  [[nodiscard]] bool all(const std::uint8_t* p) const { return ~mask(p) == 0; }
#endif

 private:
  std::uint8_t level_;
#if defined(__SSE2__)
  __m128i level_v_;
#endif
};

}  // namespace

void RunImage::encode(const cv::Mat& image, const cv::Rect& area, int threshold) {
  runs_.clear();
  y0_ = area.y;
  rows_ = area.height;
  row_begin_.resize(static_cast<std::size_t>(rows_) + 1);
  const BlockTest test(std::clamp(threshold, 0, 254));
  for (int r = 0; r < rows_; ++r) {
    row_begin_[static_cast<std::size_t>(r)] = static_cast<int>(runs_.size());
    const int y = area.y + r;
    if (threshold >= 255) continue;  // nothing is above 255
    if (threshold < 0) {             // everything is
      runs_.push_back(Run{area.x, area.x + area.width - 1, y});
      continue;
    }
    detail::RowRuns row(runs_, area.x, y);
    detail::scan_row(image.ptr<std::uint8_t>(y) + area.x, area.width, image.cols - area.x, test,
                     row);
  }
  row_begin_[static_cast<std::size_t>(rows_)] = static_cast<int>(runs_.size());
}

int RunImage::find(int y, int x) const noexcept { return find_overlap(y, x, x); }

int RunImage::find_overlap(int y, int x0, int x1) const noexcept {
  if (y < y0_ || y >= y0_ + rows_) return -1;
  const auto first = runs_.begin() + row_begin(y);
  const auto last = runs_.begin() + row_begin(y + 1);
  // The first run that ends at or after x0; it overlaps when it also starts at or before x1.
  const auto it =
      std::lower_bound(first, last, x0, [](const Run& r, int col) { return r.x1 < col; });
  if (it == last || it->x0 > x1) return -1;
  return static_cast<int>(it - runs_.begin());
}

}  // namespace vg::detect
