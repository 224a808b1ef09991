// The spot-centre Cramer-Rao bound against the closed form for a well-sampled gaussian spot
// under uniform noise, sigma_u = sigma_n sqrt(8 pi) s^2 / F, and its scaling with noise.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vg/synth/spot_crb.hpp"

namespace vg::synth {
namespace {

TEST(SpotCrb, MatchesTheClosedFormOfAGaussianSpot) {
  SensorModel s;
  s.psf_sigma_px = 1.5;
  s.ambient_dn = 0;
  s.electrons_per_dn = 0;  // read noise only: uniform
  s.read_noise_dn = 3.0;
  // A point-like disc (diameter 0.1 px) of flux F = level * pi r^2.
  const Spot spot{10.3, 12.7, 0.1, 40000.0, 0.0, 0.0};
  const double flux = spot.peak_dn * std::numbers::pi * 0.05 * 0.05;
  const SpotCentreBound b = spot_centre_crb(spot, s);
  const double s2 = s.psf_sigma_px * s.psf_sigma_px + 1.0 / 12;  // + the pixel's own width
  const double expected = std::sqrt(9.0 + 1.0 / 12) * std::sqrt(8 * std::numbers::pi) * s2 / flux;
  EXPECT_NEAR(b.sigma_u_px / expected, 1.0, 0.03);
  EXPECT_NEAR(b.sigma_v_px / expected, 1.0, 0.03);
}

TEST(SpotCrb, GrowsWithNoiseAndShrinksWithBrightness) {
  SensorModel s;
  s.read_noise_dn = 2.0;
  const Spot led{20.4, 20.6, 9.6, 140.0, 0.02, 0.0};  // a 6-DOF LED at 30 cm
  const double base = spot_centre_crb(led, s).sigma_u_px;
  EXPECT_GT(base, 0.005);
  EXPECT_LT(base, 0.03);
  SensorModel noisier = s;
  noisier.read_noise_dn = 6.0;
  EXPECT_GT(spot_centre_crb(led, noisier).sigma_u_px, base);
  Spot brighter = led;
  brighter.peak_dn = 220;
  EXPECT_LT(spot_centre_crb(brighter, s).sigma_u_px, base);
}

}  // namespace
}  // namespace vg::synth
