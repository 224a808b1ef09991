#pragma once
// The raw sums of the weighted refinement over one window (internal header, no other
// dependency: the AVX-512 file includes only this; see run_scan.hpp).
#include <cstddef>
#include <cstdint>

namespace vg::detect::detail {

// Raw sums over the window: the weights v - b enter afterwards, since
// sum (v - b) = sum v - n b, sum (v - b) x = sum v x - b sum x (and likewise for y).
struct WindowSums {
  std::int64_t margin_n{0};  // pixels outside the box at or below the threshold
  std::int64_t margin_v{0};
  std::int64_t n{0};  // every pixel that carries a weight: the box, and the dim margin pixels
  std::int64_t sum_v{0};
  std::int64_t sum_vx{0};
  std::int64_t sum_x{0};
  std::int64_t sum_vy{0};
  std::int64_t sum_ny{0};
};

// A window of at most 16 columns with 16 readable bytes on every row and 0 <= threshold <= 254.
struct WindowJob {
  const std::uint8_t* first;  // pixel (x, y)
  std::size_t stride;
  int x, y, width, height;
  int box_x0, box_x1;  // the box's columns, [box_x0, box_x1) relative to x
  int box_y0, box_y1;  // the box's rows, [box_y0, box_y1) in image rows
  int threshold;
};

// Four rows per 512-bit register (compiled with AVX-512BW; call only when the CPU has it).
// Writes into `out` (a returned copy would be read back in 16-byte pieces of 8-byte stores,
// which store forwarding cannot serve).
void window_sums_avx512(const WindowJob& job, WindowSums& out);

}  // namespace vg::detect::detail
