// The row scan with AVX-512BW (compiled with -mavx512bw, called only when the CPU has it):
// one compare gives the 64-bit mask of a block. See run_scan.hpp about inline code.
#include <immintrin.h>

#include "run_scan.hpp"

namespace vg::detect::detail {
namespace {

class Avx512Test {
 public:
  explicit Avx512Test(std::uint8_t level) : level_(_mm512_set1_epi8(static_cast<char>(level))) {}
  static __m512i load(const std::uint8_t* p, int i) {
    return _mm512_loadu_si512(static_cast<const void*>(p + 64 * i));
  }
  [[nodiscard]] std::uint64_t ge(__m512i v) const { return _mm512_cmpge_epu8_mask(v, level_); }
  [[nodiscard]] bool any(const std::uint8_t* p) const { return ge(load(p, 0)) != 0; }
  [[nodiscard]] bool any2(const std::uint8_t* p) const {
    return ge(_mm512_max_epu8(load(p, 0), load(p, 1))) != 0;
  }
  [[nodiscard]] bool all(const std::uint8_t* p) const { return ~ge(load(p, 0)) == 0; }
  [[nodiscard]] std::uint64_t mask(const std::uint8_t* p) const { return ge(load(p, 0)); }
  // A plain load: a masked one (only the window's pixels, fewer cache lines) is no faster on
  // the fresh frames of ROI tracking, and slower when other work shares the cache.
  [[nodiscard]] std::uint64_t mask_narrow(const std::uint8_t* p, std::uint64_t keep) const {
    return ge(load(p, 0)) & keep;
  }

 private:
  __m512i level_;
};

}  // namespace

int scan_rows_avx512(const ScanJob& job, int row, Run* out, int& count, int capacity,
                     int* row_begin) {
  return scan_rows(job, row, out, count, capacity, row_begin, Avx512Test(job.level));
}

}  // namespace vg::detect::detail
