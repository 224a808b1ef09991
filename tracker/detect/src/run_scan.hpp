#pragma once
// Row scanning of the run encoder (internal header). The scan is written once, generic over
// the block test, and compiled once per instruction set: each ISA's source file includes
// this header and instantiates scan_rows with its own Test. Everything here has internal
// linkage (anonymous namespace), so no copy compiled for AVX2 can be picked by the linker
// for the SSE2 path: the AVX2/AVX-512 files use no other inline code.
#include <cstddef>
#include <cstdint>

#include "vg/detect/run.hpp"

namespace vg::detect::detail {

// One encode call: `rows` rows of `width` pixels from `first` (pixel (x_offset, y0)).
struct ScanJob {
  const std::uint8_t* first;
  std::size_t stride;
  int width;
  int readable;  // bytes that may be read from the start of each row (to the image row end)
  int rows;
  int x_offset;
  int y0;
  std::uint8_t level;  // a pixel is bright when >= level (1..255)
};

// Scans rows [row, job.rows) into out[count, capacity) and sets row_begin[r] for each. Stops
// before a row whose runs might not fit ((width + 1) / 2 of them); returns the next row.
using ScanFn = int (*)(const ScanJob& job, int row, Run* out, int& count, int capacity,
                       int* row_begin);

int scan_rows_portable(const ScanJob& job, int row, Run* out, int& count, int capacity,
                       int* row_begin);
#if defined(VG_DETECT_X86)
int scan_rows_sse2(const ScanJob& job, int row, Run* out, int& count, int capacity, int* row_begin);
int scan_rows_avx2(const ScanJob& job, int row, Run* out, int& count, int capacity, int* row_begin);
int scan_rows_avx512(const ScanJob& job, int row, Run* out, int& count, int capacity,
                     int* row_begin);
#endif

namespace {

constexpr int kBlock = 64;  // pixels per mask

// Turns the bright masks of consecutive 64-pixel blocks of one row into runs: the set bits
// of m ^ (m << 1 | carry) are where runs start and (one past where they) end, alternately.
struct RowRuns {
  Run* out;
  int count;
  int x_offset;
  int y;
  int start{0};
  bool in_run{false};

  // Bits at and above `bits` must be 0 (they end an open run there).
  inline void add(std::uint64_t m, int base) {
    std::uint64_t edges = m ^ ((m << 1) | (in_run ? 1u : 0u));
    while (edges != 0) {
      const int pos = __builtin_ctzll(edges);
      edges &= edges - 1;
      if (!in_run) {
        start = base + pos;
      } else {
        out[count++] = Run{start + x_offset, base + pos - 1 + x_offset, y};
      }
      in_run = !in_run;
    }
  }
  inline void finish(int last) {
    if (in_run) out[count++] = Run{start + x_offset, last + x_offset, y};
    in_run = false;
  }
};

// A Test has any2(p) (some of p[0, 128) is bright), any(p) (of p[0, 64)), all(p) (all of
// p[0, 64)), mask(p) (bit i set when p[i] is bright) and mask_narrow(p, keep) (the same for
// the pixels of `keep`, a mask of the first pixels; may read only those).
template <class Test>
inline int scan_row(const std::uint8_t* p, int width, int readable, const Test& test,
                    RowRuns& row) {
  int i = 0;
  while (i + kBlock <= width) {
    if (!row.in_run) {
      // Dark stretches go two blocks per test: most of a frame of LEDs is dark.
      while (i + 2 * kBlock <= width && !test.any2(p + i)) i += 2 * kBlock;
      if (i + kBlock > width) break;
      if (!test.any(p + i)) {
        i += kBlock;
        continue;
      }
    } else if (test.all(p + i)) {
      i += kBlock;
      continue;
    }
    row.add(test.mask(p + i), i);
    i += kBlock;
  }
  const int rest = width - i;
  if (rest > 0) {
    const std::uint64_t keep = (std::uint64_t{1} << rest) - 1;  // rest < 64
    if (readable - i >= kBlock) {  // a narrow window: read the block in place
      row.add(test.mask(p + i) & keep, i);
    } else {
      alignas(64) std::uint8_t tail[kBlock] = {};
      for (int k = 0; k < rest; ++k) tail[k] = p[i + k];
      row.add(test.mask(tail) & keep, i);
    }
  }
  row.finish(width - 1);
  return row.count;
}

template <class Test>
inline int scan_rows(const ScanJob& job, int r, Run* out, int& count, int capacity, int* row_begin,
                     const Test& test) {
  const int max_row_runs = (job.width + 1) / 2;
  if (job.width <= kBlock && job.readable >= kBlock) {
    // A narrow window (ROI tracking): one mask per row, read in place; dark rows cost a test.
    const std::uint64_t keep =
        job.width == kBlock ? ~std::uint64_t{0} : (std::uint64_t{1} << job.width) - 1;
    for (; r < job.rows; ++r) {
      if (capacity - count < max_row_runs) break;
      row_begin[r] = count;
      const std::uint64_t m =
          test.mask_narrow(job.first + static_cast<std::size_t>(r) * job.stride, keep);
      if (m == 0) continue;
      RowRuns row{out, count, job.x_offset, job.y0 + r};
      row.add(m, 0);
      row.finish(job.width - 1);
      count = row.count;
    }
    return r;
  }
  for (; r < job.rows; ++r) {
    if (capacity - count < max_row_runs) break;
    row_begin[r] = count;
    RowRuns row{out, count, job.x_offset, job.y0 + r};
    count = scan_row(job.first + static_cast<std::size_t>(r) * job.stride, job.width, job.readable,
                     test, row);
  }
  return r;
}

}  // namespace
}  // namespace vg::detect::detail
