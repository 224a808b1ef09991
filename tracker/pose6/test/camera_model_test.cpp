#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "synthetic_views.hpp"
#include "vg/pose6/camera_model.hpp"

namespace vg::pose6 {
namespace {

TEST(CameraModel, DistortMatchesOpenCvAndUndistortInvertsIt) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  cv::Mat dist = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0.001, -0.002, 0.01);
  const auto camera = CameraModel::create(synth.k, dist);
  ASSERT_TRUE(camera.ok()) << camera.error();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<cv::Point3d> object;
  std::vector<Eigen::Vector2d> ideal;
  for (int i = 0; i < 50; ++i) {
    ideal.emplace_back(u(rng), u(rng));
    object.emplace_back(ideal.back().x(), ideal.back().y(), 1.0);
  }
  std::vector<cv::Point2d> cv_px;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), synth.k, dist, cv_px);
  std::vector<Eigen::Vector2d> px;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    px.push_back(camera->distort(ideal[i]));
    EXPECT_NEAR(px.back().x(), cv_px[i].x, 1e-9);
    EXPECT_NEAR(px.back().y(), cv_px[i].y, 1e-9);
  }
  const auto back = camera->undistort_normalised(px);
  for (std::size_t i = 0; i < ideal.size(); ++i) EXPECT_LT((back[i] - ideal[i]).norm(), 1e-10);
}

TEST(CameraModel, HandlesSkew) {
  cv::Mat k = (cv::Mat_<double>(3, 3) << 832.5, 0.2, 304, 0, 832.5, 206, 0, 0, 1);
  const auto camera = CameraModel::create(k, cv::Mat());
  ASSERT_TRUE(camera.ok());
  const Eigen::Vector2d ideal(0.2, -0.3);
  const Eigen::Vector2d px = camera->distort(ideal);
  EXPECT_NEAR(px.x(), 832.5 * 0.2 + 0.2 * -0.3 + 304, 1e-12);
  EXPECT_LT((camera->undistort_normalised(std::vector{px})[0] - ideal).norm(), 1e-14);
}

TEST(CameraModel, RejectsBadCalibrations) {
  const cv::Mat good = (cv::Mat_<double>(3, 3) << 900, 0, 320, 0, 900, 240, 0, 0, 1);
  EXPECT_FALSE(CameraModel::create(cv::Mat::eye(2, 2, CV_64F), cv::Mat()).ok());
  cv::Mat nan = good.clone();
  nan.at<double>(0, 0) = std::nan("");
  EXPECT_FALSE(CameraModel::create(nan, cv::Mat()).ok());
  cv::Mat negative = good.clone();
  negative.at<double>(1, 1) = -900;
  EXPECT_FALSE(CameraModel::create(negative, cv::Mat()).ok());
  EXPECT_FALSE(CameraModel::create(good, cv::Mat::zeros(1, 3, CV_64F)).ok());
  EXPECT_FALSE(CameraModel::create(good, cv::Mat::zeros(1, 14, CV_64F)).ok());
  EXPECT_TRUE(CameraModel::create(good, cv::Mat::zeros(1, 8, CV_64F)).ok());
}

}  // namespace
}  // namespace vg::pose6
