#pragma once
// Horizontal FOV measurement (thesis 4.5.3): images of the device at several known distances.
// Each image gives the total image width at that distance, TIW = W B / b_px (eq. 4.1.1); TIW
// grows linearly with distance, TIW = 2 tan(FOV/2) (d + d0), where d0 is the unknown offset
// between the distance reference and the lens's centre of projection. The thesis says the
// slope "is equal to the sine of the FOV angle"; by eq. 4.1.2 it is 2 tan(FOV/2).
#include <span>

namespace vg::pose4 {

struct FovSample {
  double distance_m{0};   // measured distance of the device (any fixed reference)
  double baseline_px{0};  // LED baseline length in the image at that distance
};

struct FovEstimate {
  double hfov_rad{0};
  double distance_offset_m{0};  // d0: add to a measured distance to get the depth Z
  double rms_residual_m{0};     // RMS misfit of TIW against the line
  int samples{0};
};

// Least-squares line through (d_i, TIW_i). Throws std::invalid_argument with fewer than two
// distinct distances, a non-positive baseline or width, or a fit whose slope is not positive.
FovEstimate estimate_fov(std::span<const FovSample> samples, int image_width, double baseline_m);

// With the distances measured from the centre of projection (d0 = 0): a one-parameter fit.
FovEstimate estimate_fov_through_origin(std::span<const FovSample> samples, int image_width,
                                        double baseline_m);

}  // namespace vg::pose4
