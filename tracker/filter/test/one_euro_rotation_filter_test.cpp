#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "vg/filter/one_euro_filter.hpp"
#include "vg/filter/one_euro_rotation_filter.hpp"

namespace vg::filter {
namespace {

constexpr Nanos kPeriod = 16'666'667;
constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

TEST(RotationMaps, ExpInvertsLogAndLogIgnoresTheSign) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d v = log_map(q);
    EXPECT_LE(v.norm(), kPi + 1e-12);
    EXPECT_LT(exp_map(v).angularDistance(q), 1e-9);
    Eigen::Quaterniond minus = q;
    minus.coeffs() = -minus.coeffs();
    EXPECT_LT((log_map(minus) - v).norm(), 1e-9);
  }
  EXPECT_LT(log_map(Eigen::Quaterniond::Identity()).norm(), 1e-15);
  EXPECT_LT((log_map(about({0, 0, 1}, 1e-9)) - Eigen::Vector3d(0, 0, 1e-9)).norm(), 1e-20);
}

// About a fixed axis the manifold filter is exactly the scalar filter on the angle, here on
// a noisy swing through 90 deg of pitch (where Euler angles are singular) and past 180 deg.
TEST(OneEuroRotation, AboutAFixedAxisEqualsTheScalarFilterOnTheAngle) {
  const OneEuroParams p{0.5, 2.0, 1.0};
  OneEuroRotationFilter rotation(p);
  OneEuroScalarFilter scalar(p);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector3d axis(0, 1, 0);
  for (int i = 0; i < 400; ++i) {
    const double angle = 0.02 * i + 0.5 * std::sin(0.04 * i) + noise(rng);  // 0 .. ~8 rad
    Eigen::Quaterniond q = about(axis, angle);
    if (i % 3 == 0) q.coeffs() = -q.coeffs();  // the same rotation, other sign
    const Eigen::Quaterniond out = rotation.filter(q, i * kPeriod);
    const double expected = scalar.filter(Eigen::Matrix<double, 1, 1>(angle), i * kPeriod)(0);
    EXPECT_LT(out.angularDistance(about(axis, expected)), 1e-9) << i;
  }
}

TEST(OneEuroRotation, ReducesJitterOfAStaticOrientation) {
  OneEuroRotationFilter f({0.3, 8.0, 1.0});
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.001);  // rad per axis
  const Eigen::Quaterniond truth = about({1, 1, 0}, 0.7);
  double raw2 = 0, filtered2 = 0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Quaterniond q = exp_map({noise(rng), noise(rng), noise(rng)}) * truth;
    const Eigen::Quaterniond out = f.filter(q, i * kPeriod);
    if (i > 300) {
      raw2 += std::pow(q.angularDistance(truth), 2);
      filtered2 += std::pow(out.angularDistance(truth), 2);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(filtered2 / n), 0.25 * std::sqrt(raw2 / n));
}

TEST(OneEuroRotation, FollowsAConstantRotationWithSmallLag) {
  OneEuroRotationFilter f({0.3, 8.0, 1.0});
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1, 0.3).normalized();
  const double rate = kPi / 2;  // 90 deg/s
  double lag = 0;
  for (int i = 0; i < 120; ++i) {
    const Eigen::Quaterniond q = about(axis, rate * i / 60.0);
    lag = f.filter(q, i * kPeriod).angularDistance(q);
  }
  EXPECT_LT(lag, 2.0 * kPi / 180);
  EXPECT_LT((f.angular_velocity() - rate * axis).norm(), 0.01 * rate);
}

}  // namespace
}  // namespace vg::filter
