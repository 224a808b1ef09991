// IPPE, the calibrated pose's closed form, against an independent reference:
// cv::solvePnPGeneric(SOLVEPNP_IPPE). (The camera model's Jacobian and Newton undistortion
// are tested in tracker/camera/test.)
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "synthetic_views.hpp"
#include "vg/pose6/ippe.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Eigen::Vector2d> normalised_view(const Correspondences& c,
                                             const testing::SyntheticCamera& cam) {
  return cam.model().undistort_normalised(c.image);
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

}  // namespace
}  // namespace vg::pose6
