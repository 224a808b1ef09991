#pragma once
// Sub-pixel spot centre by a least-squares fit of a blurred-disc profile (the image of a round
// light: a disc convolved with the lens blur):
//   I(x, y) = b + A * Phi((R - |(x, y) - (u, v)|) / w),
// parameters centre (u, v), amplitude A, background b, radius R and edge blur w, solved by
// Levenberg-Marquardt on the pixels of a window around the start. Unlike a centroid it uses
// every pixel with the weight the noise gives it (near the Cramer-Rao bound), it reports the
// centre's standard error, and it stays unbiased when the window is cut by the image border:
// only pixels inside the image enter the fit.
#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace vg::detect {

struct SpotFitParams {
  // Pixel noise model for the weights: variance = read_noise^2 + signal / electrons_per_dn
  // (DN^2). electrons_per_dn = 0: no shot-noise term (uniform weights).
  double read_noise_dn{2.0};
  double electrons_per_dn{0.0};
  int max_iterations{12};
  double tolerance_px{1e-3};     // centre step to stop at (10x below the noise of a bright LED)
  double window_margin_px{2.0};  // window half side = R + 3 w + margin
};

struct SpotFit {
  cv::Point2d centre;
  double sigma_u_px{0}, sigma_v_px{0};  // standard errors of the centre (residual-scaled)
  double radius_px{0}, blur_px{0};
  double amplitude_dn{0}, background_dn{0};
  double rms_residual_dn{0};
  int pixels{0};        // pixels in the fit
  bool clipped{false};  // the window was cut by the image border
  int iterations{0};
};

// `start`: a detector's centre; `area_px`: its pixel count above threshold (for the initial
// radius). nullopt when the image is not CV_8UC1, the start is not finite or outside the
// image, too few pixels remain, the amplitude is below 5 noise sigmas, or the fit diverges (centre
// more than R + 2 px from the start, non-positive amplitude, non-finite values).
std::optional<SpotFit> fit_spot(const cv::Mat& image, cv::Point2d start, double area_px,
                                const SpotFitParams& params = {});

}  // namespace vg::detect
