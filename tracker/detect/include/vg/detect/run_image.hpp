#pragma once
// Run-length encoding of the bright pixels (value > threshold) of an image area: the building
// block of both detectors. Rows are scanned in SIMD blocks of 64 pixels that are skipped in
// one test when dark, so the cost is one read of the area plus work per run. The widest
// instruction set the CPU has is chosen at run time (AVX-512BW, AVX2, else SSE2).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/run.hpp"

namespace vg::detect {

// The row scan's instruction set. `best` is the widest one this CPU supports.
enum class ScanIsa { best, portable, sse2, avx2, avx512 };

class RunImage {
 public:
  // Encodes `area` of a CV_8UC1 image (the caller has validated both). Buffers are reused.
  void encode(const cv::Mat& image, const cv::Rect& area, int threshold);

  // Chooses the scan (for tests and benchmarks); false, and no change, when this CPU or build
  // lacks it.
  bool set_isa(ScanIsa isa);
  [[nodiscard]] ScanIsa isa() const noexcept { return isa_; }
  [[nodiscard]] static bool supported(ScanIsa isa);
  [[nodiscard]] static ScanIsa best_isa();
  [[nodiscard]] static std::string_view name(ScanIsa isa);
  // The ISA of RunImages created from now on (and so of detectors constructed later): `best`
  // unless changed here or by the environment variable VG_DETECT_ISA
  // (portable|sse2|avx2|avx512bw). False, and no change, when unsupported.
  static bool set_default_isa(ScanIsa isa);
  // The ISA a VG_DETECT_ISA value asks for: the named one when this CPU has it, else the best
  // one, with `why` saying what was refused (unknown name, or unsupported here); empty when
  // the value was used as given. The environment variable goes through this once, and a
  // refused value is reported on stderr.
  [[nodiscard]] static ScanIsa isa_from_setting(std::string_view value, std::string* why);
  [[nodiscard]] static ScanIsa default_isa();

  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] const Run& operator[](std::size_t i) const noexcept { return runs_[i]; }
  // Index range [row_begin(y), row_begin(y + 1)) of the runs of full-image row y.
  [[nodiscard]] int row_begin(int y) const noexcept {
    return row_begin_[static_cast<std::size_t>(y - y0_)];
  }
  // Pointer to the first run of full-image row y (y may be end_row(): one past the last run).
  [[nodiscard]] const Run* row_data(int y) const noexcept { return runs_.data() + row_begin(y); }
  [[nodiscard]] int first_row() const noexcept { return y0_; }
  [[nodiscard]] int end_row() const noexcept { return y0_ + rows_; }
  // The run of row y that contains column x, or -1.
  [[nodiscard]] int find(int y, int x) const noexcept;
  // The first run of row y that overlaps columns [x0, x1], or -1.
  [[nodiscard]] int find_overlap(int y, int x0, int x1) const noexcept;

 private:
  std::vector<Run> runs_;  // capacity: only the first count_ are this frame's runs
  std::size_t count_{0};
  std::vector<int> row_begin_;
  int y0_{0};
  int rows_{0};
  ScanIsa isa_{default_isa()};
};

}  // namespace vg::detect
