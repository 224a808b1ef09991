// Jitter of a static device and lag in motion, on the reference scenario of docs/filter.md:
// the default pattern at 30 cm, RX = RY = RZ = 20 deg, the thesis camera (640x480, 37 deg)
// with a k1 = -0.2 lens, 0.05 px centroid noise, 60 Hz, calibrated pose; raw and through
// the One Euro filter with its documented defaults.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr Nanos kPeriod = 16'666'667;  // 60 Hz
constexpr double kNoisePx = 0.05;

filter::OneEuroPoseParams params_under_test() {
  filter::OneEuroPoseParams p;
  // VG_FILTER_TUNE="pos_min pos_beta rot_min rot_beta" overrides the defaults (tuning aid).
  if (const char* tune = std::getenv("VG_FILTER_TUNE")) {
    std::sscanf(tune, "%lf %lf %lf %lf", &p.position.min_cutoff_hz, &p.position.beta,
                &p.orientation.min_cutoff_hz, &p.orientation.beta);
  }
  return p;
}

CalibratedPoseSolver solver_for(const testing::SyntheticCamera& synth) {
  return CalibratedPoseSolver(synth.model());
}

filter::PoseSample to_sample(const Pose6& pose, Nanos stamp) {
  return {stamp, pose.position_m, Eigen::Quaterniond(pose.rotation)};
}

struct Spread {
  double rms{0};
  double peak_to_peak{0};  // largest distance between two samples along any axis
};

Spread spread(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : v) mean += x;
  mean /= static_cast<double>(v.size());
  Eigen::Vector3d lo = v.front(), hi = v.front();
  double sum2 = 0;
  for (const auto& x : v) {
    sum2 += (x - mean).squaredNorm();
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return {std::sqrt(sum2 / static_cast<double>(v.size())), (hi - lo).maxCoeff()};
}

TEST(FilterJitter, StaticDeviceRawAndFiltered) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  auto solver = solver_for(synth);
  filter::OneEuroPoseFilter one_euro(params_under_test());
  std::mt19937 rng(1);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({20 * kDeg, 20 * kDeg, 20 * kDeg});
  const Eigen::Vector3d t(0.02, 0.01, 0.30);
  std::vector<Eigen::Vector3d> raw_p, filt_p, raw_r, filt_r;
  for (int i = 0; i < 1800; ++i) {  // 30 s
    const auto pose = solver.solve(testing::pattern_view(synth, r, t, kNoisePx, rng));
    ASSERT_TRUE(pose.ok()) << pose.error();
    const auto out = one_euro.apply(to_sample(*pose, i * kPeriod));
    if (i < 300) continue;  // 5 s to settle from the first sample
    raw_p.push_back(pose->position_m * 1e3);
    filt_p.push_back(out.position_m * 1e3);
    raw_r.push_back(rotation_vector_from_rotation(r.transpose() * pose->rotation) / kDeg);
    filt_r.push_back(
        rotation_vector_from_rotation(r.transpose() * out.orientation.toRotationMatrix()) / kDeg);
  }
  const Spread rp = spread(raw_p), fp = spread(filt_p), rr = spread(raw_r), fr = spread(filt_r);
  std::printf(
      "jitter (RMS / peak-to-peak), static at 30 cm, 0.05 px:\n"
      "  position raw %.4f / %.4f mm, filtered %.4f / %.4f mm\n"
      "  rotation raw %.4f / %.4f deg, filtered %.4f / %.4f deg\n",
      rp.rms, rp.peak_to_peak, fp.rms, fp.peak_to_peak, rr.rms, rr.peak_to_peak, fr.rms,
      fr.peak_to_peak);
  EXPECT_LT(fp.rms, 0.01);
  EXPECT_LT(fr.rms, 0.01);
  EXPECT_LT(fp.rms, 0.3 * rp.rms);
}

TEST(FilterLag, MovingAtHalfAMetrePerSecond) {
  const auto params = params_under_test();
  // Steady state on a long noise-free ramp (the filter alone).
  filter::OneEuroPoseFilter ramp(params);
  double steady_lag_m = 0;
  for (int i = 0; i < 240; ++i) {
    const filter::PoseSample in{
        i * kPeriod, {0.5 * i / 60.0, 0, 0.3}, Eigen::Quaterniond::Identity()};
    steady_lag_m = in.position_m.x() - ramp.apply(in).position_m.x();
  }
  // Through the camera: 1 s at rest, then 0.5 m/s across the field of view at 30 cm.
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  auto solver = solver_for(synth);
  filter::OneEuroPoseFilter one_euro(params);
  filter::OneEuroPoseFilter rest_filter(params);
  std::mt19937 rng(2);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({20 * kDeg, 20 * kDeg, 20 * kDeg});
  double worst_lag_m = 0, end_lag_m = 0;
  for (int i = 0; i < 78; ++i) {
    const double x = i < 60 ? -0.07 : -0.07 + 0.5 * (i - 60) / 60.0;
    const Eigen::Vector3d t(x, 0.0, 0.3);
    const auto pose = solver.solve(testing::pattern_view(synth, r, t, kNoisePx, rng));
    ASSERT_TRUE(pose.ok()) << pose.error();
    const auto out = one_euro.apply(to_sample(*pose, i * kPeriod));
    if (i >= 60) {
      end_lag_m = x - out.position_m.x();
      worst_lag_m = std::max(worst_lag_m, end_lag_m);
    }
  }
  // Rotation at 90 deg/s about a fixed axis (the filter alone).
  filter::OneEuroPoseFilter spin(params);
  double angle_lag = 0;
  for (int i = 0; i < 240; ++i) {
    const Eigen::Quaterniond q(
        Eigen::AngleAxisd(0.5 * std::numbers::pi * i / 60.0, Eigen::Vector3d::UnitY()));
    angle_lag = spin.apply({i * kPeriod, {0, 0, 0.3}, q}).orientation.angularDistance(q);
  }
  std::printf(
      "lag at 0.5 m/s: steady state %.2f mm (%.1f ms); from rest through the camera: "
      "worst %.2f mm, after 0.3 s %.2f mm\nlag at 90 deg/s: %.2f deg (%.1f ms)\n",
      steady_lag_m * 1e3, steady_lag_m / 0.5 * 1e3, worst_lag_m * 1e3, end_lag_m * 1e3,
      angle_lag / kDeg, angle_lag / (0.5 * std::numbers::pi) * 1e3);
  EXPECT_LT(steady_lag_m, 0.003);
  EXPECT_LT(worst_lag_m, 0.02);
  EXPECT_LT(angle_lag / kDeg, 2.0);
}

}  // namespace
}  // namespace vg::pose6
