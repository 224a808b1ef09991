#include "vg/detect/preprocess.hpp"

#include <gtest/gtest.h>

#include "draw.hpp"

namespace vg::detect {
namespace {

TEST(Preprocess, OtsuSplitsABimodalImage) {
  cv::Mat img = testing::blank(100, 100, 40);
  testing::box(img, 0, 0, 50, 100, 200);
  const int t = otsu_threshold(img);
  EXPECT_GE(t, 40);
  EXPECT_LT(t, 200);
}

TEST(Preprocess, BackgroundSigmaThresholdSitsAboveTheNoise) {
  cv::Mat img(200, 200, CV_8UC1);
  cv::RNG rng(1);
  rng.fill(img, cv::RNG::NORMAL, 20, 2);
  testing::box(img, 90, 90, 5, 5, 220);
  const int t = background_sigma_threshold(img, 6.0);
  EXPECT_GE(t, 20 + 6 * 2 - 3);
  EXPECT_LE(t, 20 + 6 * 2 + 3);
  cv::Mat bin;
  binarize(img, bin, t);
  EXPECT_EQ(cv::countNonZero(bin), 25);
}

TEST(Preprocess, MedianRemovesShotNoise) {
  cv::Mat img = testing::blank(50, 50, 10);
  img.at<std::uint8_t>(25, 25) = 255;
  cv::Mat out;
  median(img, out, 3);
  EXPECT_EQ(out.at<std::uint8_t>(25, 25), 10);
}

TEST(Preprocess, OpeningRemovesSpecksAndKeepsTargets) {
  cv::Mat img = testing::blank(50, 50, 0);
  img.at<std::uint8_t>(5, 5) = 255;
  testing::box(img, 20, 20, 8, 8, 255);
  cv::Mat out;
  morphology(img, out, Morph::open, 3);
  EXPECT_EQ(out.at<std::uint8_t>(5, 5), 0);
  EXPECT_EQ(out.at<std::uint8_t>(24, 24), 255);
  morphology(img, out, Morph::dilate, 3);
  EXPECT_EQ(out.at<std::uint8_t>(4, 5), 255);
}

TEST(Preprocess, InvertTurnsDarkSquaresBright) {
  cv::Mat img = testing::blank(10, 10, 250);
  testing::box(img, 2, 2, 3, 3, 20);
  cv::Mat out;
  invert(img, out);
  EXPECT_EQ(out.at<std::uint8_t>(3, 3), 235);
  EXPECT_EQ(out.at<std::uint8_t>(8, 8), 5);
}

}  // namespace
}  // namespace vg::detect
