#pragma once
// The thesis's auto-calibrated 6-DOF pose (5.1.1-5.1.16) with its improvements: homography
// from L2..L5 (eq. 2.5.3 LU; normalised DLT when more points are given), the focal length(s)
// from a running estimate over well-conditioned frames (FocalEstimator), then lambda, T and
// a true rotation (pose_from_homography). The principal point is the image centre unless
// given. No lens distortion model: that is the calibrated solver's job.
#include "vg/pose6/expected.hpp"
#include "vg/pose6/focal_estimator.hpp"
#include "vg/pose6/correspondences.hpp"
#include "vg/pose6/pose.hpp"

namespace vg::pose6 {

struct AutocalPoseOptions {
  FocalEstimatorOptions focal;     // principal point, model, thresholds
  bool learn_focal{true};          // feed every frame's homography to the estimator
  double max_rigidity_error{0.1};  // refuse views farther than this from rigid (see
                                   // rigidity_error); noise gives ~1e-3
  double max_rms_px{10.0};         // refuse a pose reprojecting worse (no distortion model here:
                                   //   a k1 = -0.2 lens leaves up to ~5 px)
};

class AutocalPoseSolver {
 public:
  explicit AutocalPoseSolver(AutocalPoseOptions options);
  // For an image of width x height with the principal point at its centre.
  static AutocalPoseOptions options_for_image(int width, int height);

  // model: device-plane points (L2..L5 first; more optional), image: their pixels.
  Expected<Pose6> solve(const Correspondences& points);

  [[nodiscard]] FocalEstimator& focal() { return focal_; }
  [[nodiscard]] const FocalEstimator& focal() const { return focal_; }
  [[nodiscard]] const FocalFrameVerdict& last_focal_verdict() const { return last_verdict_; }

 private:
  AutocalPoseOptions options_;
  FocalEstimator focal_;
  FocalFrameVerdict last_verdict_;
};

// The homography of a frame: eq. 2.5.3 (LU, h33 = 1) for exactly four points, normalised DLT
// for more.
Expected<Eigen::Matrix3d> frame_homography(const Correspondences& points);

// RMS distance (px) between image points and model points through the pinhole pose.
double reprojection_rms_px(const Correspondences& points, const Pose6& pose,
                           const Eigen::Matrix3d& k);

}  // namespace vg::pose6
