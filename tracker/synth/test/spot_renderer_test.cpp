#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vg/synth/spot.hpp"

namespace vg::synth {
namespace {

// Intensity-weighted centroid of the pixels above `floor` in a window around (u, v).
cv::Point2d centroid(const cv::Mat& img, double u, double v, int half, double floor = 0.0) {
  double sw = 0, su = 0, sv = 0;
  for (int j = std::max(0, static_cast<int>(v) - half);
       j <= std::min(img.rows - 1, static_cast<int>(v) + half); ++j)
    for (int i = std::max(0, static_cast<int>(u) - half);
         i <= std::min(img.cols - 1, static_cast<int>(u) + half); ++i) {
      const double w = img.at<std::uint8_t>(j, i) - floor;
      if (w <= 0) continue;
      sw += w;
      su += w * i;
      sv += w * j;
    }
  return {su / sw, sv / sw};
}

TEST(SpotRenderer, NoiseFreeCentroidMatchesTrueCentreAcrossSubpixelOffsets) {
  const SensorModel sensor = SensorModel::noise_free();
  double worst = 0.0;
  for (double diameter : {3.0, 5.0, 8.0}) {
    for (int k = 0; k < 11; ++k) {
      const double du = k / 10.0;
      const double dv = std::fmod(0.37 + 0.7 * k / 10.0, 1.0);
      const double u = 30.0 + du, v = 20.0 + dv;
      const auto out = render_spots(64, 48, {{u, v, diameter, 200.0}}, sensor);
      const auto c = centroid(out.image, u, v, 10);
      worst = std::max({worst, std::abs(c.x - u), std::abs(c.y - v)});
    }
  }
  std::cout << "worst centroid error, noise-free, 3-8 px spots: " << worst << " px\n";
  EXPECT_LT(worst, 0.01);
}

TEST(SpotRenderer, FluxIsDiscAreaTimesLevel) {
  const auto out = render_spots(64, 64, {{32.2, 31.7, 6.0, 100.0}}, SensorModel::noise_free());
  const double expected = 100.0 * std::numbers::pi * 9.0;
  EXPECT_NEAR(out.truth[0].flux_dn, expected, 1e-9 * expected);
  EXPECT_NEAR(cv::sum(out.image)[0], expected, 0.01 * expected);  // rounding only
  // A wide spot's flat top reaches its level.
  const auto wide = render_spots(64, 64, {{32.0, 32.0, 20.0, 100.0}}, SensorModel::noise_free());
  EXPECT_EQ(wide.image.at<std::uint8_t>(32, 32), 100);
}

TEST(SpotRenderer, SaturatesAt255) {
  const auto out = render_spots(32, 32, {{16.0, 16.0, 8.0, 1000.0}}, SensorModel::noise_free());
  double max_value = 0;
  cv::minMaxLoc(out.image, nullptr, &max_value);
  EXPECT_EQ(max_value, 255.0);
  EXPECT_EQ(out.image.at<std::uint8_t>(16, 16), 255);
  EXPECT_EQ(out.image.at<std::uint8_t>(0, 0), 0);
}

TEST(SpotRenderer, SameSeedSameBytesOtherSeedOtherBytes) {
  SensorModel sensor;
  sensor.read_noise_dn = 2.0;
  sensor.ambient_dn = 10.0;
  const std::vector<Spot> spots{{10.3, 12.8, 4.0, 180.0}, {40.0, 30.5, 6.0, 250.0, 0.05}};
  const auto a = render_spots(64, 48, spots, sensor, 7);
  const auto b = render_spots(64, 48, spots, sensor, 7);
  const auto c = render_spots(64, 48, spots, sensor, 8);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0.0);
}

struct LevelStats {
  double mean;
  double stddev;
};

// The grey level of a 320x240 frame without spots: its mean and standard deviation.
LevelStats blank_frame_stats(const SensorModel& sensor, std::uint64_t seed) {
  const auto out = render_spots(320, 240, {}, sensor, seed);
  cv::Scalar mean, stddev;
  cv::meanStdDev(out.image, mean, stddev);
  return {mean[0], stddev[0]};
}

TEST(SpotRenderer, DarkFrameShowsReadNoise) {
  SensorModel sensor;
  sensor.ambient_dn = 0.0;
  sensor.black_level_dn = 40.0;
  sensor.read_noise_dn = 2.0;
  const LevelStats dark = blank_frame_stats(sensor, 3);
  EXPECT_NEAR(dark.mean, 40.0, 0.05);
  // Rounding to integers adds 1/12 DN^2 of variance.
  EXPECT_NEAR(dark.stddev, std::sqrt(4.0 + 1.0 / 12.0), 0.05);
}

TEST(SpotRenderer, ShotNoiseVarianceFollowsSignal) {
  SensorModel sensor;
  sensor.ambient_dn = 100.0;
  sensor.read_noise_dn = 0.5;
  sensor.electrons_per_dn = 2.0;
  const LevelStats bright = blank_frame_stats(sensor, 5);
  EXPECT_NEAR(bright.mean, 100.0, 0.1);
  EXPECT_NEAR(bright.stddev * bright.stddev, 100.0 / 2.0 + 0.25 + 1.0 / 12.0, 1.5);
  // Low light: the exact Poisson branch (mean 10 electrons = 10 DN at 1 e-/DN).
  sensor.ambient_dn = 10.0;
  sensor.electrons_per_dn = 1.0;
  sensor.read_noise_dn = 0.0;
  const LevelStats dim = blank_frame_stats(sensor, 5);
  EXPECT_NEAR(dim.mean, 10.0, 0.05);
  EXPECT_NEAR(dim.stddev * dim.stddev, 10.0, 0.3);
  // The same statistics where the level is not uniform (the per-pixel path): a gentle
  // gradient makes every pixel's level different.
  sensor.ambient_gradient_u = 1e-4;
  const LevelStats ramp = blank_frame_stats(sensor, 5);
  EXPECT_NEAR(ramp.mean, 10.0, 0.05);
  EXPECT_NEAR(ramp.stddev * ramp.stddev, 10.0, 0.3);
}

TEST(SpotRenderer, BadInputIsRefusedClearly) {
  EXPECT_THROW(render_spots(0, 10, {}, SensorModel::noise_free()), std::invalid_argument);
  EXPECT_THROW(render_spots(10, 10, {{NAN, 1.0, 3.0, 100.0}}, SensorModel::noise_free()),
               std::invalid_argument);
  EXPECT_THROW(render_spots(10, 10, {{1.0, 1.0, -3.0, 100.0}}, SensorModel::noise_free()),
               std::invalid_argument);
  SensorModel sharp = SensorModel::noise_free();
  sharp.psf_sigma_px = 0.0;
  EXPECT_THROW(render_spots(10, 10, {}, sharp), std::invalid_argument);
  EXPECT_THROW(render_spots(10, 10, {{1.0, 1.0, 3.0, 1e300}}, SensorModel::noise_free()),
               std::invalid_argument);
  SensorModel noisy;
  noisy.electrons_per_dn = 1e-6;
  EXPECT_THROW(render_spots(10, 10, {}, noisy), std::invalid_argument);
  // A spot far brighter than saturation is white, with or without noise, in bounded time.
  noisy = SensorModel();
  const auto white = render_spots(40, 40, {{20.0, 20.0, 30.0, 1e6}}, noisy);
  EXPECT_EQ(white.image.at<std::uint8_t>(20, 20), 255);
  EXPECT_EQ(white.image.at<std::uint8_t>(25, 15), 255);
  // Off-frame spots are fine: nothing drawn, reported not in frame.
  const auto far = render_spots(10, 10, {{1e15, -1e15, 3.0, 100.0}}, SensorModel::noise_free());
  EXPECT_FALSE(far.truth[0].in_frame);
  const auto out = render_spots(10, 10, {{1e9, -1e9, 3.0, 100.0}}, SensorModel::noise_free());
  EXPECT_FALSE(out.truth[0].in_frame);
  EXPECT_EQ(cv::countNonZero(out.image), 0);
}

}  // namespace
}  // namespace vg::synth
