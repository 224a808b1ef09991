#pragma once
// Sub-pixel refinement shared by the detectors (internal header).
#include <cstdint>
#include <optional>

#include <opencv2/core/mat.hpp>

#include "vg/detect/detect_params.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect::detail {

// Intensity-weighted centroid with background-subtracted weights w = I - b over the
// target's box grown by params.refine_margin (clipped to `limit`). Pixels of the margin that
// are above the threshold belong to other targets and are left out. b is params.background,
// or the mean of the margin pixels at or below the threshold (with a margin of 0: of the
// box's outer ring). Weights are not clipped at 0, so background noise averages out instead
// of pulling the centre towards the window's middle. Returns nothing when the total weight is not positive or the centre falls
// outside the box.
std::optional<cv::Point2d> weighted_centroid(const cv::Mat& image, const cv::Rect& box,
                                             const cv::Rect& limit, const DetectParams& params);
// The same, always with the plain per-pixel loop (the reference the SIMD path is tested
// against; weighted_centroid uses SSE2 for windows up to 16 pixels wide).
std::optional<cv::Point2d> weighted_centroid_scalar(const cv::Mat& image, const cv::Rect& box,
                                                    const cv::Rect& limit,
                                                    const DetectParams& params);

// Brightest pixel of one run.
std::uint8_t run_peak(const cv::Mat& image, const Run& run);

}  // namespace vg::detect::detail
