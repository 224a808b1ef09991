#include "vg/detect/run_image.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vg::detect {
namespace {

constexpr int kBlock = 64;  // pixels tested per early-out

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
  [[nodiscard]] bool all(const std::uint8_t* p) const { return ~mask(p) == 0; }
#endif

 private:
  std::uint8_t level_;
#if defined(__SSE2__)
  __m128i level_v_;
#endif
};

// Turns the bright masks of consecutive blocks of one row into runs.
class RowRuns {
 public:
  RowRuns(std::vector<Run>& out, int x_offset, int y) : out_(out), x_offset_(x_offset), y_(y) {}

  [[nodiscard]] bool in_run() const noexcept { return in_run_; }

  // Bits at and above `bits` must be 0 (they end an open run there).
  void add(std::uint64_t m, int base, int bits) {
    int pos = 0;
    while (pos < bits) {
      if (!in_run_) {
        const std::uint64_t s = m >> pos;
        if (s == 0) return;
        pos += std::countr_zero(s);
        start_ = base + pos;
        in_run_ = true;
      } else {
        const std::uint64_t z = ~m >> pos;
        if (z == 0) return;
        pos += std::countr_zero(z);
        emit(base + pos - 1);
      }
    }
  }
  void finish(int last) {
    if (in_run_) emit(last);
  }

 private:
  void emit(int last) {
    out_.push_back(Run{start_ + x_offset_, last + x_offset_, y_});
    in_run_ = false;
  }
  std::vector<Run>& out_;
  int x_offset_;
  int y_;
  int start_{0};
  bool in_run_{false};
};

// `readable`: bytes that may be read from p on (to the end of the image row), >= width.
void scan_row(const std::uint8_t* p, int width, int readable, const BlockTest& test, RowRuns& row) {
  int i = 0;
  for (; i + kBlock <= width; i += kBlock) {
    if (row.in_run() ? test.all(p + i) : !test.any(p + i)) continue;
    row.add(test.mask(p + i), i, kBlock);
  }
  const int rest = width - i;
  if (rest > 0) {
    const std::uint64_t keep = (1ull << rest) - 1;  // rest < 64
    if (readable - i >= kBlock) {                   // a narrow window: read the block in place
      row.add(test.mask(p + i) & keep, i, rest);
    } else {
      alignas(16) std::uint8_t tail[kBlock] = {};
      std::memcpy(tail, p + i, static_cast<std::size_t>(rest));
      row.add(test.mask(tail) & keep, i, rest);
    }
  }
  row.finish(width - 1);
}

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
    RowRuns row(runs_, area.x, y);
    scan_row(image.ptr<std::uint8_t>(y) + area.x, area.width, image.cols - area.x, test, row);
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
