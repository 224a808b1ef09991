#pragma once
// The thesis's Red-Blue scanline detector (Laberge 3.2.6, Figure 3.2). The centre of every
// bright run on a horizontal scan line is marked red, the centre of every bright run on a
// vertical scan line blue; a pixel marked both red and blue is a target centre. Run centres
// fall on half pixels, so the unrefined centre has half-pixel resolution on each axis.
// Implementation: one pass over the rows finds the horizontal runs with SIMD early-outs; the
// vertical runs are followed from the differences between the runs of consecutive rows, so
// the cost is one read of the image plus work per run and per column where a run starts or
// ends. Area, box and peak come from the
// chain of horizontal runs through the centre, one per row, exact for convex targets.
#include <cstdint>
#include <vector>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {

class RedBlueDetector final : public Detector {
 public:
  explicit RedBlueDetector(const DetectParams& params = {});
  [[nodiscard]] std::string_view name() const override { return "red-blue"; }

 private:
  void find(const cv::Mat& image, const cv::Rect& area) override;
  void close_column(const cv::Mat& image, const cv::Rect& area, int x, int y_top, int y_bottom);

  void set_red(const Run& run, std::uint8_t value);
  [[nodiscard]] bool is_red(int y, int x) const;

  std::vector<std::uint8_t> red_;  // red marks of the searched area (all 0 between frames)
  int red_stride_{0};
  int red_x0_{0};
  int red_y0_{0};
  std::vector<int> column_start_;      // row where the open vertical run of each column began
  std::vector<int> column_last_;       // last row where each column was bright
  std::vector<std::uint8_t> claimed_;  // per run: already part of a target
  RunImage runs_;
};

}  // namespace vg::detect
