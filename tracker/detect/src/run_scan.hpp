#pragma once
// Row scanning of the run encoder (internal header), generic over the block test so that a
// wider instruction set can be added as another Test. (An AVX2 Test was measured: no gain on
// a 640x480 frame, the scan is bound by the L2 cache bandwidth, so only SSE2 is built.)
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "vg/detect/run_image.hpp"

namespace vg::detect::detail {

constexpr int kBlock = 64;  // pixels tested per early-out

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
// Scans p[0, width) of one row (`readable` bytes may be read from p, >= width). A Test has
// any(p) (some of p[0, 64) is bright), any2(p) (some of p[0, 128)), all(p) and mask(p)
// (bit i set when p[i] is bright).
template <class Test>
void scan_row(const std::uint8_t* p, int width, int readable, const Test& test, RowRuns& row) {
  int i = 0;
  while (i + kBlock <= width) {
    if (!row.in_run()) {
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
    row.add(test.mask(p + i), i, kBlock);
    i += kBlock;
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

}  // namespace vg::detect::detail
