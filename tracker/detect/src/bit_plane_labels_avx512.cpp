// The bit-plane labelling (bit_plane_labels.hpp) with AVX-512 (BW for the plane and the
// peaks, F/CD/VPOPCNTDQ for eight rows of a lane at once) and BMI2 for the run selection.
// Nothing else lives here (see run_scan.hpp about inline code): no standard-library
// templates, only this file's own functions.
#include <immintrin.h>

#include "bit_plane_labels.hpp"

#if defined(__GNUC__) && !defined(__clang__)
// GCC 12 warns inside its own AVX-512 headers (see refine_avx512.cpp).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace vg::detect::detail {
namespace {

constexpr int kSpareRows = kPlaneSpareRows;
constexpr int kMaxPasses = 8;  // up-and-down passes of one flood before giving up

inline int lowest(std::uint64_t m) { return __builtin_ctzll(m); }
inline int highest(std::uint64_t m) { return 63 - __builtin_clzll(m); }
inline int count(std::uint64_t m) { return __builtin_popcountll(m); }

// The runs (maximal stretches of set bits) of `b` that hold a bit of `seeds`. Each run's
// upper part comes from adding its lowest seed (the carry clears the run from there up);
// the runs so reached are then selected whole from their starts: the i-th top bit of b
// belongs to the same run as its i-th start bit (pext / pdep).
inline std::uint64_t fill(std::uint64_t seeds, std::uint64_t b) {
  const std::uint64_t x = seeds & b;
  if (x == 0) return 0;
  const std::uint64_t up = (b & ~(b + x)) | x;
  const std::uint64_t tops = b & ~(b >> 1);
  const std::uint64_t starts = b & ~(b << 1);
  const std::uint64_t first = _pdep_u64(_pext_u64(up, tops), starts);
  return (b & ~(b + first)) | first;
}

template <int Grow>
inline std::uint64_t reach(std::uint64_t m) {
  if constexpr (Grow == 1) {
    return m | (m << 1) | (m >> 1);
  } else {
    return m;
  }
}

template <int Grow>
inline __m512i reach8(__m512i m) {
  if constexpr (Grow == 1) {
    return _mm512_or_si512(m, _mm512_or_si512(_mm512_slli_epi64(m, 1), _mm512_srli_epi64(m, 1)));
  } else {
    return m;
  }
}

// Twice the sum of the positions of the set bits.
inline std::int64_t twice_bit_positions(std::uint64_t m) {
  const int lo = lowest(m);
  const int hi = highest(m);
  const int n = count(m);
  if (hi - lo + 1 == n) return static_cast<std::int64_t>(n) * (lo + hi);  // one run
  std::int64_t s = 0;
  s += count(m & 0xAAAAAAAAAAAAAAAAull);
  s += 2 * count(m & 0xCCCCCCCCCCCCCCCCull);
  s += 4 * count(m & 0xF0F0F0F0F0F0F0F0ull);
  s += 8 * count(m & 0xFF00FF00FF00FF00ull);
  s += 16 * count(m & 0xFFFF0000FFFF0000ull);
  s += 32 * count(m & 0xFFFFFFFF00000000ull);
  return 2 * s;
}

inline std::uint8_t max_byte(__m512i v) {
  const __m256i a = _mm256_max_epu8(_mm512_castsi512_si256(v), _mm512_extracti64x4_epi64(v, 1));
  __m128i b = _mm_max_epu8(_mm256_castsi256_si128(a), _mm256_extracti128_si256(a, 1));
  b = _mm_max_epu8(b, _mm_srli_si128(b, 8));
  b = _mm_max_epu8(b, _mm_srli_si128(b, 4));
  b = _mm_max_epu8(b, _mm_srli_si128(b, 2));
  b = _mm_max_epu8(b, _mm_srli_si128(b, 1));
  return static_cast<std::uint8_t>(_mm_cvtsi128_si32(b) & 0xFF);
}

// The plane is stored in strips: strip k holds the words of columns [64k, 64k + 64) of every
// row one after the other, so that eight rows of a lane are one vector load.
class Plane {
 public:
  explicit Plane(const PlaneJob& j)
      : first_(j.first),
        stride_(j.stride),
        width_(j.width),
        height_(j.height),
        readable_(j.readable),
        x_offset_(j.x_offset),
        y0_(j.y0),
        strip_(j.height + kSpareRows),
        blocks_(j.strips - 1),
        bits_(j.bits),
        rows_(j.rows),
        level_(_mm512_set1_epi8(static_cast<char>(j.level))) {}

  // Writes the bright words of every row (the plane is zero, so dark words need no write)
  // and the list of rows with a bright pixel; returns how many.
  int scan() {
    if (stride_ == static_cast<std::size_t>(width_) && width_ % 64 == 0) return scan_flat();
    const int full = width_ / 64;
    const int tail = width_ % 64;
    const __mmask64 keep = tail == 0 ? 0 : (__mmask64{1} << tail) - 1;
    int n = 0;
    for (int r = 0; r < height_; ++r) {
      const std::uint8_t* p = first_ + static_cast<std::size_t>(r) * stride_;
      std::uint64_t any = 0;
      scan_blocks(p, full, [&](int k, std::uint64_t m) {
        *word(k, r) = m;
        any |= m;
      });
      if (tail != 0) {
        const std::uint64_t m =
            _mm512_mask_cmpge_epu8_mask(keep, _mm512_maskz_loadu_epi8(keep, p + 64 * full), level_);
        *word(full, r) = m;
        any |= m;
      }
      if (any != 0) rows_[n++] = r;
    }
    return n;
  }

  // The same for rows of whole blocks one after the other in memory (the usual frame): one
  // stream of blocks with no per-row work for dark rows. A block's row follows from counting
  // whole rows up to it (cheap: only bright blocks ask).
  int scan_flat() {
    const int per_row = width_ / 64;
    int n = 0;
    int row = 0;
    int row_end = per_row;  // first block after `row`
    scan_blocks(first_, per_row * height_, [&](int b, std::uint64_t m) {
      while (b >= row_end) {
        ++row;
        row_end += per_row;
      }
      *word(b - (row_end - per_row), row) = m;
      if (n == 0 || rows_[n - 1] != row) rows_[n++] = row;
    });
    return n;
  }

  // Calls put(i, mask) for each block i of the `count` 64-pixel blocks from p with a bright
  // pixel, in order. Four blocks per dark test (two and one at the end): fewer per test cost
  // more on a dark frame, more per test cost more on frames of many targets. Bright blocks are
  // the rare case, laid out of line.
  template <class Put>
  [[gnu::always_inline]] void scan_blocks(const std::uint8_t* p, int count, Put&& put) const {
    const auto load = [p](int i) {
      return _mm512_loadu_si512(static_cast<const void*>(p + 64 * static_cast<std::size_t>(i)));
    };
    const auto bright = [this](__m512i v) { return _mm512_cmpge_epu8_mask(v, level_); };
    const auto put_bright = [&](int i, __m512i v) {
      const std::uint64_t m = bright(v);
      if (m != 0) put(i, m);
    };
    int i = 0;
    for (; i + 4 <= count; i += 4) {
      const __m512i a = load(i), b = load(i + 1), c = load(i + 2), d = load(i + 3);
      if (bright(_mm512_max_epu8(_mm512_max_epu8(a, b), _mm512_max_epu8(c, d))) == 0) [[likely]] {
        continue;
      }
      put_bright(i, a);
      put_bright(i + 1, b);
      put_bright(i + 2, c);
      put_bright(i + 3, d);
    }
    for (; i < count; ++i) put_bright(i, load(i));
  }

  // Zeroes the words of the listed rows (giving up on the frame).
  void clear(int listed) {
    for (int i = 0; i < listed; ++i) {
      for (int k = 0; k < blocks_; ++k) *word(k, rows_[i]) = 0;
    }
  }

  [[nodiscard]] std::uint64_t* word(int k, int r) const {
    return bits_ + static_cast<std::size_t>(k) * static_cast<std::size_t>(strip_) +
           static_cast<std::size_t>(r);
  }
  [[nodiscard]] int blocks() const { return blocks_; }

  // Floods the component whose first pixel (raster order) is column c of row r into `out`
  // and clears it from the plane; false (plane unchanged) when a lane cannot hold it.
  template <int Grow>
  [[gnu::always_inline]] bool flood(int r, int c, PlaneComponent& out, bool junction) {
    int lane_x = c - 31;
    const int last_lane_x = 64 * blocks_ - 64;
    if (lane_x > last_lane_x) lane_x = last_lane_x;
    if (lane_x < 0) lane_x = 0;
    const Lane lane(*this, lane_x);
    alignas(64) std::uint64_t mine[kMaxRows];  // kMaxRows >= 16
    Column column;
    if (column_of_runs<Grow>(r, lane, mine, column)) {
      return take(r, column.n, mine, &column, lane, out, junction);
    }
    std::uint64_t bright[kMaxRows];
    const int n = settle<Grow>(r, c - lane_x, lane, bright, mine);
    return n > 0 && take(r, n, mine, nullptr, lane, out, junction);
  }

 private:
  // The 64 columns from lane_x: row words shifted out of two strips.
  class Lane {
   public:
    Lane(const Plane& plane, int lane_x)
        : x(lane_x),
          lo_(plane.word(lane_x >> 6, 0)),
          hi_(plane.word((lane_x >> 6) + 1, 0)),
          s_(lane_x & 63) {}
    // Shifts written as two so that s == 0 needs no branch (x >> 64 is undefined).
    [[nodiscard]] std::uint64_t row(int r) const {
      return (lo_[r] >> s_) | ((hi_[r] << 1) << (63 - s_));
    }
    [[nodiscard]] __m512i rows8(int r) const {
      const __m512i lo = _mm512_loadu_si512(static_cast<const void*>(lo_ + r));
      const __m512i hi = _mm512_loadu_si512(static_cast<const void*>(hi_ + r));
      return _mm512_or_si512(
          _mm512_srl_epi64(lo, _mm_cvtsi32_si128(s_)),
          _mm512_sll_epi64(_mm512_slli_epi64(hi, 1), _mm_cvtsi32_si128(63 - s_)));
    }
    // Clears the bits of `m` from rows r.. r + 7.
    void clear8(int r, __m512i m) const {
      const __m512i lo = _mm512_loadu_si512(static_cast<const void*>(lo_ + r));
      const __m512i hi = _mm512_loadu_si512(static_cast<const void*>(hi_ + r));
      _mm512_storeu_si512(static_cast<void*>(lo_ + r),
                          _mm512_andnot_si512(_mm512_sll_epi64(m, _mm_cvtsi32_si128(s_)), lo));
      _mm512_storeu_si512(
          static_cast<void*>(hi_ + r),
          _mm512_andnot_si512(_mm512_srl_epi64(_mm512_srli_epi64(m, 1), _mm_cvtsi32_si128(63 - s_)),
                              hi));
    }
    void clear(int r, std::uint64_t m) const {
      lo_[r] &= ~(m << s_);
      hi_[r] &= ~((m >> 1) >> (63 - s_));
    }
    int x;  // the lane's first column (area coordinates)

   private:
    std::uint64_t* lo_;
    std::uint64_t* hi_;
    int s_;
  };

  // The usual target: at most 15 rows, each of them within the lane one run touching the
  // one above, so the component is those rows' bright words as they are. Sixteen rows are
  // tested at once, eight per vector (no flood). Returns the rows so found, written to
  // `mine` and kept in `column`; false when some row holds more than one run or the target
  // is taller: then settle() floods.
  struct Column {
    __m512i b0, b1;  // rows r.. r + 7, r + 8.. r + 15 of the lane
    int n;           // the target's rows
  };
  template <int Grow>
  bool column_of_runs(int r, const Lane& lane, std::uint64_t* mine, Column& column) const {
    const __m512i zero = _mm512_setzero_si512();
    const __m512i b0 = lane.rows8(r);  // rows past the area are zero (spare rows)
    const __m512i b1 = lane.rows8(r + 8);
    // Rows whose set bits are one run: adding the lowest bit carries through all of them.
    const auto one_run8 = [zero](__m512i b) {
      const __m512i lowest_bit = _mm512_and_si512(b, _mm512_sub_epi64(zero, b));
      return static_cast<unsigned>(_mm512_testn_epi64_mask(b, _mm512_add_epi64(b, lowest_bit)));
    };
    const unsigned bright = static_cast<unsigned>(_mm512_test_epi64_mask(b0, b0)) |
                            static_cast<unsigned>(_mm512_test_epi64_mask(b1, b1)) << 8;
    const unsigned one = one_run8(b0) | one_run8(b1) << 8;
    // Row i - 1 in lane i.
    const __m512i above0 = _mm512_alignr_epi64(b0, zero, 7);
    const __m512i above1 = _mm512_alignr_epi64(b1, b0, 7);
    const unsigned touch = static_cast<unsigned>(_mm512_test_epi64_mask(reach8<Grow>(above0), b0)) |
                           static_cast<unsigned>(_mm512_test_epi64_mask(reach8<Grow>(above1), b1))
                               << 8;
    if ((one & 1) == 0) return false;
    // Rows 1..15: the first dark row, or lone run not touching the one above, ends the target
    // (no part of it reaches that row); a row of several runs needs the flood.
    const unsigned several = bright & ~one & 0xFFFEu;
    const unsigned ends = (~bright | (one & ~touch)) & 0xFFFEu;
    const unsigned stop = several | ends;
    if (stop == 0) return false;
    const int n = lowest(stop);
    if (((several >> n) & 1) != 0) return false;
    _mm512_store_si512(static_cast<void*>(mine), b0);
    _mm512_store_si512(static_cast<void*>(mine + 8), b1);
    column = Column{b0, b1, n};
    return true;
  }

  // The flood: the seed's run, the rows below while the component reaches them, then passes
  // up and down until nothing more joins. Returns the rows, or 0 when the lane cannot hold
  // them (taller than kMaxRows, or not settled in kMaxPasses).
  template <int Grow>
  int settle(int r, int seed, const Lane& lane, std::uint64_t* bright, std::uint64_t* mine) const {
    bright[0] = lane.row(r);
    mine[0] = fill(std::uint64_t{1} << seed, bright[0]);
    int n = 1;
    const auto extend = [&]() {  // 1: grew, 0: did not, -1: too tall
      int grew = 0;
      while (r + n < height_) {
        const std::uint64_t b = lane.row(r + n);
        const std::uint64_t m = fill(reach<Grow>(mine[n - 1]), b);
        if (m == 0) break;
        if (n == kMaxRows) return -1;
        bright[n] = b;
        mine[n] = m;
        ++n;
        grew = 1;
      }
      return grew;
    };
    if (extend() < 0) return 0;
    for (int pass = 0;; ++pass) {
      // Nothing to gain going up when no row's other bright pixels touch the row below's
      // part (tested on all rows at once, without following the chain).
      std::uint64_t more = 0;
      for (int i = 0; i + 1 < n; ++i) more |= reach<Grow>(mine[i + 1]) & bright[i] & ~mine[i];
      if (more == 0) break;
      if (pass == kMaxPasses) return 0;
      for (int i = n - 2; i >= 0; --i) {
        mine[i] = fill(mine[i] | reach<Grow>(mine[i + 1]), bright[i]);
      }
      for (int i = 1; i < n; ++i) mine[i] = fill(mine[i] | reach<Grow>(mine[i - 1]), bright[i]);
      if (extend() < 0) return 0;
    }
    return n;
  }

  // Sums rows r.. r + n - 1 of the component (`mine`, in the lane) into `out` and clears
  // them from the plane; false (nothing cleared) when it reaches a lane edge: a pixel there
  // may have neighbours outside the lane (unless the area ends there). With `column` (a
  // target of one-run rows, column_of_runs) the sums are taken as vectors, else row by row.
  // (Inlined: as a call it cost ~3 ns per target in spills and vzeroupper.)
  [[gnu::always_inline]] bool take(int r, int n, const std::uint64_t* mine, const Column* column,
                                   const Lane& lane, PlaneComponent& out, bool junction) const {
    std::uint64_t all = 0;
    std::int64_t area = 0, sum_x2 = 0, sum_iy = 0;
    int quick_junction = -1;  // red2 of the middle row's junction, when found without walking
    if (column != nullptr) {
      const unsigned rows = (1u << n) - 1;
      const __m512i m0 = _mm512_maskz_mov_epi64(static_cast<__mmask8>(rows), column->b0);
      const __m512i m1 = _mm512_maskz_mov_epi64(static_cast<__mmask8>(rows >> 8), column->b1);
      all = static_cast<std::uint64_t>(_mm512_reduce_or_epi64(_mm512_or_si512(m0, m1)));
      if (at_lane_edge(all, lane.x)) return false;
      // Each row is one run: twice its positions' sum is pixels x (first + last column); a
      // row of 0 adds nothing. The three sums share one reduction: pixels in bits 0-19,
      // pixels x row in bits 20-39, twice the positions in bits 40-63 (at most 960, 14,400
      // and 120,960 for 15 rows of 64 pixels).
      const __m512i one = _mm512_set1_epi64(1);
      const __m512i top = _mm512_set1_epi64(63);
      const auto first = [&](__m512i m) {
        return _mm512_popcnt_epi64(_mm512_andnot_si512(m, _mm512_sub_epi64(m, one)));
      };
      const auto last = [&](__m512i m) { return _mm512_sub_epi64(top, _mm512_lzcnt_epi64(m)); };
      const __m512i lo0 = first(m0), hi0 = last(m0), lo1 = first(m1), hi1 = last(m1);
      const __m512i red0 = _mm512_add_epi64(lo0, hi0);
      const auto sums = [&](__m512i m, __m512i red2, __m512i row) {
        const __m512i p = _mm512_popcnt_epi64(m);
        const __m512i x2 = _mm512_mul_epu32(p, red2);
        const __m512i iy = _mm512_mul_epu32(p, row);
        return _mm512_add_epi64(
            p, _mm512_add_epi64(_mm512_slli_epi64(iy, 20), _mm512_slli_epi64(x2, 40)));
      };
      const __m512i row0 = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
      const auto packed = static_cast<std::uint64_t>(_mm512_reduce_add_epi64(_mm512_add_epi64(
          sums(m0, red0, row0),
          sums(m1, _mm512_add_epi64(lo1, hi1), _mm512_add_epi64(row0, _mm512_set1_epi64(8))))));
      if (junction) {
        // The usual Red-Blue junction without walking: when the centre column of the (first)
        // middle row lies inside every row's run, its vertical run spans the box and is blue
        // on the middle row: middle_junction's first candidate holds. (n <= 15: the middle
        // row is among rows 0..7.)
        const long long red2 = _mm_cvtsi128_si64(
            _mm512_castsi512_si128(_mm512_permutexvar_epi64(_mm512_set1_epi64((n - 1) / 2), red0)));
        const __m512i centre = _mm512_set1_epi64(red2 / 2);
        const auto r0 = static_cast<__mmask8>(rows);
        const auto r1 = static_cast<__mmask8>(rows >> 8);
        const unsigned outside =
            static_cast<unsigned>(_mm512_mask_cmpgt_epi64_mask(r0, lo0, centre) |
                                  _mm512_mask_cmplt_epi64_mask(r0, hi0, centre) |
                                  _mm512_mask_cmpgt_epi64_mask(r1, lo1, centre) |
                                  _mm512_mask_cmplt_epi64_mask(r1, hi1, centre));
        quick_junction = outside == 0 ? static_cast<int>(red2) : -1;
      }
      area = static_cast<std::int64_t>(packed & 0xFFFFF);
      sum_iy = static_cast<std::int64_t>((packed >> 20) & 0xFFFFF);
      sum_x2 = static_cast<std::int64_t>(packed >> 40);
      lane.clear8(r, m0);
      if (n > 8) lane.clear8(r + 8, m1);
    } else {
      for (int i = 0; i < n; ++i) all |= mine[i];
      if (at_lane_edge(all, lane.x)) return false;
      for (int i = 0; i < n; ++i) {
        const std::uint64_t m = mine[i];
        const int pixels = count(m);
        area += pixels;
        sum_x2 += twice_bit_positions(m);
        sum_iy += static_cast<std::int64_t>(pixels) * i;
        lane.clear(r + i, m);
      }
    }
    // Whole 64-byte loads where the image row has them, else loads of the set pixels only.
    const std::uint8_t* row = first_ + static_cast<std::size_t>(r) * stride_ + lane.x;
    __m512i peak = _mm512_setzero_si512();
    if (lane.x + 64 <= readable_) {
      for (int i = 0; i < n; ++i, row += stride_) {
        peak = _mm512_mask_max_epu8(peak, mine[i], peak,
                                    _mm512_loadu_si512(static_cast<const void*>(row)));
      }
    } else {
      for (int i = 0; i < n; ++i, row += stride_) {
        peak = _mm512_max_epu8(peak, _mm512_maskz_loadu_epi8(mine[i], row));
      }
    }
    const int x = x_offset_ + lane.x;  // full-image column of lane bit 0
    const int y = y0_ + r;
    out.area = static_cast<int>(area);
    out.sum_x2 = sum_x2 + 2 * area * x;
    out.sum_y = sum_iy + area * y;
    out.x0 = x + lowest(all);
    out.x1 = x + highest(all);
    out.y0 = y;
    out.y1 = y + n - 1;
    out.peak = max_byte(peak);
    out.junction_x2 = -1;
    out.junction_y2 = -1;
    if (quick_junction >= 0) {
      out.junction_x2 = quick_junction + 2 * x;
      out.junction_y2 = (n - 1) + 2 * y;
    } else if (junction) {
      middle_junction(r, n, mine, lane.x, out);
    }
    return true;
  }

  [[nodiscard]] bool at_lane_edge(std::uint64_t all, int lane_x) const {
    return (lane_x > 0 && (all & 1) != 0) || (lane_x + 64 < width_ && (all >> 63) != 0);
  }

  // The Red-Blue junction on the component's middle row(s), as RedBlueDetector's
  // middle_junction finds it: each run of the component there (left to right) marks its
  // centre column(s) red; the bright vertical run of such a column through that row, inside
  // the box, is blue on the row or not. That vertical run is 4-connected to the row's run, so
  // all of it is the component's own: it is read from the component's words, not the image.
  void middle_junction(int top, int n, const std::uint64_t* mine, int lane_x,
                       PlaneComponent& out) const {
    const int mid2 = 2 * top + n - 1;  // top + bottom
    for (int y = mid2 / 2; y <= (mid2 + 1) / 2; ++y) {
      const int i = y - top;
      std::uint64_t m = mine[i];
      while (m != 0) {
        const int lo = lowest(m);
        const std::uint64_t above = ~(m >> lo);
        const int len = above == 0 ? 64 - lo : lowest(above);
        m = len + lo >= 64 ? 0 : m & ~(((std::uint64_t{1} << len) - 1) << lo);
        const int red2 = 2 * lo + len - 1;  // lane columns
        for (int bit = red2 / 2; bit <= (red2 + 1) / 2; ++bit) {
          int s = i;
          while (s > 0 && ((mine[s - 1] >> bit) & 1) != 0) --s;
          int e = i;
          while (e < n - 1 && ((mine[e + 1] >> bit) & 1) != 0) ++e;
          const int blue2 = s + e;  // rows from the top
          if (i == blue2 / 2 || i == (blue2 + 1) / 2) {
            out.junction_x2 = red2 + 2 * (x_offset_ + lane_x);
            out.junction_y2 = blue2 + 2 * (y0_ + top);
            return;
          }
        }
      }
    }
  }

 private:
  const std::uint8_t* first_;
  std::size_t stride_;
  int width_, height_, readable_;
  int x_offset_, y0_;  // full-image position of the area
  int strip_;          // words per strip
  int blocks_;         // strips holding the area's columns (one more, zero, follows them)
  std::uint64_t* bits_;
  int* rows_;
  __m512i level_;
};

template <int Grow>
int label(const PlaneJob& job) {
  Plane plane(job);
  const int listed = plane.scan();
  const int blocks = plane.blocks();
  const int capacity = job.capacity;
  const bool junctions = job.junctions;
  PlaneComponent* out = job.out;
  int n = 0;
  for (int i = 0; i < listed; ++i) {
    const int r = job.rows[i];
    for (int k = 0; k < blocks; ++k) {
      const std::uint64_t* w = plane.word(k, r);
      while (*w != 0) {
        if (n == capacity) {
          plane.clear(listed);
          return kNoRoom;
        }
        if (!plane.template flood<Grow>(r, 64 * k + lowest(*w), out[n], junctions)) {
          plane.clear(listed);
          return kNeedsRuns;
        }
        ++n;
      }
    }
  }
  return n;
}

}  // namespace

int label_bit_plane_avx512(const PlaneJob& job) {
  return job.grow == 1 ? label<1>(job) : label<0>(job);
}

}  // namespace vg::detect::detail
