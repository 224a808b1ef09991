#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/fov.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"
#include "vg/pose4/tilt.hpp"

namespace vg::pose4 {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kB = 0.100;

TEST(Fov, RecoversTheFovAndTheDistanceOffset) {
  const double f = 320 / std::tan(18.5 * kDeg);
  std::vector<FovSample> samples;
  // Distances read from a ruler whose zero is 3 cm in front of the centre of projection.
  for (double d : {0.3, 0.5, 0.8, 1.2, 1.5}) samples.push_back({d, f * kB / (d + 0.03)});
  const FovEstimate e = estimate_fov(samples, 640, kB);
  EXPECT_NEAR(e.hfov_rad / kDeg, 37.0, 1e-9);
  EXPECT_NEAR(e.distance_offset_m, 0.03, 1e-9);
  EXPECT_LT(e.rms_residual_m, 1e-9);
  EXPECT_EQ(e.samples, 5);
  const FovEstimate biased = estimate_fov_through_origin(samples, 640, kB);
  EXPECT_GT(std::abs(biased.hfov_rad / kDeg - 37.0), 0.3);  // the offset matters
}

TEST(Fov, NoisyBaselinesStillGiveTheFovWithinATenthOfADegree) {
  const double f = 320 / std::tan(18.5 * kDeg);
  std::vector<FovSample> samples;
  double sign = 1;
  for (double d = 0.3; d <= 1.5; d += 0.1, sign = -sign)
    samples.push_back({d, f * kB / d + sign * 0.05});  // +-0.05 px of centroid error
  EXPECT_NEAR(estimate_fov(samples, 640, kB).hfov_rad / kDeg, 37.0, 0.1);
}

TEST(Fov, RefusesUnusableSamples) {
  const std::vector<FovSample> one_distance{{1.0, 95}, {1.0, 96}};
  EXPECT_THROW(estimate_fov(one_distance, 640, kB), std::invalid_argument);
  const std::vector<FovSample> bad{{1.0, 0}, {2.0, 40}};
  EXPECT_THROW(estimate_fov(bad, 640, kB), std::invalid_argument);
  const std::vector<FovSample> shrinking{{1.0, 40}, {2.0, 90}};
  EXPECT_THROW(estimate_fov(shrinking, 640, kB), std::invalid_argument);
  EXPECT_THROW(estimate_fov_through_origin({}, 640, kB), std::invalid_argument);
}

TEST(Tilt, DepthErrorFollowsTheForeshortening) {
  const camera::CameraModel cam = camera::from_fov(640, 480, 37 * kDeg);
  const PinholeModel model(cam, kB);
  std::vector<double> yaws;
  for (int deg = 0; deg <= 60; deg += 10) yaws.push_back(deg * kDeg);
  const auto curve = tilt_error_curve(model, cam, kB, {0, 0, 1.0}, yaws);
  ASSERT_EQ(curve.size(), yaws.size());
  EXPECT_NEAR(curve[0].position_error_m[2], 0, 1e-9);
  for (const TiltError& e : curve) {
    // Exactly (Z^2 - s^2) / (Z cos) - Z with s = B/2 sin(yaw): about Z (1/cos - 1).
    const double s = kB / 2 * std::sin(e.yaw_rad);
    const double expect = (1.0 - s * s) / std::cos(e.yaw_rad) - 1.0;
    EXPECT_NEAR(e.position_error_m[2], expect, 1e-9) << e.yaw_rad / kDeg;
    EXPECT_NEAR(e.position_error_m[0], kB * kB * std::sin(e.yaw_rad) / 4, 1e-9);
    EXPECT_NEAR(e.roll_error_rad, 0, 1e-12);
  }
  EXPECT_GT(curve.back().position_error_m[2], 0.99);  // 60 degrees: Z doubles
}

}  // namespace
}  // namespace vg::pose4
