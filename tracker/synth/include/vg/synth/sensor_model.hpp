#pragma once
// The lens blur and the image sensor of the synthetic camera: everything between the light that
// reaches the lens and the 8-bit pixel values.
#include <cstdint>

namespace vg::synth {

struct SensorModel {
  // Lens point-spread function: a gaussian of this sigma (px). It sets the smallest spot the
  // camera can form, so far LEDs still cover a few pixels. Must be > 0.
  double psf_sigma_px{0.6};

  // Light level everywhere (DN, before exposure scale): ambient light on the scene.
  double ambient_dn{6.0};
  // Ambient gradient (DN per px) from the image centre, along u and v.
  double ambient_gradient_u{0.0};
  double ambient_gradient_v{0.0};

  // Multiplies every light signal (LEDs, ambient, screen, distractors): the exposure time
  // relative to the nominal one (the electrons collected).
  double exposure_scale{1.0};

  // Analog gain between the pixel and the converter (1: nominal). The collected electrons are
  // amplified: every signal (light and dark current) and the read noise in DN times the gain,
  // electrons_per_dn divided by it, so the shot noise in DN grows as sqrt(gain) x signal's and
  // the image saturates at 255 / gain of the nominal signal.
  double analog_gain{1.0};

  // Sensor offset added after the light signal (DN); not subject to shot noise. Lets a dark
  // frame show its read noise without clipping at 0.
  double black_level_dn{0.0};

  // Shot noise: the signal is counted in electrons (electrons per DN) and drawn from a Poisson
  // distribution. 0 disables shot noise.
  double electrons_per_dn{4.0};
  // Read noise: gaussian, sigma in DN. 0 disables it.
  double read_noise_dn{1.0};

  // Off: a noise-free render (only 8-bit rounding and saturation at 255).
  bool noise{true};

  static SensorModel noise_free() {
    SensorModel s;
    s.noise = false;
    s.ambient_dn = 0.0;
    return s;
  }
};

}  // namespace vg::synth
