#pragma once
// Connected components from a bit plane of the bright pixels, flooded 64 columns at a time
// (internal header, no other dependency: the AVX-512 file includes only this; see
// run_scan.hpp). The fast path of both detectors for frames of small targets (LEDs, laser
// spots): one pass writes the bright pixels of each row as 64-bit words (dark blocks cost a
// test and no write), then every component is flooded from its first pixel in raster order
// on the words of a 64-column lane around it, its sums taken from the words and cleared from
// the plane. What it cannot settle in a lane (a component reaching a lane edge or taller than
// kMaxRows, a flood that does not settle in a few passes, more components than there is room
// for) makes it give up on the whole frame, and the detector labels the runs instead
// (components.hpp): the same components with the same sums, in the same order.
#include <cstddef>
#include <cstdint>

namespace vg::detect::detail {

// One component: what Component (components.hpp) holds, plus its Red-Blue middle junction.
struct PlaneComponent {
  std::int64_t sum_x2;  // sum over pixels of 2x
  std::int64_t sum_y;
  int area;
  int x0, y0, x1, y1;  // box, inclusive, full-image coordinates
  int junction_x2;     // twice the middle-row junction, or -1 (only when asked for)
  int junction_y2;
  std::uint8_t peak;
};

struct PlaneJob {
  const std::uint8_t* first;  // pixel (x_offset, y0)
  std::size_t stride;
  int width, height;  // of the searched area
  int readable;       // bytes that may be read from the start of each row (to the image row end)
  int x_offset, y0;
  std::uint8_t level;  // a pixel is bright when >= level (1..255)
  int grow;            // 0: 4-connectivity, 1: 8-connectivity
  bool junctions;      // also find each component's Red-Blue middle junction
  // The plane: `strips` strips of height + kPlaneSpareRows words, strip k holding columns
  // [64k, 64k + 64) of each row in turn ((width + 63) / 64 strips, then one more for lanes
  // that straddle the last one). All zero on entry; all zero again when the call returns,
  // whatever it returns.
  std::uint64_t* bits;
  int strips;
  int* rows;  // room for `height` row indices
  PlaneComponent* out;
  int capacity;
};

constexpr int kMaxRows = 64;         // rows of one lane flood
constexpr int kPlaneSpareRows = 16;  // zero words after each strip's rows

// The number of components written to job.out (raster order of their first pixel), or
// kNeedsRuns when the frame needs the run labelling, or kNoRoom when there are more than
// job.capacity components. AVX-512 F, BW, CD, VPOPCNTDQ and BMI2: call only when the CPU
// has them.
constexpr int kNeedsRuns = -1;
constexpr int kNoRoom = -2;
int label_bit_plane_avx512(const PlaneJob& job);

}  // namespace vg::detect::detail
