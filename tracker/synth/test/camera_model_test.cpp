#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "vg/synth/camera_model.hpp"
#include "vg/synth/pose.hpp"

namespace vg::synth {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Eigen::Vector3d> sample_points() {
  std::vector<Eigen::Vector3d> pts;
  for (double x : {-0.3, -0.1, 0.0, 0.12, 0.35})
    for (double y : {-0.25, -0.05, 0.0, 0.2})
      for (double z : {0.4, 1.0, 2.5}) pts.emplace_back(x, y, z);
  return pts;
}

void expect_matches_opencv(const CameraModel& camera) {
  std::vector<cv::Point3d> object;
  for (const auto& p : sample_points()) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> expected;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.camera_matrix,
                    camera.distortion, expected);
  const auto pts = sample_points();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto uv = camera.project(pts[i]);
    ASSERT_TRUE(uv.has_value());
    EXPECT_NEAR(uv->x, expected[i].x, 1e-9);
    EXPECT_NEAR(uv->y, expected[i].y, 1e-9);
  }
}

TEST(CameraModel, HfovCameraHasCentredPrincipalPointAndThesisFocal) {
  const CameraModel c = camera_from_hfov(640, 480, 37.0 * kDeg);
  EXPECT_NEAR(c.fx(), 320.0 / std::tan(18.5 * kDeg), 1e-9);
  EXPECT_EQ(c.fx(), c.fy());
  EXPECT_EQ(c.cx(), 319.5);
  EXPECT_EQ(c.cy(), 239.5);
  EXPECT_NEAR(c.horizontal_fov_rad(), 37.0 * kDeg, 1e-12);
  const auto centre = c.project({0.0, 0.0, 1.0});
  ASSERT_TRUE(centre);
  EXPECT_EQ(centre->x, 319.5);
  EXPECT_EQ(centre->y, 239.5);
}

TEST(CameraModel, ProjectionMatchesOpenCvWithoutDistortion) {
  expect_matches_opencv(camera_from_hfov(640, 480, 37.0 * kDeg));
}

TEST(CameraModel, ProjectionMatchesOpenCvWithRadialAndTangentialDistortion) {
  CameraModel c;
  c.width = 800;
  c.height = 600;
  c.camera_matrix = cv::Matx33d(820.0, 0.0, 401.3, 0.0, 815.0, 297.8, 0.0, 0.0, 1.0);
  c.distortion = {-0.28, 0.09, 0.0012, -0.0008};
  expect_matches_opencv(c);
  c.distortion.push_back(-0.015);  // k3
  expect_matches_opencv(c);
}

TEST(CameraModel, UndistortPointsInvertsTheProjection) {
  CameraModel c = camera_from_hfov(640, 480, 50.0 * kDeg, {-0.2, 0.05, 0.001, 0.0015});
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point2d> normalised;
  for (const auto& p : sample_points()) {
    pixels.push_back(*c.project(p));
    normalised.emplace_back(p.x() / p.z(), p.y() / p.z());
  }
  std::vector<cv::Point2d> recovered;
  cv::undistortPoints(
      pixels, recovered, c.camera_matrix, c.distortion, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    EXPECT_NEAR(recovered[i].x, normalised[i].x, 1e-6);
    EXPECT_NEAR(recovered[i].y, normalised[i].y, 1e-6);
  }
}

TEST(CameraModel, PointsBehindTheLensDoNotProject) {
  const CameraModel c = camera_from_hfov(640, 480, 37.0 * kDeg);
  EXPECT_FALSE(c.project({0.0, 0.0, -1.0}));
  EXPECT_FALSE(c.project({0.0, 0.0, 0.0}));
  EXPECT_FALSE(c.project({NAN, 0.0, 1.0}));
  EXPECT_TRUE(c.in_frame({-0.5, -0.5}));
  EXPECT_FALSE(c.in_frame({639.5, 10.0}));
}

TEST(CameraModel, BadParametersAreRefused) {
  EXPECT_THROW(camera_from_hfov(640, 480, 0.0), std::invalid_argument);
  EXPECT_THROW(camera_from_hfov(640, 480, std::numbers::pi), std::invalid_argument);
  EXPECT_THROW(camera_from_hfov(0, 480, 1.0), std::invalid_argument);
  EXPECT_THROW(camera_from_hfov(640, 480, 1.0, {0.1, 0.2}), std::invalid_argument);
  CameraModel c;
  c.camera_matrix = cv::Matx33d(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(Pose, EulerFollowsRxRyRzAndRoundTrips) {
  const Pose p = Pose::from_euler_deg(20.0, -35.0, 70.0, {0.1, 0.2, 0.3});
  const auto e = p.euler_deg();
  EXPECT_NEAR(e[0], 20.0, 1e-9);
  EXPECT_NEAR(e[1], -35.0, 1e-9);
  EXPECT_NEAR(e[2], 70.0, 1e-9);
  // Standard right-handed rotation: Rz(90) takes x to y.
  const Pose rz = Pose::from_euler_deg(0, 0, 90, Eigen::Vector3d::Zero());
  EXPECT_TRUE(rz.apply({1, 0, 0}).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(-35 * kDeg, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(70 * kDeg, Eigen::Vector3d::UnitZ()))
                                       .toRotationMatrix();
  EXPECT_TRUE(p.R.isApprox(expected, 1e-12));
  const auto q = p.quaternion_wxyz();
  const Eigen::Quaterniond qq(q[0], q[1], q[2], q[3]);
  EXPECT_TRUE(qq.toRotationMatrix().isApprox(p.R, 1e-12));
  EXPECT_GE(q[0], 0.0);
}

}  // namespace
}  // namespace vg::synth
