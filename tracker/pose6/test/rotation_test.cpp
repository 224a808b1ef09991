#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "vg/pose6/pose.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d ry(double a) {  // the standard one (the thesis prints its transpose)
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

TEST(Euler, ComposesRxRyRzInThatOrder) {
  const Eigen::Vector3d a(0.3, -0.7, 1.1);
  EXPECT_LT((rotation_from_euler_xyz(a) - rx(a.x()) * ry(a.y()) * rz(a.z())).norm(), 1e-14);
  // rx = +90 deg turns the device y axis onto the camera z axis.
  EXPECT_LT((rotation_from_euler_xyz({kPi / 2, 0, 0}) * Eigen::Vector3d::UnitY() -
             Eigen::Vector3d::UnitZ())
                .norm(),
            1e-15);
}

TEST(Euler, RoundTripsOverTheWholeRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> any(-kPi + 1e-6, kPi);
  std::uniform_real_distribution<double> half(-kPi / 2 + 1e-6, kPi / 2 - 1e-6);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a(any(rng), half(rng), any(rng));
    const Eigen::Vector3d back = euler_xyz_from_rotation(rotation_from_euler_xyz(a));
    EXPECT_LT((back - a).norm(), 1e-9) << a.transpose();
  }
}

TEST(Euler, GimbalLockGivesFiniteAnglesThatRebuildTheRotation) {
  for (double b : {kPi / 2, -kPi / 2}) {
    for (double a : {-2.0, 0.0, 0.4, 3.0}) {
      for (double c : {-1.0, 0.0, 0.9}) {
        const Eigen::Matrix3d r = rotation_from_euler_xyz({a, b, c});
        const Eigen::Vector3d e = euler_xyz_from_rotation(r);
        ASSERT_TRUE(e.allFinite());
        EXPECT_DOUBLE_EQ(e.z(), 0.0);
        EXPECT_NEAR(e.y(), b, 1e-7);
        EXPECT_LT((rotation_from_euler_xyz(e) - r).norm(), 1e-7);
      }
    }
  }
  // Slightly past +1 from rounding: still finite.
  Eigen::Matrix3d r = rotation_from_euler_xyz({0.2, kPi / 2, 0});
  r(0, 2) = 1.0 + 1e-15;
  EXPECT_TRUE(euler_xyz_from_rotation(r).allFinite());
}

TEST(Quaternion, RoundTripsWithNonNegativeW) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Eigen::Matrix3d r = q.toRotationMatrix();
    const auto wxyz = quaternion_wxyz_from_rotation(r);
    EXPECT_GE(wxyz[0], 0.0);
    EXPECT_NEAR(std::hypot(std::hypot(wxyz[0], wxyz[1]), std::hypot(wxyz[2], wxyz[3])), 1.0, 1e-12);
    EXPECT_LT((rotation_from_quaternion_wxyz(wxyz) - r).norm(), 1e-12);
  }
  // 90 deg about x: (cos 45, sin 45, 0, 0).
  const auto q = quaternion_wxyz_from_rotation(rx(kPi / 2));
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q[1], std::sqrt(0.5), 1e-15);
}

TEST(NearestRotation, ProjectsNoisyAndReflectedMatrices) {
  Eigen::Matrix3d m = rotation_from_euler_xyz({0.1, 0.2, 0.3});
  m(0, 1) += 0.01;
  m(2, 2) *= 1.02;
  const Eigen::Matrix3d r = nearest_rotation(m);
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_LT(rotation_angle_between(r, rotation_from_euler_xyz({0.1, 0.2, 0.3})), 0.02);
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1;
  EXPECT_NEAR(nearest_rotation(reflection).determinant(), 1.0, 1e-14);
}

TEST(MakePose, RefusesNanNonRotationAndBehindCamera) {
  const Eigen::Matrix3d r = rotation_from_euler_xyz({0.1, 0.2, 0.3});
  const auto ok = make_pose(r, {0.01, 0.02, 0.3});
  ASSERT_TRUE(ok.ok());
  EXPECT_LT((rotation_from_euler_xyz(ok->euler_deg * kPi / 180.0) - r).norm(), 1e-12);
  EXPECT_FALSE(make_pose(r, {0.0, 0.0, -0.3}).ok());
  EXPECT_FALSE(make_pose(r, {std::nan(""), 0.0, 0.3}).ok());
  EXPECT_FALSE(make_pose(2.0 * r, {0.0, 0.0, 0.3}).ok());
}

}  // namespace
}  // namespace vg::pose6
