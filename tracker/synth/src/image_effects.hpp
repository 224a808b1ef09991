#pragma once
// Internal: the camera effects that act on the whole signal image or on its rows (vignetting,
// blooming, flicker of the room light, the rolling shutter's row times, defocus), kept apart
// from the scene's geometry (docs/synth.md "Camera effects").
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/synth/camera_effects.hpp"

namespace vg::synth::detail {

// Relative illumination per pixel (CV_32FC1): the cos^4 law's form (1 + a rho^2)^-2, rho the
// distance from the principal point over that of the farthest image corner, a set so the
// corner gets `corner` (0 < corner <= 1). Empty when corner is 1 (no vignetting).
cv::Mat vignetting_map(const camera::CameraModel& camera, double corner);

// Spills each pixel's charge above the full well into its neighbours (Blooming). Charge is
// kept, except what runs off the image's edge. Does nothing when full_well_dn is 0.
void apply_blooming(cv::Mat& signal, const Blooming& blooming);

// When row j of `rows` is exposed, in frame periods after the middle row: the readout spread
// over the rows (0: a global shutter, every row at once).
double row_time_offset(double readout, int j, int rows);

// Frame `frame`'s ambient light per row, relative to its mean: 1 + the flicker's modulation
// averaged over each row's exposure (exposure_fraction / fps seconds, centred on the row's time).
std::vector<double> flicker_rows(const MainsFlicker& flicker, double fps, double exposure_fraction,
                                 double readout, std::int64_t frame, int rows);

// The lens blur with the defocus: a blur circle of radius r px taken as a gaussian of its
// variance (sigma r / 2), added in quadrature to the PSF's sigma.
double defocused_psf(double psf_sigma_px, double defocus_radius_px);

}  // namespace vg::synth::detail
