// calibrate_extrinsics on exact and noisy projections of a device moved in front of three
// cameras: the rig is recovered, too little overlap is refused with the counts, the robust
// mean ignores a wild single-view pose.
#include "vg/calib/extrinsics.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace vg::calib {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

RigidPose pose(double rx, double ry, double rz, Eigen::Vector3d t) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rx * kDeg, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(ry * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rz * kDeg, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return {r, t};
}

RigidPose inverse(const RigidPose& p) {
  return {p.rotation.transpose(), -(p.rotation.transpose() * p.translation)};
}
RigidPose compose(const RigidPose& a, const RigidPose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// Three cameras (camera 0's frame), a device moving through their common view; each view's
// points projected exactly plus gaussian noise of `noise` (normalised), and its single-view
// pose perturbed by about 1 mm and 0.2 degrees (what one camera gets along its line of sight).
std::vector<CameraViews> simulate(int frames, double noise, unsigned seed,
                                  std::vector<RigidPose>& rig) {
  rig = {RigidPose{}, pose(0, -35, 2, {0.35, 0.01, 0.12}), pose(5, 30, -1, {-0.33, -0.04, 0.15})};
  const std::vector<Eigen::Vector3d> model{
      {-0.04, -0.03, 0}, {0.04, -0.03, 0}, {0.04, 0.03, 0}, {-0.04, 0.03, 0}, {-0.025, -0.018, 0}};
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::vector<CameraViews> cams(3);
  for (int k = 0; k < 3; ++k) cams[static_cast<std::size_t>(k)].id = "cam" + std::to_string(k);
  for (int f = 0; f < frames; ++f) {
    const double s = 2 * std::numbers::pi * f / frames;
    const RigidPose dev0 =
        pose(15 * std::sin(2 * s), 15 * std::sin(s), 20 * std::cos(3 * s),
             {0.06 * std::sin(s), 0.04 * std::cos(2 * s), 0.6 + 0.05 * std::sin(s)});
    for (std::size_t k = 0; k < 3; ++k) {
      const RigidPose devk = compose(inverse(rig[k]), dev0);
      CameraView v;
      v.capture_ns = 1'000'000'000 + f * 16'666'667LL + (k == 2 ? 300'000 : 0);
      for (const auto& m : model) {
        const Eigen::Vector3d p = devk.rotation * m + devk.translation;
        v.points.push_back({m, p.head<2>() / p.z() + noise * Eigen::Vector2d(n(rng), n(rng)),
                            std::max(noise, 1e-6)});
      }
      RigidPose noisy = devk;
      noisy.translation += 0.001 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      noisy.rotation =
          Eigen::AngleAxisd(0.2 * kDeg * n(rng), Eigen::Vector3d::UnitY()) * noisy.rotation;
      v.device_pose = noisy;
      cams[k].views.push_back(v);
    }
  }
  return cams;
}

double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

TEST(Extrinsics, ExactProjectionsGiveTheRigBack) {
  std::vector<RigidPose> truth;
  const auto cams = simulate(120, 0.0, 1, truth);
  const ExtrinsicsResult r = calibrate_extrinsics(cams);
  ASSERT_EQ(r.cameras.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT((r.cameras[k].pose.translation - truth[k].translation).norm(), 1e-7) << k;
    EXPECT_LT(angle_deg(r.cameras[k].pose.rotation, truth[k].rotation), 1e-5) << k;
    EXPECT_EQ(r.cameras[k].shared_instants, 120);
  }
  EXPECT_LT(r.final_rms_sigma, 1e-3);                       // sigma 1e-6: residuals far below it
  EXPECT_GT(r.initial_rms_sigma, 100 * r.final_rms_sigma);  // the adjustment did the work
}

TEST(Extrinsics, NoisyProjectionsGiveTheRigWithinTheirNoise) {
  std::vector<RigidPose> truth;
  // 5e-5 normalised: 0.05 px at a focal of 1000 px, the centroid's sigma.
  const auto cams = simulate(300, 5e-5, 2, truth);
  const ExtrinsicsResult r = calibrate_extrinsics(cams);
  double worst_mm = 0, worst_deg = 0;
  for (std::size_t k = 1; k < 3; ++k) {
    worst_mm =
        std::max(worst_mm, 1000 * (r.cameras[k].pose.translation - truth[k].translation).norm());
    worst_deg = std::max(worst_deg, angle_deg(r.cameras[k].pose.rotation, truth[k].rotation));
  }
  std::printf(
      "extrinsics, 0.05 px noise, 150 of 300 instants: worst %.3f mm, %.4f deg, RMS %.3f sigma\n",
      worst_mm, worst_deg, r.final_rms_sigma);
  // Residuals of the noise once the fit took its unknowns: RMS sqrt((N - P) / N) sigma, N
  // residuals (150 instants x 3 cameras x 5 points x 2), P unknowns (150 x 6 + 2 x 6).
  const double n = 150.0 * 3 * 5 * 2, p = 150.0 * 6 + 12;
  EXPECT_NEAR(r.final_rms_sigma, std::sqrt((n - p) / n), 0.03);
  EXPECT_LT(worst_mm, 0.5);
  EXPECT_LT(worst_deg, 0.02);
  EXPECT_EQ(r.instants, 150);  // max_instants
}

TEST(Extrinsics, TooLittleOverlapIsRefusedWithTheCounts) {
  std::vector<RigidPose> truth;
  auto cams = simulate(60, 0.0, 3, truth);
  for (std::size_t i = 12; i < cams[2].views.size(); ++i) cams[2].views[i].device_pose.reset();
  try {
    (void)calibrate_extrinsics(cams);
    FAIL() << "a camera sharing 12 instants was accepted";
  } catch (const ExtrinsicsError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("camera cam2 sees the device at the same time as cam0 at 12 "
                                     "instants, 20 needed"));
  }
  // Stamps further apart than the gap are not one instant.
  cams = simulate(60, 0.0, 3, truth);
  ExtrinsicsOptions strict;
  strict.max_stamp_gap_ns = 100'000;  // cam2's stamps are 0.3 ms late
  EXPECT_THROW((void)calibrate_extrinsics(cams, strict), ExtrinsicsError);
  EXPECT_THROW((void)calibrate_extrinsics({cams[0]}), ExtrinsicsError);
}

TEST(Extrinsics, RobustMeanIgnoresAWildPose) {
  std::vector<RigidPose> poses(9, pose(10, 20, 30, {0.1, 0.2, 0.3}));
  for (std::size_t i = 0; i < poses.size(); ++i)
    poses[i].translation.x() += 1e-4 * static_cast<double>(i % 3);
  poses.push_back(pose(40, -20, 90, {1, 2, 3}));
  const RigidPose m = robust_mean(poses);
  EXPECT_LT(angle_deg(m.rotation, poses[0].rotation), 1e-9);
  EXPECT_NEAR(m.translation.x(), 0.1001, 1e-9);
  EXPECT_NEAR(m.translation.z(), 0.3, 1e-12);
}

}  // namespace
}  // namespace vg::calib
