// The closed-form pieces of the calibrated pose, each against an independent reference:
// our IPPE against cv::solvePnPGeneric(SOLVEPNP_IPPE), the analytic projection Jacobian
// against central differences, the Newton undistortion against cv::undistortPoints.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "synthetic_views.hpp"
#include "vg/pose6/camera_model.hpp"
#include "vg/pose6/ippe.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Eigen::Vector2d> normalised_view(const Correspondences& c,
                                             const testing::SyntheticCamera& cam) {
  const CameraModel model = CameraModel::create(cam.k, cam.dist).value();
  return model.undistort_normalised(c.image);
}

TEST(Ippe, BothSolutionsMatchOpenCvs) {
  const auto cam = testing::SyntheticCamera::thesis(-0.2);
  std::mt19937 rng(4);
  int compared = 0;
  for (double z : {0.25, 0.5, 1.0}) {
    for (const auto& p : testing::protocol_poses(cam, z, 20)) {
      const Correspondences c = testing::pattern_view(cam, p.rotation, p.translation, 0, rng);
      const auto ideal = normalised_view(c, cam);
      const auto ours = ippe_planar_pose(c.model, ideal);
      ASSERT_TRUE(ours.ok()) << ours.error();
      ASSERT_EQ(ours->count, 2);
      std::vector<cv::Point3d> object;
      std::vector<cv::Point2d> image;
      for (std::size_t i = 0; i < c.model.size(); ++i) {
        object.emplace_back(c.model[i].x(), c.model[i].y(), 0);
        image.emplace_back(ideal[i].x(), ideal[i].y());
      }
      std::vector<cv::Vec3d> rvecs, tvecs;
      cv::solvePnPGeneric(object, image, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvecs, tvecs,
                          false, cv::SOLVEPNP_IPPE);
      ASSERT_EQ(rvecs.size(), 2u);
      // Noise-free: one of ours is the truth, exactly; each of OpenCV's has a twin in ours.
      const auto& best = ours->pose[0];
      const auto& other = ours->pose[1];
      const double e0 = rotation_angle_between(best.rotation, p.rotation);
      const double e1 = rotation_angle_between(other.rotation, p.rotation);
      const auto& truth = e0 < e1 ? best : other;
      EXPECT_LT(std::min(e0, e1) / kDeg, 1e-7);
      EXPECT_LT((truth.translation - p.translation).norm(), 1e-9);
      for (std::size_t k = 0; k < 2; ++k) {
        const Eigen::Vector3d rv(rvecs[k][0], rvecs[k][1], rvecs[k][2]);
        const Eigen::Matrix3d r = rotation_from_rotation_vector(rv);
        const double d = std::min(rotation_angle_between(r, best.rotation),
                                  rotation_angle_between(r, other.rotation));
        EXPECT_LT(d / kDeg, 1e-6);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 75);
}

TEST(Ippe, NoisyPointsStayNearOpenCvs) {
  const auto cam = testing::SyntheticCamera::thesis(0.0);
  std::mt19937 rng(5);
  for (const auto& p : testing::protocol_poses(cam, 0.3, 20)) {
    const Correspondences c = testing::pattern_view(cam, p.rotation, p.translation, 0.2, rng);
    const auto ideal = normalised_view(c, cam);
    const auto ours = ippe_planar_pose(c.model, ideal);
    ASSERT_TRUE(ours.ok()) << ours.error();
    const double e = std::min(rotation_angle_between(ours->pose[0].rotation, p.rotation),
                              rotation_angle_between(ours->pose[1].rotation, p.rotation));
    EXPECT_LT(e / kDeg, 1.5);  // an initial pose, refined afterwards
  }
}

TEST(Ippe, RefusesDegenerateInput) {
  const std::vector<Eigen::Vector2d> line{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  const std::vector<Eigen::Vector2d> image{{0, 0}, {0.1, 0}, {0.2, 0}, {0.3, 0}};
  EXPECT_FALSE(ippe_planar_pose(line, image).ok());
  const std::vector<Eigen::Vector2d> same(4, Eigen::Vector2d(0.1, 0.1));
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(ippe_planar_pose(square, same).ok());
  EXPECT_FALSE(ippe_planar_pose(std::span(square).first(3), std::span(same).first(3)).ok());
}

TEST(CameraModelJacobian, MatchesCentralDifferences) {
  cv::Mat k = (cv::Mat_<double>(3, 3) << 900, 0.7, 321, 0, 905, 238, 0, 0, 1);
  cv::Mat dist = (cv::Mat_<double>(1, 8) << -0.21, 0.09, 0.002, -0.001, 0.01, 0.02, 0.003, 0.001);
  const CameraModel cam = CameraModel::create(k, dist).value();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.05, -0.03, 0.3), Eigen::Vector3d(-0.1, 0.08, 0.4),
                                  Eigen::Vector3d(0.0, 0.0, 1.0)}) {
    Eigen::Matrix<double, 2, 3> j;
    const Eigen::Vector2d px = cam.project(p, j);
    EXPECT_LT((px - cam.project(p)).norm(), 1e-12);
    for (int a = 0; a < 3; ++a) {
      const double h = 1e-6;
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * h;
      const Eigen::Vector2d numeric = (cam.project(p + e) - cam.project(p - e)) / (2 * h);
      EXPECT_LT((numeric - j.col(a)).norm(), 1e-5 * j.norm()) << "axis " << a;
    }
  }
}

TEST(CameraModelUndistort, NewtonMatchesOpenCv) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  const CameraModel cam = CameraModel::create(synth.k, synth.dist).value();
  std::vector<Eigen::Vector2d> px;
  for (double u = -0.5; u < 640; u += 63.7)
    for (double v = -0.5; v < 480; v += 47.9) px.emplace_back(u, v);
  std::vector<Eigen::Vector2d> ours(px.size());
  cam.undistort_normalised(px, ours);
  std::vector<cv::Point2d> in, out;
  for (const auto& p : px) in.emplace_back(p.x(), p.y());
  cv::undistortPoints(in, out, synth.k, synth.dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
  for (std::size_t i = 0; i < px.size(); ++i) {
    EXPECT_NEAR(ours[i].x(), out[i].x, 1e-10);
    EXPECT_NEAR(ours[i].y(), out[i].y, 1e-10);
    // And it is the inverse of the forward model.
    EXPECT_LT((cam.distort(ours[i]) - px[i]).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace vg::pose6
