#pragma once
// Sub-pixel refinement shared by the detectors (internal header).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/detect_params.hpp"
#include "vg/detect/run_image.hpp"
#include "vg/detect/target.hpp"
#include "window_sums.hpp"

namespace vg::detect::detail {

// Intensity-weighted centroid with background-subtracted weights w = I - b over the
// target's box grown by params.refine_margin (clipped to `limit`). Pixels of the margin that
// are above the threshold belong to other targets and are left out. b is params.background,
// or the mean of the margin pixels at or below the threshold (with a margin of 0: of the
// box's outer ring). Weights are not clipped at 0, so background noise averages out instead
// of pulling the centre towards the window's middle. Returns nothing when the total weight is not
// positive or the centre falls outside the box. The instruction set of the sums: `best` follows
// RunImage::default_isa() (AVX-512BW when the row scan uses it, else SSE2; portable: the plain
// loop). All give the same integer sums, hence the same centre to the last bit; `scalar` is the
// reference the others are tested with.
enum class RefineIsa { best, scalar, sse2, avx512 };
std::optional<cv::Point2d> weighted_centroid(const cv::Mat& image, const cv::Rect& box,
                                             const cv::Rect& limit, const DetectParams& params,
                                             RefineIsa isa = RefineIsa::best);
[[nodiscard]] bool refine_supported(RefineIsa isa);

// A target's window (its box grown by the margin, clipped) and the raw sums over it.
struct WindowOf {
  cv::Rect w;
  WindowSums sums;
};

// The same for the targets of one frame at once: each target's centre becomes its weighted
// centroid where there is one (same results as weighted_centroid on its box). Buffers are
// kept across frames.
class WeightedCentroids {
 public:
  void refine(const cv::Mat& image, std::span<Target> targets, const cv::Rect& limit,
              const DetectParams& params, RefineIsa isa = RefineIsa::best);

  // Whether refine() gave targets[i] its weighted centroid (else its centre is as it was).
  [[nodiscard]] bool refined(std::size_t i) const { return valid_[i] != 0; }

 private:
  std::vector<WindowOf> windows_;
  std::vector<unsigned char> valid_;
};
// What `best` means now (the detectors resolve it once per frame).
[[nodiscard]] RefineIsa resolve_refine_isa();

}  // namespace vg::detect::detail
