#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "vg/pose6/homography.hpp"

namespace vg::pose6 {
namespace {

Eigen::Matrix3d reference_h() {
  Eigen::Matrix3d h;
  h << 900.0, 35.0, 300.0, -20.0, 870.0, 250.0, 0.3, -0.2, 1.0;
  return h;
}

std::vector<Eigen::Vector2d> map(const Eigen::Matrix3d& h, const std::vector<Eigen::Vector2d>& m) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : m) out.push_back((h * p.homogeneous()).hnormalized());
  return out;
}

const std::vector<Eigen::Vector2d> kCorners{
    {-0.04, -0.03}, {0.04, -0.03}, {0.04, 0.03}, {-0.04, 0.03}};

std::span<const Eigen::Vector2d, 4> four(const std::vector<Eigen::Vector2d>& v) {
  return std::span<const Eigen::Vector2d, 4>(v.data(), 4);
}

TEST(HomographyLu4, ExactOnNoiseFreePoints) {
  const auto image = map(reference_h(), kCorners);
  const auto h = homography_lu4(four(kCorners), four(image));
  ASSERT_TRUE(h.ok()) << h.error();
  EXPECT_NEAR((*h - reference_h()).norm() / reference_h().norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ((*h)(2, 2), 1.0);
}

TEST(HomographyDlt, ExactOnNoiseFreePointsAndAgreesWithLu) {
  std::vector<Eigen::Vector2d> model = kCorners;
  model.push_back({-0.025, -0.018});
  model.push_back({0.018, 0.0});
  const auto image = map(reference_h(), model);
  const auto h6 = homography_dlt(model, image);
  ASSERT_TRUE(h6.ok()) << h6.error();
  EXPECT_NEAR((*h6 - reference_h()).norm() / reference_h().norm(), 0.0, 1e-10);

  const std::vector<Eigen::Vector2d> image4(image.begin(), image.begin() + 4);
  const auto h4 = homography_dlt(kCorners, image4);
  ASSERT_TRUE(h4.ok()) << h4.error();
  EXPECT_NEAR((*h4 - reference_h()).norm() / reference_h().norm(), 0.0, 1e-10);
}

TEST(HomographyDlt, LeastSquaresOnManyNoisyPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<Eigen::Vector2d> model;
  for (int i = 0; i < 200; ++i) model.push_back({u(rng), u(rng)});
  auto image = map(reference_h(), model);
  for (auto& p : image) p += Eigen::Vector2d(noise(rng), noise(rng));
  const auto h = homography_dlt(model, image);
  ASSERT_TRUE(h.ok()) << h.error();
  // The fitted H reprojects the noise-free model to within a fraction of the noise.
  double worst = 0.0;
  const auto truth = map(reference_h(), model);
  for (std::size_t i = 0; i < model.size(); ++i) {
    Eigen::Vector2d p;
    ASSERT_TRUE(apply_homography(*h, model[i], p));
    worst = std::max(worst, (p - truth[i]).norm());
  }
  EXPECT_LT(worst, 0.08);
}

TEST(HomographyDegenerate, CollinearCoincidentNanAndCountsAreErrors) {
  const auto image = map(reference_h(), kCorners);
  std::vector<Eigen::Vector2d> collinear{{0, 0}, {1, 0}, {2, 0}, {0, 1}};
  EXPECT_FALSE(homography_lu4(four(collinear), four(image)).ok());
  EXPECT_FALSE(homography_lu4(four(image), four(collinear)).ok());
  std::vector<Eigen::Vector2d> coincident = kCorners;
  coincident[2] = coincident[1];
  EXPECT_FALSE(homography_lu4(four(coincident), four(image)).ok());
  std::vector<Eigen::Vector2d> with_nan = image;
  with_nan[3].x() = std::numeric_limits<double>::quiet_NaN();
  const auto nan_result = homography_lu4(four(kCorners), four(with_nan));
  ASSERT_FALSE(nan_result.ok());
  EXPECT_NE(nan_result.error().find("finite"), std::string::npos);

  std::vector<Eigen::Vector2d> line6, img6;
  for (int i = 0; i < 6; ++i) {
    line6.push_back({0.01 * i, 0.02 * i});
    img6.push_back({100.0 + i, 50.0 + 3 * i * i});
  }
  EXPECT_FALSE(homography_dlt(line6, img6).ok());
  EXPECT_FALSE(homography_dlt(img6, line6).ok());
  EXPECT_FALSE(homography_dlt(std::span(kCorners).first(3), std::span(image).first(3)).ok());
  EXPECT_FALSE(homography_dlt(kCorners, std::span(image).first(3)).ok());
}

}  // namespace
}  // namespace vg::pose6
