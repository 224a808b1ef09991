// Real data: Zhang's five views of a planar target (../shared/data/zhang). Checks the focal
// length recovered from each view's homography (auto-calibration, thesis 5.1.1) against his
// published alpha, measures the thesis's two error sources (radial distortion, principal
// point assumed at the image centre), and checks the calibrated planar pose against his R, t.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/focal.hpp"
#include "vg/pose6/homography.hpp"
#include "vg/pose6/rotation.hpp"
#include "zhang_data.hpp"

namespace vg::pose6 {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kScalePx = 640.0;
const Eigen::Vector2d kImageCentre(319.5, 239.5);

class Zhang : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const char* shared = std::getenv("VG_SHARED_DIR");
    if (!shared) {
      why_ = "VG_SHARED_DIR is not set";
      return;
    }
    data_ = testing::load_zhang(std::string(shared) + "/data/zhang", why_);
  }
  void SetUp() override {
    if (!data_) GTEST_SKIP() << "Zhang's data set not available: " << why_;
  }

  static camera::CameraModel camera() {
    const auto& c = data_->calibration;
    return camera::CameraModel({c.alpha, c.beta, c.u0, c.v0, c.gamma}, {640, 480},
                               {c.k1, c.k2, 0, 0});
  }

  // The measured corners with Zhang's distortion removed, back in (ideal) pixels.
  static std::vector<Eigen::Vector2d> undistorted_px(int view) {
    const camera::CameraModel cam = camera();
    std::vector<Eigen::Vector2d> out;
    for (const auto& n : cam.undistort_normalised(data_->image[static_cast<std::size_t>(view)])) {
      out.push_back((cam.k() * n.homogeneous()).hnormalized());
    }
    return out;
  }

  static std::optional<testing::ZhangData> data_;
  static std::string why_;
};

std::optional<testing::ZhangData> Zhang::data_;
std::string Zhang::why_;

struct Variant {
  const char* name;
  bool undistort;
  bool centre_pp;
};

TEST_F(Zhang, FocalLengthFromEachViewsHomography) {
  const auto& c = data_->calibration;
  const double alpha = c.alpha;
  const Eigen::Vector2d zhang_pp(c.u0, c.v0);
  const Variant variants[] = {{"undistorted, Zhang's principal point", true, false},
                              {"raw points, Zhang's principal point", false, false},
                              {"undistorted, principal point at image centre", true, true}};
  std::printf(
      "\nFocal length from each view's homography (256 points, normalised DLT); "
      "Zhang's alpha = %.2f, beta = %.2f\n",
      c.alpha, c.beta);
  std::printf("| points | view | tilt (deg) | f (f_u = f_v) | error | f_u, f_v (separate) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  double combined_error[3] = {0, 0, 0};
  double worst_view_error[3] = {0, 0, 0};
  for (int v_index = 0; v_index < 3; ++v_index) {
    const Variant& variant = variants[v_index];
    FocalNormalEquations all;
    for (int view = 0; view < 5; ++view) {
      const auto image =
          variant.undistort ? undistorted_px(view) : data_->image[static_cast<std::size_t>(view)];
      const auto h = homography_dlt(data_->model, image);
      ASSERT_TRUE(h.ok()) << h.error();
      const auto constraints =
          focal_constraints(*h, variant.centre_pp ? kImageCentre : zhang_pp, kScalePx);
      ASSERT_TRUE(constraints.ok()) << constraints.error();
      all.add(*constraints);
      const auto single = solve_focal(*constraints, FocalModel::Single);
      ASSERT_TRUE(single.ok()) << single.error();
      const auto separate = solve_focal(*constraints, FocalModel::Separate);
      const double error = single->fu / alpha - 1;
      worst_view_error[v_index] = std::max(worst_view_error[v_index], std::abs(error));
      char sep[64] = "(not separable)";
      if (separate) std::snprintf(sep, sizeof sep, "%.1f, %.1f", separate->fu, separate->fv);
      std::printf("| %s | %d | %.1f | %.1f | %+.2f%% | %s |\n", variant.name, view + 1,
                  constraints->tilt_rad / kDeg, single->fu, 100 * error, sep);
    }
    const auto combined = all.solve(FocalModel::Single);
    ASSERT_TRUE(combined.ok()) << combined.error();
    const auto combined_sep = all.solve(FocalModel::Separate);
    combined_error[v_index] = combined->fu / alpha - 1;
    std::printf("| %s | all 5 | | %.1f | %+.2f%% | %.1f, %.1f |\n", variant.name, combined->fu,
                100 * combined_error[v_index], combined_sep ? combined_sep->fu : 0.0,
                combined_sep ? combined_sep->fv : 0.0);
  }
  // Distortion and principal point removed as Zhang measured them: within 2% on every
  // view, 1% combined.
  EXPECT_LT(worst_view_error[0], 0.02);
  EXPECT_LT(std::abs(combined_error[0]), 0.01);
  // The thesis's two error sources, measured: each makes the estimate clearly worse.
  std::printf("worst view error: %.2f%% / %.2f%% / %.2f%%\n", 100 * worst_view_error[0],
              100 * worst_view_error[1], 100 * worst_view_error[2]);
  EXPECT_GT(std::abs(combined_error[1]), 2 * std::abs(combined_error[0]));
  // (Per view: the centre assumption errs by tens of percent; combined, the errors of
  // views tilted opposite ways partly cancel.)
  EXPECT_GT(worst_view_error[2], 0.10);
}

TEST_F(Zhang, CalibratedPoseOfEachViewMatchesZhangsExtrinsics) {
  const auto& c = data_->calibration;
  CalibratedPoseSolver solver(camera());
  std::printf("\nPose of each view (his intrinsics and distortion, IPPE + LM) against Zhang's\n");
  std::printf(
      "| view | rotation difference (deg) | |t - t_Zhang| / |t_Zhang| | reprojection RMS (px) |\n");
  std::printf("|---|---|---|---|\n");
  for (int view = 0; view < 5; ++view) {
    solver.reset();  // independent views
    Correspondences points{data_->model, data_->image[static_cast<std::size_t>(view)]};
    const auto pose = solver.solve(points);
    ASSERT_TRUE(pose.ok()) << pose.error();
    const auto v = static_cast<std::size_t>(view);
    // His R is printed to 6 digits: project it onto the rotations before comparing.
    const double angle = rotation_angle_between(pose->rotation, nearest_rotation(c.rotation[v]));
    const double t_error = (pose->position_m - c.translation[v]).norm() / c.translation[v].norm();
    std::printf("| %d | %.6f | %.5f%% | %.3f |\n", view + 1, angle / kDeg, 100 * t_error,
                pose->reprojection_rms_px);
    EXPECT_LT(angle / kDeg, 0.1) << "view " << view + 1;
    EXPECT_LT(t_error, 0.001) << "view " << view + 1;
    EXPECT_LT(pose->reprojection_rms_px, 1.0);  // Zhang: 0.34 px over all views
  }
}

}  // namespace
}  // namespace vg::pose6
