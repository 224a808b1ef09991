// detect::fit_spot on rendered spots: exact on a noise-free blurred disc, unbiased and near its
// reported standard error under noise, unbiased with the window cut by the image border,
// refuses bad input.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vg/detect/spot_fit.hpp"

namespace vg::detect {
namespace {

// A disc of radius r, level `level` over background `bg`, blurred by a gaussian of sigma s,
// sampled by 8x8 sub-pixels per pixel (its own renderer, independent of the fit's model).
cv::Mat render(int w, int h, double u, double v, double r, double s, double level, double bg,
               double noise_dn, unsigned seed) {
  cv::Mat img(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const double px = x - 0.5 + (i + 0.5) / 8, py = y - 0.5 + (j + 0.5) / 8;
          const double d = std::hypot(px - u, py - v);
          acc += 0.5 * std::erfc(-(r - d) / (s * std::sqrt(2.0)));
        }
      const double value = bg + level * acc / 64 + noise_dn * n(rng);
      img.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(value);
    }
  return img;
}

TEST(SpotFit, NoiseFreeSpotCentreToAFewThousandthsOfAPixel) {
  for (double u : {20.0, 20.3, 20.71}) {
    const cv::Mat img = render(41, 41, u, 19.45, 4.5, 0.7, 150, 6, 0, 1);
    const auto f = fit_spot(img, {std::round(u), 19}, 60);
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->centre.x, u, 3e-3);
    EXPECT_NEAR(f->centre.y, 19.45, 3e-3);
    EXPECT_NEAR(f->radius_px, 4.5, 0.2);
    EXPECT_NEAR(f->background_dn, 6, 1.0);
    EXPECT_FALSE(f->clipped);
  }
}

TEST(SpotFit, NoisyCentreUnbiasedAndItsStandardErrorHonest) {
  double su = 0, su2 = 0, reported = 0;
  const int n = 60;
  for (int k = 0; k < n; ++k) {
    const cv::Mat img = render(41, 41, 20.3, 20.6, 4.0, 0.7, 120, 10, 3.0, 100 + k);
    const auto f = fit_spot(img, {20, 21}, 50);
    ASSERT_TRUE(f);
    su += f->centre.x - 20.3;
    su2 += (f->centre.x - 20.3) * (f->centre.x - 20.3);
    reported += f->sigma_u_px;
  }
  const double mean = su / n, sd = std::sqrt(su2 / n - mean * mean);
  reported /= n;
  std::printf("mean error %.4f px, sd %.4f px, reported sigma %.4f px\n", mean, sd, reported);
  EXPECT_LT(std::abs(mean), 3 * sd / std::sqrt(n) + 1e-3);
  EXPECT_GT(reported, 0.6 * sd);
  EXPECT_LT(reported, 1.6 * sd);
}

TEST(SpotFit, WindowCutByTheImageBorderStaysUnbiased) {
  // The spot's edge is 1.5 px inside the image: a centroid of the cut window would be pulled in.
  const cv::Mat img = render(40, 40, 5.5, 20.2, 4.0, 0.7, 150, 6, 0, 1);
  const auto f = fit_spot(img, {6, 20}, 50);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->clipped);
  EXPECT_NEAR(f->centre.x, 5.5, 5e-3);
  EXPECT_NEAR(f->centre.y, 20.2, 5e-3);
}

TEST(SpotFit, RefusesBadInput) {
  const cv::Mat img = render(30, 30, 15, 15, 3, 0.7, 150, 6, 0, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fit_spot(cv::Mat(), {15, 15}, 30));
  EXPECT_FALSE(fit_spot(cv::Mat(30, 30, CV_32FC1, cv::Scalar(0)), {15, 15}, 30));
  EXPECT_FALSE(fit_spot(img, {nan, 15}, 30));
  EXPECT_FALSE(fit_spot(img, {15, 15}, nan));
  EXPECT_FALSE(fit_spot(img, {-40, 15}, 30));
  EXPECT_FALSE(fit_spot(cv::Mat(30, 30, CV_8UC1, cv::Scalar(7)), {15, 15}, 30));  // flat
  EXPECT_FALSE(fit_spot(cv::Mat(3, 3, CV_8UC1, cv::Scalar(7)), {1, 1}, 3));       // too small
}

}  // namespace
}  // namespace vg::detect
