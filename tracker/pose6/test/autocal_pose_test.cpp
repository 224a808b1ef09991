#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(AutocalPose, RecoversFocalRotationAndTranslationOnAPerfectLens) {
  const auto synth = testing::SyntheticCamera::thesis(0.0);
  AutocalPoseSolver solver(AutocalPoseSolver::options_for_image(640, 480));
  std::mt19937 rng(1);
  for (const auto& p : testing::protocol_poses(synth, 0.3, 20)) {
    const auto pose =
        solver.solve(testing::pattern_view(synth, p.rotation, p.translation, 0, rng, false));
    ASSERT_TRUE(pose.ok()) << pose.error();
    EXPECT_LT((pose->position_m - p.translation).norm(), 1e-9);
    EXPECT_LT(rotation_angle_between(pose->rotation, p.rotation), 1e-9);
    EXPECT_LT(pose->reprojection_rms_px, 1e-6);
  }
  EXPECT_NEAR(solver.focal().estimate()->fu, synth.focal_px(), 1e-6);
}

TEST(AutocalPose, WithNoiseWithinTwoMillimetresAndTwoDegreesOnceConverged) {
  const auto synth = testing::SyntheticCamera::thesis(0.0);
  AutocalPoseSolver solver(AutocalPoseSolver::options_for_image(640, 480));
  std::mt19937 rng(2);
  double worst_mm = 0, worst_deg = 0;
  for (int pass = 0; pass < 2; ++pass) {  // the first pass lets the focal estimate converge
    for (double z : {0.25, 0.30, 0.35}) {
      for (const auto& p : testing::protocol_poses(synth, z, 20)) {
        const auto pose =
            solver.solve(testing::pattern_view(synth, p.rotation, p.translation, 0.05, rng));
        ASSERT_TRUE(pose.ok()) << pose.error();
        if (pass == 1) {
          worst_mm = std::max(worst_mm, (pose->position_m - p.translation).norm() * 1e3);
          worst_deg =
              std::max(worst_deg, rotation_angle_between(pose->rotation, p.rotation) / kDeg);
        }
      }
    }
  }
  const double f_error = std::abs(solver.focal().estimate()->fu / synth.focal_px() - 1);
  std::printf("autocal, perfect lens, 0.05 px: worst %.3f mm %.3f deg, focal error %.3f%%\n",
              worst_mm, worst_deg, 100 * f_error);
  EXPECT_TRUE(solver.focal().convergence().converged);
  EXPECT_LT(worst_mm, 2.0);
  EXPECT_LT(worst_deg, 2.0);
}

TEST(AutocalPose, FrontoParallelFirstFrameGivesNoPoseUntilATiltedOne) {
  const auto synth = testing::SyntheticCamera::thesis(0.0);
  AutocalPoseSolver solver(AutocalPoseSolver::options_for_image(640, 480));
  std::mt19937 rng(3);
  const Eigen::Vector3d t(0.0, 0.0, 0.3);
  const auto frontal =
      solver.solve(testing::pattern_view(synth, Eigen::Matrix3d::Identity(), t, 0.05, rng));
  ASSERT_FALSE(frontal.ok());
  EXPECT_NE(frontal.error().find("fronto-parallel"), std::string::npos) << frontal.error();
  const Eigen::Matrix3d tilted = rotation_from_euler_xyz({25 * kDeg, 10 * kDeg, 0});
  EXPECT_TRUE(solver.solve(testing::pattern_view(synth, tilted, t, 0.05, rng)).ok());
  // Once the focal length is known, a frontal frame has a pose (it is not learnt from).
  const auto again =
      solver.solve(testing::pattern_view(synth, Eigen::Matrix3d::Identity(), t, 0.05, rng));
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_FALSE(solver.last_focal_verdict().accepted);
  EXPECT_LT((again->position_m - t).norm(), 0.005);
}

TEST(AutocalPose, DegenerateCornersAreRefused) {
  AutocalPoseSolver solver(AutocalPoseSolver::options_for_image(640, 480));
  Correspondences c;
  c.model = {{-0.04, -0.03}, {0.04, -0.03}, {0.04, 0.03}, {-0.04, 0.03}};
  c.image = {{100, 100}, {200, 100}, {300, 100}, {100, 200}};
  EXPECT_FALSE(solver.solve(c).ok());
}

}  // namespace
}  // namespace vg::pose6
