#pragma once
// Spots: the image of a round light source (an LED face, a laser dot, a lamp) as the camera
// forms it: a uniform disc convolved with the lens PSF, plus an optional halo, integrated over
// each pixel's area.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/synth/sensor_model.hpp"

namespace vg::synth {

struct Spot {
  double u{0.0};  // true centre, OpenCV pixel coordinates (origin: centre of pixel (0, 0))
  double v{0.0};
  double diameter_px{4.0};  // diameter of the uniform disc before lens blur
  // Level of the disc's flat top above the background (DN, before exposure scale and
  // saturation): the image peak of a spot much wider than the PSF.
  double peak_dn{200.0};
  // Halo: a wide dim gaussian around the spot (glare, scattering), carrying this fraction of
  // the disc's flux. 0 disables it.
  double halo_fraction{0.0};
  double halo_sigma_px{0.0};  // 0: 1.5 x the disc radius + 1 px
  // Grain of the halo: scattering by dust, lens surface roughness and the LED's diffuser breaks
  // a real halo into pixel-sized speckles. Each halo pixel is multiplied by max(0, 1 + grain x
  // n), n an approximately standard normal value fixed by halo_grain_seed and the pixel's
  // offset from the spot's nearest pixel (the texture moves with the spot). 0: a smooth halo.
  double halo_grain{0.0};
  std::uint64_t halo_grain_seed{0};
};

// Ground truth of one rendered spot.
struct SpotTruth {
  double u{0.0};
  double v{0.0};
  double diameter_px{0.0};
  double flux_dn{0.0};   // total signal of disc and halo (DN summed over pixels, noise-free,
                         // before saturation), after exposure scale
  bool in_frame{false};  // centre inside the image [-0.5, W-0.5) x [-0.5, H-0.5)
};

struct SpotImage {
  cv::Mat image;                 // CV_8UC1
  std::vector<SpotTruth> truth;  // one per input spot, same order
};

// Renders the spots on a width x height 8-bit image with the sensor model (ambient, noise,
// quantisation, saturation at 255). Deterministic: the same seed gives identical bytes.
// Throws std::invalid_argument on a bad size, a non-finite or negative spot parameter, or a
// non-positive PSF sigma.
SpotImage render_spots(int width, int height, const std::vector<Spot>& spots,
                       const SensorModel& sensor, std::uint64_t seed = 1);

}  // namespace vg::synth
