// The row scan with AVX2 (compiled with -mavx2, called only when the CPU has it). Nothing
// else lives here: see run_scan.hpp about inline code and instruction sets.
#include <immintrin.h>

#include "run_scan.hpp"

namespace vg::detect::detail {
namespace {

class Avx2Test {
 public:
  explicit Avx2Test(std::uint8_t level)
      : level_(_mm256_set1_epi8(static_cast<char>(level))),
        below_(_mm256_set1_epi8(static_cast<char>(level - 1))) {}
  static __m256i load(const std::uint8_t* p, int i) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 32 * i));
  }
  // Some byte of v is >= level  <=>  v - (level - 1) (saturated) is not all zero.
  [[nodiscard]] bool bright_in(__m256i v) const {
    const __m256i over = _mm256_subs_epu8(v, below_);
    return _mm256_testz_si256(over, over) == 0;
  }
  [[nodiscard]] bool any(const std::uint8_t* p) const {
    return bright_in(_mm256_max_epu8(load(p, 0), load(p, 1)));
  }
  [[nodiscard]] bool any2(const std::uint8_t* p) const {
    return bright_in(_mm256_max_epu8(_mm256_max_epu8(load(p, 0), load(p, 1)),
                                     _mm256_max_epu8(load(p, 2), load(p, 3))));
  }
  [[nodiscard]] std::uint32_t ge32(__m256i v) const {
    return static_cast<std::uint32_t>(
        _mm256_movemask_epi8(_mm256_cmpeq_epi8(_mm256_max_epu8(v, level_), v)));
  }
  [[nodiscard]] bool all(const std::uint8_t* p) const {
    return ge32(_mm256_min_epu8(load(p, 0), load(p, 1))) == 0xFFFFFFFFu;
  }
  [[nodiscard]] std::uint64_t mask(const std::uint8_t* p) const {
    return static_cast<std::uint64_t>(ge32(load(p, 0))) |
           static_cast<std::uint64_t>(ge32(load(p, 1))) << 32;
  }
  [[nodiscard]] std::uint64_t mask_narrow(const std::uint8_t* p, std::uint64_t keep) const {
    return mask(p) & keep;
  }

 private:
  __m256i level_;
  __m256i below_;
};

}  // namespace

int scan_rows_avx2(const ScanJob& job, int row, Run* out, int& count, int capacity,
                   int* row_begin) {
  return scan_rows(job, row, out, count, capacity, row_begin, Avx2Test(job.level));
}

}  // namespace vg::detect::detail
