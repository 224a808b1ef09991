#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "vg/filter/one_euro_filter.hpp"

namespace vg::filter {
namespace {

constexpr Nanos kPeriod = 16'666'667;  // 60 Hz
constexpr double kDt = 1.0 / 60.0;

OneEuroScalarFilter::Vector v1(double x) { return OneEuroScalarFilter::Vector(x); }

TEST(OneEuro, FirstSamplePassesAndConstantStays) {
  OneEuroScalarFilter f({1.0, 0.5, 1.0});
  EXPECT_DOUBLE_EQ(f.filter(v1(3.0), 1000)(0), 3.0);
  for (int i = 1; i < 100; ++i) EXPECT_DOUBLE_EQ(f.filter(v1(3.0), 1000 + i * kPeriod)(0), 3.0);
}

TEST(OneEuro, WithoutBetaIsTheFirstOrderLowPass) {
  const double fc = 2.0;
  OneEuroScalarFilter f({fc, 0.0, 1.0});
  f.filter(v1(0.0), 0);
  const double alpha = 1.0 / (1.0 + 1.0 / (2 * std::numbers::pi * fc) / kDt);
  for (int n = 1; n <= 30; ++n) {
    const double y = f.filter(v1(1.0), n * kPeriod)(0);
    EXPECT_NEAR(y, 1.0 - std::pow(1.0 - alpha, n), 1e-6) << n;
  }
}

TEST(OneEuro, ReducesWhiteNoiseAsPredicted) {
  const double fc = 1.0;
  OneEuroScalarFilter f({fc, 0.0, 1.0});
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double alpha = smoothing_alpha(fc, kDt);
  double sum2 = 0;
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const double y = f.filter(v1(noise(rng)), i * kPeriod)(0);
    if (i > 500) {
      sum2 += y * y;
      ++n;
    }
  }
  const double expected = std::sqrt(alpha / (2 - alpha));
  EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.1 * expected);
}

double ramp_lag(const OneEuroParams& p, double speed) {
  OneEuroScalarFilter f(p);
  double lag = 0;
  for (int i = 0; i < 600; ++i)
    lag = speed * i * kDt - f.filter(v1(speed * i * kDt), i * kPeriod)(0);
  return lag;
}

TEST(OneEuro, BetaCutsTheLagInMotion) {
  const double fc = 1.0, speed = 0.5;
  const double alpha = smoothing_alpha(fc, kDt);
  // Steady-state lag of the discrete low-pass on a ramp: v dt (1 - alpha) / alpha.
  EXPECT_NEAR(ramp_lag({fc, 0.0, 1.0}, speed), speed * kDt * (1 - alpha) / alpha, 1e-6);
  const double adaptive = ramp_lag({fc, 100.0, 1.0}, speed);
  EXPECT_GT(adaptive, 0.0);
  EXPECT_LT(adaptive, 0.05 * ramp_lag({fc, 0.0, 1.0}, speed));
}

TEST(OneEuro, IgnoresNonIncreasingStampsAndRestartsAfterAGap) {
  OneEuroScalarFilter f({1.0, 0.3, 1.0}, 0.5);
  OneEuroScalarFilter reference({1.0, 0.3, 1.0}, 0.5);
  f.filter(v1(0.0), 0);
  reference.filter(v1(0.0), 0);
  const double y1 = f.filter(v1(1.0), kPeriod)(0);
  reference.filter(v1(1.0), kPeriod);
  EXPECT_DOUBLE_EQ(f.filter(v1(50.0), kPeriod)(0), y1);
  EXPECT_DOUBLE_EQ(f.filter(v1(50.0), 0)(0), y1);
  // The ignored samples left no trace.
  EXPECT_DOUBLE_EQ(f.filter(v1(1.5), 2 * kPeriod)(0), reference.filter(v1(1.5), 2 * kPeriod)(0));
  // One second later: a fresh start at the new value.
  EXPECT_DOUBLE_EQ(f.filter(v1(7.0), 2 * kPeriod + 1'000'000'000)(0), 7.0);
}

TEST(OneEuro, VectorKeepsTheDirectionOfMotion) {
  OneEuroVector3Filter f({1.0, 10.0, 1.0});
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, -2).normalized();
  for (int i = 0; i < 200; ++i) {
    const double s = 0.3 * std::sin(0.05 * i) + 0.001 * i * i;
    const Eigen::Vector3d y = f.filter(s * dir, i * kPeriod);
    EXPECT_LT((y - y.dot(dir) * dir).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace vg::filter
