#pragma once
// Levenberg-Marquardt refinement of a planar pose on the reprojection error in pixels,
// through the full camera model (skew and distortion included). Parameters: a left rotation
// increment R <- exp([w]x) R and the translation; analytic Jacobian through the distortion
// model (CameraModel::project with its Jacobian), normal equations accumulated point by point
// in fixed-size matrices: no allocation. The residual is exact, so the fixed point is the true
// minimum. About 7x cheaper than cv::solvePnPRefineLM on six points (bench/pose6).
#include <span>

#include <Eigen/Core>

#include "vg/camera/camera_model.hpp"

namespace vg::pose6 {

struct RefinedPose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double rms_px{0.0};
  int iterations{0};
};

// model: points on the device plane (z = 0); image: their pixels. Returns the start pose
// unchanged (with its RMS) when no step lowers the error. Stops after a step below
// `step_tolerance` rad and `step_tolerance` of the distance: near the minimum the steps shrink
// fast (quadratically, down to ~1e-3 of the step before with noisy points), so what is left
// after a step of s is ~1e-3 s or less. That last trial's cost alone is evaluated.
RefinedPose refine_pose_lm(const camera::CameraModel& camera,
                           std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation, int max_iterations = 20,
                           double step_tolerance = 1e-6);

// RMS reprojection error in pixels (infinity when a point is not in front of the camera).
double reprojection_rms_px(const camera::CameraModel& camera,
                           std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation);

}  // namespace vg::pose6
