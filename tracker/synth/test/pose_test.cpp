#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "vg/synth/pose.hpp"

namespace vg::synth {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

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
