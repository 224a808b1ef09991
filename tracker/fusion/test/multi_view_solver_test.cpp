// The multi-view solve: exact points give the exact pose from one to four cameras; with noise
// two cameras 75 degrees apart cut the error along each camera's line of sight; a wrong rig
// shows as a residual far above the points' sigma; too few points or a point behind a camera
// give no pose.
#include <gtest/gtest.h>

#include <algorithm>

#include "fusion_scene.hpp"

namespace vg::fusion {
namespace {

using test::camera_around;
using test::compose;
using test::inverse;
using test::pose;
using test::project;

const Eigen::Vector3d kCentre(0, 0, 0.7);

std::vector<RigidPose> rig(int cameras, double spread_deg) {
  std::vector<RigidPose> out;
  for (int k = 0; k < cameras; ++k) {
    const double yaw = cameras == 1 ? 0 : -spread_deg / 2 + spread_deg * k / (cameras - 1);
    out.push_back(camera_around(kCentre, 0.7, yaw));
  }
  return out;
}

std::vector<View> views_of(const std::vector<RigidPose>& cams, const RigidPose& device,
                           double noise_px, std::mt19937& rng) {
  std::vector<View> out;
  for (const auto& c : cams) out.push_back({c, project(c, device, noise_px, 0.05, rng)});
  return out;
}

TEST(MultiViewSolver, ExactPointsGiveTheExactPoseFromOneToFourCameras) {
  std::mt19937 rng(1);
  const RigidPose device = pose(12, -20, 35, kCentre + Eigen::Vector3d(0.03, -0.02, 0.05));
  const RigidPose start = compose(pose(3, -2, 4, {0.01, -0.008, 0.02}), device);
  for (int n = 1; n <= 4; ++n) {
    const SolveResult s = solve_device_pose(views_of(rig(n, 80), device, 0, rng), start);
    ASSERT_TRUE(s.ok) << n;
    EXPECT_EQ(s.points, 5 * n);
    EXPECT_LT((s.world_from_device.translation - device.translation).norm(), 1e-9) << n;
    EXPECT_LT(test::angle_deg(s.world_from_device.rotation, device.rotation), 1e-7) << n;
    EXPECT_LT(s.rms_sigma, 1e-4) << n;
    EXPECT_LT(s.final_cost, s.initial_cost);
  }
}

// The error of `p` along the camera's line of sight to the device (its optical axis through
// the device, near enough) and across it.
double along(const RigidPose& cam, const RigidPose& device, const Eigen::Vector3d& p) {
  const Eigen::Vector3d los = (device.translation - cam.translation).normalized();
  return std::abs(los.dot(p - device.translation));
}

TEST(MultiViewSolver, TwoCamerasSeventyFiveDegreesApartCutTheErrorAlongTheLineOfSight) {
  std::mt19937 rng(7);
  const std::vector<RigidPose> cams = rig(2, 75);
  double worst_single = 0, worst_fused = 0, worst_single_deg = 0, worst_fused_deg = 0;
  double sum_rms = 0;
  const int trials = 300;
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < trials; ++i) {
    const RigidPose device =
        pose(15 * u(rng), 15 * u(rng), 180 * u(rng),
             kCentre + Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)));
    const std::vector<View> views = views_of(cams, device, 0.05, rng);
    for (std::size_t k = 0; k < 2; ++k) {
      const SolveResult one = solve_device_pose({views[k]}, device);
      ASSERT_TRUE(one.ok);
      // The better single camera's error along its own line of sight.
      worst_single =
          std::max(worst_single, along(cams[k], device, one.world_from_device.translation));
      worst_single_deg = std::max(worst_single_deg,
                                  test::angle_deg(one.world_from_device.rotation, device.rotation));
    }
    const SolveResult both = solve_device_pose(views, device);
    ASSERT_TRUE(both.ok);
    sum_rms += both.rms_sigma;
    for (std::size_t k = 0; k < 2; ++k)
      worst_fused =
          std::max(worst_fused, along(cams[k], device, both.world_from_device.translation));
    worst_fused_deg = std::max(worst_fused_deg,
                               test::angle_deg(both.world_from_device.rotation, device.rotation));
  }
  std::printf(
      "worst along a line of sight: single %.4f mm, fused %.4f mm (%.2fx); angle single "
      "%.4f deg, fused %.4f deg; fused RMS %.2f sigma\n",
      1e3 * worst_single, 1e3 * worst_fused, worst_single / worst_fused, worst_single_deg,
      worst_fused_deg, sum_rms / trials);
  EXPECT_LT(worst_fused, worst_single / 3);
  EXPECT_LT(worst_fused_deg, worst_single_deg);
  // Noise of the points' sigma (0.05 px): RMS near 1 (6 unknowns in 20 equations: sqrt(14/20)).
  EXPECT_GT(sum_rms / trials, 0.7);
  EXPECT_LT(sum_rms / trials, 1.0);
}

TEST(MultiViewSolver, AWrongRigShowsAsAResidualFarAboveThePointsSigma) {
  std::mt19937 rng(3);
  std::vector<RigidPose> cams = rig(2, 75);
  const RigidPose device = pose(5, 10, 20, kCentre);
  const std::vector<View> right = views_of(cams, device, 0.05, rng);
  std::vector<View> wrong = right;
  // The second camera believed 1 degree off about its vertical axis, 5 mm aside.
  wrong[1].world_from_camera = compose(cams[1], pose(0, 1, 0, {0.005, 0, 0}));
  const SolveResult ok = solve_device_pose(right, device);
  const SolveResult bad = solve_device_pose(wrong, device);
  ASSERT_TRUE(ok.ok);
  ASSERT_TRUE(bad.ok);
  EXPECT_LT(ok.rms_sigma, 2.0);
  EXPECT_GT(bad.rms_sigma, 8.0);
  EXPECT_GT((bad.world_from_device.translation - device.translation).norm(), 1e-3);
}

TEST(MultiViewSolver, TooFewPointsOrAPointBehindACameraGiveNoPose) {
  std::mt19937 rng(4);
  const std::vector<RigidPose> cams = rig(2, 75);
  const RigidPose device = pose(0, 0, 0, kCentre);
  std::vector<View> two = views_of(cams, device, 0, rng);
  two[0].points.resize(1);
  two[1].points.resize(1);
  EXPECT_FALSE(solve_device_pose(two, device).ok);
  EXPECT_FALSE(solve_device_pose({}, device).ok);
  // Started behind the first camera.
  const RigidPose behind = compose(cams[0], pose(0, 0, 0, {0, 0, -0.5}));
  const SolveResult s = solve_device_pose(views_of(cams, device, 0, rng), behind);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.world_from_device.translation, behind.translation);  // untouched
}

}  // namespace
}  // namespace vg::fusion
