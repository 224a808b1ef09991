#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CalibratedPoseSolver make_solver(const testing::SyntheticCamera& synth,
                                 CalibratedPoseOptions options = {}) {
  return CalibratedPoseSolver(synth.model(), options);
}

struct Errors {
  double position_mm{0};
  double angle_deg{0};
};

Errors errors(const Pose6& pose, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  return {(pose.position_m - t).norm() * 1e3, rotation_angle_between(pose.rotation, r) / kDeg};
}

TEST(CalibratedPose, ExactOnNoiseFreePointsWithBothInitialisations) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  std::mt19937 rng(1);
  for (PlanarInit init : {PlanarInit::Ippe, PlanarInit::OpenCvIppe, PlanarInit::Homography}) {
    auto solver = make_solver(synth, {.init = init});
    for (const auto& p : testing::protocol_poses(synth, 0.3, 20)) {
      const auto pose =
          solver.solve(testing::pattern_view(synth, p.rotation, p.translation, 0, rng));
      ASSERT_TRUE(pose.ok()) << pose.error();
      const auto e = errors(*pose, p.rotation, p.translation);
      EXPECT_LT(e.position_mm, 1e-6);
      EXPECT_LT(e.angle_deg, 1e-6);
      EXPECT_LT(pose->reprojection_rms_px, 1e-6);
      EXPECT_EQ(pose->points_used, 6);
    }
  }
}

// The protocol (25 positions x 3 depths around 30 cm, RX = RY = RZ = 20 deg) on a k1 = -0.2
// lens with 0.05 px centroid noise: worst errors far below 0.2 mm / 0.2 deg.
TEST(CalibratedPose, ProtocolOnDistortedLensWithNoise) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  struct Variant {
    const char* name;
    CalibratedPoseOptions options;
  };
  const Variant variants[] = {{"IPPE + LM", {}},
                              {"homography decomposition + LM", {.init = PlanarInit::Homography}},
                              {"IPPE + cv::solvePnPRefineLM", {.refinement = Refinement::OpenCv}},
                              {"IPPE alone", {.refinement = Refinement::None}}};
  for (const auto& variant : variants) {
    std::mt19937 rng(2);  // the same noisy frames for every variant
    auto solver = make_solver(synth, variant.options);
    Errors worst;
    double sum_p2 = 0, sum_a2 = 0;
    int n = 0;
    for (double z : {0.25, 0.30, 0.35}) {
      for (const auto& p : testing::protocol_poses(synth, z, 20)) {
        const auto pose =
            solver.solve(testing::pattern_view(synth, p.rotation, p.translation, 0.05, rng));
        ASSERT_TRUE(pose.ok()) << pose.error();
        const auto e = errors(*pose, p.rotation, p.translation);
        worst.position_mm = std::max(worst.position_mm, e.position_mm);
        worst.angle_deg = std::max(worst.angle_deg, e.angle_deg);
        sum_p2 += e.position_mm * e.position_mm;
        sum_a2 += e.angle_deg * e.angle_deg;
        ++n;
        EXPECT_LT(pose->reprojection_rms_px, 0.15);
      }
    }
    std::printf("calibrated (%s), k1=-0.2, 0.05 px: worst %.4f mm %.4f deg, RMS %.4f mm %.4f deg\n",
                variant.name, worst.position_mm, worst.angle_deg, std::sqrt(sum_p2 / n),
                std::sqrt(sum_a2 / n));
    EXPECT_LT(worst.position_mm, 0.2) << variant.name;
    EXPECT_LT(worst.angle_deg, 0.2) << variant.name;
  }
}

TEST(CalibratedPose, UsesCornersOnlyWhenInteriorLedsAreHidden) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  std::mt19937 rng(3);
  auto solver = make_solver(synth);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({20 * kDeg, 20 * kDeg, 20 * kDeg});
  const auto pose =
      solver.solve(testing::pattern_view(synth, r, {0.01, 0.0, 0.3}, 0.0, rng, false));
  ASSERT_TRUE(pose.ok()) << pose.error();
  EXPECT_EQ(pose->points_used, 4);
  EXPECT_LT(errors(*pose, r, {0.01, 0.0, 0.3}).position_mm, 1e-6);
}

// At 1.5 m with a small tilt the planar pose has two distinct solutions (mirror tilts)
// that reproject almost equally well, and the best-reprojecting one flips with the noise.
// The solver keeps the one nearest the previous pose: starting from an unambiguous, strongly
// tilted frame it stays on the true solution through the whole sequence.
TEST(CalibratedPose, AmbiguityResolutionIsStableOverASequence) {
  const auto synth = testing::SyntheticCamera::thesis(0.0);
  std::mt19937 rng(4);
  auto tracked = make_solver(synth);
  auto naive = make_solver(synth, {.ambiguity_ratio = 0.0, .ambiguity_margin_px = 0.0});
  int two_solutions = 0, tracked_wrong = 0, naive_wrong = 0;
  for (int i = 0; i < 300; ++i) {
    // From 35 deg tilt at 0.5 m to 10 deg at 1.5 m, then a slow wobble there.
    const double s = std::min(1.0, i / 60.0);
    const double tilt = (35.0 - 25.0 * s + 2.0 * std::sin(0.05 * i)) * kDeg;
    const Eigen::Matrix3d r = rotation_from_euler_xyz({tilt, 0.5 * tilt, 0.2});
    const Eigen::Vector3d t(0.03, -0.02, 0.5 + 1.0 * s);
    const auto view = testing::pattern_view(synth, r, t, 0.1, rng);
    const auto a = tracked.solve(view);
    const auto b = naive.solve(view);
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_TRUE(b.ok()) << b.error();
    const auto& d = tracked.last_diagnostics();
    if (!d.other_rotation || rotation_angle_between(*d.other_rotation, a->rotation) < 8 * kDeg) {
      continue;  // one solution only (or both refined into one)
    }
    ++two_solutions;
    const double truth_chosen = rotation_angle_between(a->rotation, r);
    const double truth_other = rotation_angle_between(*d.other_rotation, r);
    if (truth_chosen > truth_other) ++tracked_wrong;
    if (rotation_angle_between(b->rotation, r) >
        rotation_angle_between(a->rotation, r) + 4 * kDeg) {
      ++naive_wrong;
    }
  }
  std::printf(
      "ambiguity: %d/300 frames with two distinct solutions; best-reprojection choice "
      "wrong in %d, tracked choice wrong in %d\n",
      two_solutions, naive_wrong, tracked_wrong);
  EXPECT_GT(two_solutions, 100);  // the sequence does exercise the ambiguity
  EXPECT_GT(naive_wrong, 0);      // ... enough to fool the naive choice
  EXPECT_EQ(tracked_wrong, 0);
}

TEST(CalibratedPose, RefusesDegenerateFrames) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  auto solver = make_solver(synth);
  std::mt19937 rng(5);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({0.3, 0.2, 0.1});
  auto view = testing::pattern_view(synth, r, {0, 0, 0.3}, 0, rng);

  auto collinear = view;
  for (std::size_t i = 0; i < collinear.image.size(); ++i) {
    collinear.image[i] = {100.0 + 10.0 * i, 200.0 + 5.0 * i};
  }
  EXPECT_FALSE(solver.solve(collinear).ok());
  // Edge-on: the device plane contains the line of sight.
  const Eigen::Matrix3d edge_on = rotation_from_euler_xyz({90 * kDeg, 0, 0});
  EXPECT_FALSE(solver.solve(testing::pattern_view(synth, edge_on, {0, 0, 0.3}, 0, rng)).ok());
  auto with_nan = view;
  with_nan.image[1].y() = std::nan("");
  EXPECT_FALSE(solver.solve(with_nan).ok());
  auto three = view;
  three.model.resize(3);
  three.image.resize(3);
  EXPECT_FALSE(solver.solve(three).ok());
  // Points that no pose explains.
  auto scrambled = view;
  std::swap(scrambled.image[0], scrambled.image[2]);
  const auto bad = solver.solve(scrambled);
  EXPECT_FALSE(bad.ok());
  EXPECT_FALSE(bad.error().empty());
}

// Tracking: LM from a nearby pose (a prediction) gives the pose solve() gives, and
// solve(points, ideal) with the points undistorted by the caller gives solve(points)'s.
TEST(CalibratedPose, TrackFromANearbyPoseGivesTheFullSolution) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  std::mt19937 rng(3);
  auto full = make_solver(synth);
  auto tracked = make_solver(synth);
  auto tight_tracked = make_solver(synth, {.track_step_tolerance = 1e-6});
  int kept = 0;
  const auto poses = testing::protocol_poses(synth, 0.3, 20);
  for (const auto& p : poses) {
    const Correspondences c = testing::pattern_view(synth, p.rotation, p.translation, 0.05, rng);
    const auto a = full.solve(c);
    ASSERT_TRUE(a.ok()) << a.error();
    std::vector<Eigen::Vector2d> ideal(c.image.size());
    tracked.camera().undistort_normalised(c.image, ideal);
    const auto b = tracked.solve(c, ideal);
    ASSERT_TRUE(b.ok()) << b.error();
    EXPECT_LT((a->position_m - b->position_m).norm(), 1e-12);
    // A prediction off by 2 degrees and 3 mm, as from one frame of fast hand motion.
    const Eigen::Matrix3d r0 =
        rotation_from_rotation_vector(Eigen::Vector3d(0.02, -0.025, 0.015)) * p.rotation;
    const Eigen::Vector3d t0 = p.translation + Eigen::Vector3d(0.003, -0.002, 0.003);
    const auto t = tracked.track(c, ideal, r0, t0);
    ASSERT_TRUE(t.ok()) << t.error();
    kept += tracked.last_diagnostics().tracked;
    // track() stops after a step below 1e-4 (track_step_tolerance): ~1e-3 of it is left.
    EXPECT_LT((a->position_m - t->position_m).norm(), 1e-7);
    EXPECT_LT(rotation_angle_between(a->rotation, t->rotation), 1e-6);
    // With solve()'s 1e-6 stop, the full solution to 1e-8.
    const auto tight = tight_tracked.track(c, ideal, r0, t0);
    ASSERT_TRUE(tight.ok()) << tight.error();
    EXPECT_LT((a->position_m - tight->position_m).norm(), 1e-8);
    EXPECT_LT(rotation_angle_between(a->rotation, tight->rotation), 1e-8);
  }
  // LM from the prediction kept, no planar initialisation, on every pose.
  EXPECT_EQ(kept, static_cast<int>(poses.size()));
}

// A start in the other planar minimum (the pose mirrored about the line of sight) or far away
// is not kept blindly: the result is still the full solution.
TEST(CalibratedPose, TrackFromAWrongStartFallsBackToTheFullSolve) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  std::mt19937 rng(4);
  auto full = make_solver(synth);
  auto tracked = make_solver(synth);
  for (const auto& p : testing::protocol_poses(synth, 0.3, 20)) {
    const Correspondences c = testing::pattern_view(synth, p.rotation, p.translation, 0.05, rng);
    const auto a = full.solve(c);
    ASSERT_TRUE(a.ok()) << a.error();
    std::vector<Eigen::Vector2d> ideal(c.image.size());
    tracked.camera().undistort_normalised(c.image, ideal);
    // 40 degrees the other way round and 5 cm off.
    const Eigen::Matrix3d r0 =
        rotation_from_rotation_vector(Eigen::Vector3d(-0.7, 0.0, 0.0)) * p.rotation;
    const auto t = tracked.track(c, ideal, r0, p.translation + Eigen::Vector3d(0.05, 0, 0));
    ASSERT_TRUE(t.ok()) << t.error();
    EXPECT_LT((a->position_m - t->position_m).norm(), 1e-7);  // track_step_tolerance 1e-4
    EXPECT_LT(rotation_angle_between(a->rotation, t->rotation), 1e-6);
  }
  // Bad points are refused as by solve(), whatever the start.
  Correspondences bad;
  bad.model = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  bad.image = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  std::vector<Eigen::Vector2d> ideal(4);
  EXPECT_FALSE(tracked.track(bad, ideal, Eigen::Matrix3d::Identity(), {0, 0, 0.3}).ok());
  EXPECT_FALSE(
      tracked.track(bad, std::vector<Eigen::Vector2d>(3), Eigen::Matrix3d::Identity(), {0, 0, 0.3})
          .ok());
}

}  // namespace
}  // namespace vg::pose6
