#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/focal.hpp"
#include "vg/pose6/focal_estimator.hpp"
#include "vg/pose6/homography.hpp"
#include "vg/pose6/homography_pose.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d plane_homography(double fu, double fv, const Eigen::Vector2d& pp,
                                 const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Eigen::Matrix3d rt;
  rt << r.col(0), r.col(1), t;
  return pinhole_matrix(fu, fv, pp) * rt;
}

TEST(FocalConstraints, RecoverSingleAndSeparateFocalsExactly) {
  const Eigen::Vector2d pp(319.5, 239.5);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({20 * kDeg, -15 * kDeg, 10 * kDeg});
  const Eigen::Vector3d t(0.02, -0.01, 0.3);
  for (double scale : {640.0, 1000.0}) {
    const auto c = focal_constraints(plane_homography(956, 956, pp, r, t), pp, scale);
    ASSERT_TRUE(c.ok()) << c.error();
    const auto f = solve_focal(*c, FocalModel::Single);
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_NEAR(f->fu, 956.0, 1e-8);
  }
  const auto c = focal_constraints(plane_homography(900, 1000, pp, r, t), pp, 640);
  ASSERT_TRUE(c.ok());
  const auto f = solve_focal(*c, FocalModel::Separate);
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_NEAR(f->fu, 900.0, 1e-7);
  EXPECT_NEAR(f->fv, 1000.0, 1e-7);
}

TEST(FocalConstraints, ThesisEq511IsRightAndEq512AsPrintedGivesMinusFv2) {
  const Eigen::Vector2d pp(0, 0);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({25 * kDeg, 12 * kDeg, -5 * kDeg});
  const Eigen::Matrix3d h = plane_homography(900, 1000, pp, r, {0.01, 0.02, 0.4});
  const double a = h(0, 0) * h(0, 1), b = h(0, 0) * h(0, 0) - h(0, 1) * h(0, 1);
  const double c = h(1, 0) * h(1, 1), d = h(1, 0) * h(1, 0) - h(1, 1) * h(1, 1);
  const double e = h(2, 0) * h(2, 1), g = h(2, 0) * h(2, 0) - h(2, 1) * h(2, 1);
  const double numerator = a * d - c * b;
  const double fu2 = numerator / (-e * d + c * g);          // eq. 5.1.1
  const double fv2_printed = numerator / (-e * b + a * g);  // eq. 5.1.2 as printed
  EXPECT_NEAR(fu2, 900.0 * 900.0, 1e-6);
  EXPECT_NEAR(fv2_printed, -1000.0 * 1000.0, 1e-5);
}

TEST(FocalConstraints, TiltIsMeasuredWithoutKnowingF) {
  const Eigen::Vector2d pp(319.5, 239.5);
  for (double tilt_deg : {2.0, 8.0, 20.0, 45.0, 70.0}) {
    for (double f : {500.0, 956.0, 2000.0}) {
      // Tilt about an oblique in-plane axis, then a roll.
      const Eigen::Matrix3d r =
          (Eigen::AngleAxisd(tilt_deg * kDeg, Eigen::Vector3d(1, 2, 0).normalized()) *
           Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))
              .toRotationMatrix();
      const auto c = focal_constraints(plane_homography(f, f, pp, r, {0.0, 0.0, 0.5}), pp, 640);
      ASSERT_TRUE(c.ok());
      EXPECT_NEAR(c->tilt_rad / kDeg, tilt_deg, 1e-6) << "f " << f;
    }
  }
}

TEST(FocalConstraints, FrontoParallelHasNoFocal) {
  const Eigen::Vector2d pp(319.5, 239.5);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({0, 0, 30 * kDeg});
  const auto c = focal_constraints(plane_homography(956, 956, pp, r, {0.05, 0.0, 0.3}), pp, 640);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->tilt_rad, 0.0, 1e-9);
  const auto f = solve_focal(*c, FocalModel::Single);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("parallel"), std::string::npos) << f.error();
}

class FocalEstimatorTest : public ::testing::Test {
 protected:
  testing::SyntheticCamera camera_ = testing::SyntheticCamera::thesis();
  std::mt19937 rng_{11};

  Eigen::Matrix3d noisy_h(double tilt_deg, double noise_px) {
    std::uniform_real_distribution<double> azimuth(0, 2 * std::numbers::pi);
    std::uniform_real_distribution<double> offset(-0.05, 0.05);
    const double phi = azimuth(rng_);
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(tilt_deg * kDeg, Eigen::Vector3d(std::cos(phi), std::sin(phi), 0))
            .toRotationMatrix();
    const auto view =
        testing::pattern_view(camera_, r, {offset(rng_), offset(rng_), 0.3}, noise_px, rng_);
    return *frame_homography(view);
  }
};

TEST_F(FocalEstimatorTest, RefinesOverManyFramesAndReportsConvergence) {
  FocalEstimator estimator(AutocalPoseSolver::options_for_image(640, 480).focal);
  std::uniform_real_distribution<double> tilt(15.0, 35.0);
  double first_error = 0.0;
  std::optional<double> first_std;
  for (int i = 0; i < 200; ++i) {
    const auto verdict = estimator.add(noisy_h(tilt(rng_), 0.05));
    ASSERT_TRUE(verdict.accepted) << verdict.reason;
    if (i == 0) {
      first_error = std::abs(estimator.estimate()->fu / camera_.focal_px() - 1);
    }
    if (i == 1) first_std = estimator.convergence().relative_std_error;
  }
  const auto conv = estimator.convergence();
  const double final_error = std::abs(estimator.estimate()->fu / camera_.focal_px() - 1);
  std::printf("focal: first frame error %.4f%%, after 200 frames %.4f%%, reported std %.4f%%\n",
              100 * first_error, 100 * final_error, 100 * conv.relative_std_error.value_or(-1));
  EXPECT_EQ(conv.frames_used, 200);
  EXPECT_LT(final_error, 0.002);
  EXPECT_TRUE(conv.converged);
  ASSERT_TRUE(first_std.has_value());
  EXPECT_LT(*conv.relative_std_error, *first_std);
  // The reported standard error is the right order of magnitude.
  EXPECT_LT(final_error, 5 * *conv.relative_std_error + 1e-4);
}

TEST_F(FocalEstimatorTest, RefusesNearFrontoParallelFramesWithAReason) {
  FocalEstimator estimator(AutocalPoseSolver::options_for_image(640, 480).focal);
  const auto verdict = estimator.add(noisy_h(3.0, 0.05));
  EXPECT_FALSE(verdict.accepted);
  EXPECT_NEAR(verdict.tilt_deg, 3.0, 1.0);
  EXPECT_NE(verdict.reason.find("fronto-parallel"), std::string::npos) << verdict.reason;
  EXPECT_FALSE(estimator.estimate().has_value());
  EXPECT_EQ(estimator.convergence().frames_refused, 1);
}

TEST_F(FocalEstimatorTest, RefusesHomographiesOfStrayPoints) {
  FocalEstimator estimator(AutocalPoseSolver::options_for_image(640, 480).focal);
  const std::vector<Eigen::Vector2d> model{
      {-0.04, -0.03}, {0.04, -0.03}, {0.04, 0.03}, {-0.04, 0.03}};
  std::uniform_real_distribution<double> px(0.0, 640.0);
  int accepted = 0;
  for (int i = 0; i < 200; ++i) {
    std::vector<Eigen::Vector2d> image;
    for (int k = 0; k < 4; ++k) image.emplace_back(px(rng_), px(rng_) * 0.75);
    const auto h = homography_lu4(std::span<const Eigen::Vector2d, 4>(model.data(), 4),
                                  std::span<const Eigen::Vector2d, 4>(image.data(), 4));
    if (h && estimator.add(*h).accepted) ++accepted;
  }
  EXPECT_LT(accepted, 20);  // a few random quads happen to look like a rigid view
}

TEST_F(FocalEstimatorTest, RefusesOutliersOnceConverged) {
  FocalEstimator estimator(AutocalPoseSolver::options_for_image(640, 480).focal);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(estimator.add(noisy_h(25.0, 0.05)).accepted);
  // A view through another focal length (zoomed) is an outlier for this estimate.
  const Eigen::Vector2d pp(319.5, 239.5);
  const Eigen::Matrix3d r = rotation_from_euler_xyz({20 * kDeg, 10 * kDeg, 0});
  Eigen::Matrix3d rt;
  rt << r.col(0), r.col(1), Eigen::Vector3d(0, 0, 0.3);
  EXPECT_FALSE(estimator.add(pinhole_matrix(1500, 1500, pp) * rt).accepted);
}

TEST_F(FocalEstimatorTest, SavesAndLoadsTheEstimate) {
  const auto options = AutocalPoseSolver::options_for_image(640, 480).focal;
  FocalEstimator estimator(options);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(estimator.add(noisy_h(25.0, 0.05)).accepted);
  const auto path =
      std::filesystem::temp_directory_path() / ("vg_focal_" + std::to_string(::getpid()) + ".json");
  ASSERT_FALSE(estimator.save(path.string()).has_value());
  auto loaded = FocalEstimator::load(path.string(), options);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  FocalEstimator resumed = std::move(loaded).value();
  EXPECT_NEAR(resumed.estimate()->fu, estimator.estimate()->fu, 1e-9);
  EXPECT_EQ(resumed.convergence().frames_used, 10);
  // It keeps learning where it stopped: the same next frame gives the same result.
  const Eigen::Matrix3d next = noisy_h(30.0, 0.05);
  estimator.add(next);
  resumed.add(next);
  EXPECT_NEAR(resumed.estimate()->fu, estimator.estimate()->fu, 1e-9);

  std::ofstream(path) << "{\"version\": 1, \"model\": \"single\"}";
  EXPECT_FALSE(FocalEstimator::load(path.string(), options).ok());
  std::ofstream(path) << "not json";
  EXPECT_FALSE(FocalEstimator::load(path.string(), options).ok());
  std::filesystem::remove(path);
  EXPECT_FALSE(FocalEstimator::load(path.string(), options).ok());
}

}  // namespace
}  // namespace vg::pose6
