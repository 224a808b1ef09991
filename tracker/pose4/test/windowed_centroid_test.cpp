#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vg/pose4/windowed_centroid.hpp"

namespace vg::pose4 {
namespace {

// A disc of `radius` px at (u, v) with a gaussian blur and a wide dim halo, integrated over
// each pixel (rendered 8x finer, then area-averaged), on a 40 x 40 background of 6 DN.
cv::Mat spot_image(double u, double v, double radius) {
  constexpr int k = 8;
  cv::Mat fine(40 * k, 40 * k, CV_32F, cv::Scalar(0));
  const cv::Point2d c((u + 0.5) * k - 0.5, (v + 0.5) * k - 0.5);
  cv::circle(fine, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), cvRound(radius * k * 16),
             cv::Scalar(220), cv::FILLED, cv::LINE_AA, 4);
  cv::Mat blurred, halo;
  cv::GaussianBlur(fine, blurred, cv::Size(0, 0), 0.6 * k);
  cv::GaussianBlur(fine, halo, cv::Size(0, 0), 3.0 * k);
  cv::Mat coarse;
  cv::resize(blurred + 0.05 * halo, coarse, cv::Size(40, 40), 0, 0, cv::INTER_AREA);
  cv::Mat out;
  coarse.convertTo(out, CV_8U, 1.0, 6.0);
  return out;
}

TEST(WindowedCentroid, UnbiasedAtEverySubPixelPhase) {
  double worst = 0;
  for (double fx = 0; fx < 1; fx += 0.125)
    for (double fy = 0; fy < 1; fy += 0.25) {
      const double u = 19 + fx, v = 20 + fy;
      const cv::Mat im = spot_image(u, v, 1.5);
      // Start from a deliberately poor guess, as a box centroid of a thresholded blob can be.
      const auto c = windowed_centroid(im, {u + 0.3, v - 0.25}, 12);
      ASSERT_TRUE(c);
      worst = std::max(worst, std::hypot(c->x - u, c->y - v));
    }
  // 8-bit rounding of the image limits it.
  EXPECT_LT(worst, 0.01);
}

TEST(WindowedCentroid, RefusesWhatItCannotMeasure) {
  const cv::Mat im = spot_image(20, 20, 1.5);
  EXPECT_TRUE(windowed_centroid(im, {20, 20}, 12));
  EXPECT_FALSE(windowed_centroid(cv::Mat(), {20, 20}, 12));
  cv::Mat f;
  im.convertTo(f, CV_32F);
  EXPECT_FALSE(windowed_centroid(f, {20, 20}, 12));
  EXPECT_FALSE(windowed_centroid(im, {2, 20}, 12));  // window leaves the image
  EXPECT_FALSE(windowed_centroid(im, {std::nan(""), 20}, 12));
  const cv::Mat dark(40, 40, CV_8UC1, cv::Scalar(6));
  EXPECT_FALSE(windowed_centroid(dark, {20, 20}, 12));  // nothing above the background
}

}  // namespace
}  // namespace vg::pose4
