#pragma once
// Sub-pixel spot centre by an iterated gaussian-windowed centroid (the "windowed" position of
// astronomical photometry): c <- c + 2 sum w (I - b)(x - c) / sum w (I - b), with the window
// w = exp(-|x - c|^2 / (2 s^2)) re-centred on c at every step and b the median of a ring
// around it. For a symmetric spot its fixed point is the spot's centre whatever the window's
// truncation of a halo, which a box-window centroid around a thresholded box is not: at 1 m a
// 0.05 px bias on each LED is 1 mm of depth for the 4-DOF mouse.
#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace vg::detect {

struct WindowedCentroidParams {
  double min_sigma_px{0.8};  // window sigma: max(min, sigma_per_diameter x equivalent diameter)
  double sigma_per_diameter{0.35};
  int iterations{8};
  double tolerance_px{1e-3};  // stop after a step below this on both axes
  // > 0: each step is Newton's on the window's first moments (from the second moments the
  // step computes anyway), and the iteration also stops when the error left after a step,
  // bounded by its size h (0.5 h^2 / sigma: quadratic convergence, the constant measured with
  // a factor 2 of margin), is below this: one step instead of two from a detector's centroid
  // (h ~ 0.01-0.07 px). 0: the gain step alone (the same bits as before the option existed).
  double newton_stop_px{0};
  // The background is the median of the ring 4 sigma .. 4 sigma + 2 px around the start on
  // every ring_row_step-th row: 2 reads half the ring (~80 pixels of ~160 for a 6-DOF LED),
  // which moves the median by at most 1 DN (on 12% of the rate bench's LEDs) and the centre by
  // < 5e-6 px there: a uniform background offset nearly cancels under the symmetric window.
  int ring_row_step{1};
};

// Refines `start` (e.g. a detector's centroid) for a spot of `area_px` pixels in an 8-bit
// grey image. nullopt when the image is not CV_8UC1, the window leaves the image, the
// weights vanish, or the iteration runs away (more than a window sigma from the start).
std::optional<cv::Point2d> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                             double area_px,
                                             const WindowedCentroidParams& params = {});

// The same centre (to the last bit) and the ring's median background b (DN). The median is
// searched from `background_hint` (e.g. this spot's b in the last frame; -1: none), which
// changes its cost, never its value: two counts of the ring instead of eight when the hint is
// right.
struct WindowedCentroid {
  cv::Point2d centre;
  int background{0};
};
std::optional<WindowedCentroid> windowed_centroid_with_background(
    const cv::Mat& image, cv::Point2d start, double area_px, int background_hint,
    const WindowedCentroidParams& params = {});

namespace detail {
// The window's column sums (and the ring's row spans) on the widest instruction set the CPU
// has (AVX2, else SSE2), on SSE2, or plain C++: the same result to the last bit (tested), so
// figures do not depend on the machine.
enum class ColumnIsa { Best, Sse2, Scalar };
std::optional<cv::Point2d> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                             double area_px, const WindowedCentroidParams& params,
                                             ColumnIsa isa);
std::optional<WindowedCentroid> windowed_centroid(const cv::Mat& image, cv::Point2d start,
                                                  double area_px,
                                                  const WindowedCentroidParams& params,
                                                  ColumnIsa isa, int background_hint);
}  // namespace detail

}  // namespace vg::detect
