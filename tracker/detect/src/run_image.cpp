#include "vg/detect/run_image.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#if defined(VG_DETECT_X86)
#include <emmintrin.h>
#endif

#include "run_scan.hpp"

namespace vg::detect {
namespace detail {
namespace {

// Bright-pixel masks of 64 pixels, one byte at a time: the reference and the fallback.
class PortableTest {
 public:
  explicit PortableTest(std::uint8_t level) : level_(level) {}
  [[nodiscard]] std::uint64_t mask(const std::uint8_t* p) const {
    std::uint64_t m = 0;
    for (int i = 0; i < kBlock; ++i) m |= static_cast<std::uint64_t>(p[i] >= level_) << i;
    return m;
  }
  [[nodiscard]] std::uint64_t mask_narrow(const std::uint8_t* p, std::uint64_t keep) const {
    return mask(p) & keep;
  }
  [[nodiscard]] bool any(const std::uint8_t* p) const {
    std::uint8_t hi = 0;
    for (int i = 0; i < kBlock; ++i) hi = std::max(hi, p[i]);
    return hi >= level_;
  }
  [[nodiscard]] bool any2(const std::uint8_t* p) const { return any(p) || any(p + kBlock); }
  [[nodiscard]] bool all(const std::uint8_t* p) const { return ~mask(p) == 0; }

 private:
  std::uint8_t level_;
};

#if defined(VG_DETECT_X86)
// SSE2 (every x86-64): p >= level  <=>  max(p, level) == p  (unsigned bytes).
class Sse2Test {
 public:
  explicit Sse2Test(std::uint8_t level) : level_(_mm_set1_epi8(static_cast<char>(level))) {}
  [[nodiscard]] std::uint32_t ge16(__m128i v) const {
    return static_cast<std::uint32_t>(
        _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(v, level_), v)));
  }
  static __m128i load(const std::uint8_t* p, int i) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
  }
  static __m128i max4(const std::uint8_t* p) {
    return _mm_max_epu8(_mm_max_epu8(load(p, 0), load(p, 1)), _mm_max_epu8(load(p, 2), load(p, 3)));
  }
  [[nodiscard]] bool any(const std::uint8_t* p) const { return ge16(max4(p)) != 0; }
  [[nodiscard]] bool any2(const std::uint8_t* p) const {
    return ge16(_mm_max_epu8(max4(p), max4(p + 64))) != 0;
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
  [[nodiscard]] std::uint64_t mask_narrow(const std::uint8_t* p, std::uint64_t keep) const {
    return mask(p) & keep;
  }

 private:
  __m128i level_;
};
#endif

}  // namespace

int scan_rows_portable(const ScanJob& job, int row, Run* out, int& count, int capacity,
                       int* row_begin) {
  return scan_rows(job, row, out, count, capacity, row_begin, PortableTest(job.level));
}

#if defined(VG_DETECT_X86)
int scan_rows_sse2(const ScanJob& job, int row, Run* out, int& count, int capacity,
                   int* row_begin) {
  return scan_rows(job, row, out, count, capacity, row_begin, Sse2Test(job.level));
}
#endif

namespace {

ScanFn scan_of(ScanIsa isa) {
  switch (isa) {
#if defined(VG_DETECT_X86)
    case ScanIsa::sse2:
      return scan_rows_sse2;
    case ScanIsa::avx2:
      return scan_rows_avx2;
    case ScanIsa::avx512:
      return scan_rows_avx512;
#endif
    default:
      return scan_rows_portable;
  }
}

}  // namespace
}  // namespace detail

bool RunImage::supported(ScanIsa isa) {
  switch (isa) {
    case ScanIsa::best:
    case ScanIsa::portable:
      return true;
#if defined(VG_DETECT_X86)
    case ScanIsa::sse2:
      return true;
    case ScanIsa::avx2:
      return __builtin_cpu_supports("avx2") != 0;
    case ScanIsa::avx512:
      return __builtin_cpu_supports("avx512bw") != 0;
#endif
    default:
      return false;
  }
}

ScanIsa RunImage::best_isa() {
  for (const ScanIsa isa : {ScanIsa::avx512, ScanIsa::avx2, ScanIsa::sse2}) {
    if (supported(isa)) return isa;
  }
  return ScanIsa::portable;
}

std::string_view RunImage::name(ScanIsa isa) {
  switch (isa) {
    case ScanIsa::best:
      return "best";
    case ScanIsa::portable:
      return "portable";
    case ScanIsa::sse2:
      return "sse2";
    case ScanIsa::avx2:
      return "avx2";
    case ScanIsa::avx512:
      return "avx512bw";
  }
  return "?";
}

namespace {

ScanIsa isa_from_environment() {
  const char* v = std::getenv("VG_DETECT_ISA");
  if (v == nullptr) return RunImage::best_isa();
  std::string why;
  const ScanIsa isa = RunImage::isa_from_setting(v, &why);
  if (!why.empty()) std::fprintf(stderr, "vg_detect: %s\n", why.c_str());
  return isa;
}

std::atomic<ScanIsa>& default_isa_slot() {
  static std::atomic<ScanIsa> isa{isa_from_environment()};
  return isa;
}

}  // namespace

ScanIsa RunImage::isa_from_setting(std::string_view value, std::string* why) {
  const std::string best(name(best_isa()));
  for (const ScanIsa isa : {ScanIsa::portable, ScanIsa::sse2, ScanIsa::avx2, ScanIsa::avx512}) {
    if (name(isa) != value) continue;
    if (supported(isa)) {
      if (why != nullptr) why->clear();
      return isa;
    }
    if (why != nullptr) {
      *why = "VG_DETECT_ISA=" + std::string(value) +
             ": not supported by this CPU or build; using " + best;
    }
    return best_isa();
  }
  if (why != nullptr) {
    *why = "VG_DETECT_ISA=" + std::string(value) +
           ": unknown (portable, sse2, avx2 or avx512bw); using " + best;
  }
  return best_isa();
}

bool RunImage::set_default_isa(ScanIsa isa) {
  if (!supported(isa)) return false;
  default_isa_slot().store(isa == ScanIsa::best ? best_isa() : isa);
  return true;
}

ScanIsa RunImage::default_isa() { return default_isa_slot().load(); }

bool RunImage::set_isa(ScanIsa isa) {
  if (!supported(isa)) return false;
  isa_ = isa == ScanIsa::best ? best_isa() : isa;
  return true;
}

void RunImage::encode(const cv::Mat& image, const cv::Rect& area, int threshold) {
  count_ = 0;
  y0_ = area.y;
  rows_ = area.height;
  row_begin_.resize(static_cast<std::size_t>(rows_) + 1);
  const auto max_row_runs = static_cast<std::size_t>(area.width + 1) / 2;
  if (runs_.size() < 2 * max_row_runs) runs_.resize(2 * max_row_runs);
  if (threshold >= 255 || threshold < 0) {  // nothing is above 255; everything is above -1
    if (threshold < 0 && runs_.size() < static_cast<std::size_t>(rows_)) {
      runs_.resize(static_cast<std::size_t>(rows_));  // one run per row
    }
    for (int r = 0; r < rows_; ++r) {
      row_begin_[static_cast<std::size_t>(r)] = static_cast<int>(count_);
      if (threshold < 0) runs_[count_++] = Run{area.x, area.x + area.width - 1, area.y + r};
    }
    row_begin_[static_cast<std::size_t>(rows_)] = static_cast<int>(count_);
    return;
  }
  const detail::ScanJob job{image.ptr<std::uint8_t>(area.y) + area.x,
                            image.step[0],
                            area.width,
                            image.cols - area.x,
                            area.height,
                            area.x,
                            area.y,
                            static_cast<std::uint8_t>(threshold + 1)};
  const detail::ScanFn scan = detail::scan_of(isa_);
  int count = 0;
  for (int r = 0; r < rows_;) {
    r = scan(job, r, runs_.data(), count, static_cast<int>(runs_.size()), row_begin_.data());
    // The buffer may be full: grow it (kept for the next frames) and go on.
    if (r < rows_)
      runs_.resize(std::max(2 * runs_.size(), static_cast<std::size_t>(count) + max_row_runs));
  }
  count_ = static_cast<std::size_t>(count);
  row_begin_[static_cast<std::size_t>(rows_)] = count;
}

int RunImage::find(int y, int x) const noexcept { return find_overlap(y, x, x); }

int RunImage::find_overlap(int y, int x0, int x1) const noexcept {
  if (y < y0_ || y >= y0_ + rows_) return -1;
  const Run* it = runs_.data() + row_begin(y);
  std::size_t n = static_cast<std::size_t>(row_begin(y + 1) - row_begin(y));
  if (n == 0) return -1;
  // The first run that ends at or after x0 (a lower bound without branches: the answer stays
  // in [it, it + n]); it overlaps when it also starts at or before x1.
  while (n > 1) {
    const std::size_t half = n / 2;
    it = it[half - 1].x1 < x0 ? it + half : it;
    n -= half;
  }
  if (it->x1 < x0) ++it;
  if (it == runs_.data() + row_begin(y + 1) || it->x0 > x1) return -1;
  return static_cast<int>(it - runs_.data());
}

}  // namespace vg::detect
