#pragma once
// Planar pose with a calibrated camera: undistort the image points, solve the planar pose
// (IPPE, our closed form ippe_planar_pose or cv::solvePnPGeneric(SOLVEPNP_IPPE), both of which
// return both solutions of the planar two-fold ambiguity; or our homography decomposition), refine
// the candidates by Levenberg-Marquardt on the reprojection error in pixels (refine_pose_lm; the
// second IPPE solution only when it could be a contender), then pick one: the best reprojection,
// unless the other candidate reprojects as well (within ambiguity_ratio x + ambiguity_margin_px),
// in which case the one nearest the previous pose is kept, so that the choice does not flip from
// frame to frame.
#include <optional>
#include <span>
#include <vector>

#include "vg/camera/camera_model.hpp"
#include "vg/pose6/expected.hpp"
#include "vg/pose6/correspondences.hpp"
#include "vg/pose6/pose.hpp"

namespace vg::pose6 {

// Ippe: ippe_planar_pose (closed form, no allocation); OpenCvIppe: cv::solvePnPGeneric with
// SOLVEPNP_IPPE (for comparison); Homography: our DLT + decomposition (one candidate).
enum class PlanarInit { Ippe, OpenCvIppe, Homography };
// Own: refine_pose_lm (pixels, full camera model); OpenCv: cv::solvePnPRefineLM (in
// distorted normalised coordinates, for comparison).
enum class Refinement { None, Own, OpenCv };

struct CalibratedPoseOptions {
  PlanarInit init{PlanarInit::Ippe};
  Refinement refinement{Refinement::Own};
  double ambiguity_ratio{2.0};
  double ambiguity_margin_px{0.1};
  double max_rms_px{3.0};  // a pose reprojecting worse than this is refused
  // track()'s LM stops after a step below this (rad, and of the distance). Near the minimum
  // each step is ~1e-3 of the one before on the bench's clip (noise residual, damping), so what
  // is left is ~1e-7 at most; from a prediction the second step is ~1e-5, so LM stops there.
  // solve() keeps 1e-6.
  double track_step_tolerance{1e-4};
};

struct CalibratedPoseDiagnostics {
  int candidates{0};
  bool ambiguous{false};             // the second candidate reprojected as well as the first
  bool chosen_by_continuity{false};  // ... and the previous pose decided
  bool tracked{false};               // track() kept its own minimum (one candidate)
  double best_rms_px{0.0};
  double other_rms_px{0.0};
  std::optional<Eigen::Matrix3d> other_rotation;  // the candidate not chosen, if any
};

class CalibratedPoseSolver {
 public:
  explicit CalibratedPoseSolver(camera::CameraModel camera, CalibratedPoseOptions options = {});

  Expected<Pose6> solve(const Correspondences& points);
  // The same with the image points already undistorted (`ideal`: one per points.image, ideal
  // normalised coordinates as CameraModel::undistort_normalised gives them), not again.
  Expected<Pose6> solve(const Correspondences& points, std::span<const Eigen::Vector2d> ideal);
  // Tracking: Levenberg-Marquardt from a pose near this frame's (the last one, or a prediction
  // of it) instead of the planar initialisation and its two candidates. Kept when it
  // reprojects within ambiguity_margin_px RMS (the same pose solve() gives: see the source),
  // otherwise this is solve(points, ideal).
  Expected<Pose6> track(const Correspondences& points, std::span<const Eigen::Vector2d> ideal,
                        const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);
  void reset() { previous_.reset(); }

  [[nodiscard]] const CalibratedPoseDiagnostics& last_diagnostics() const { return diag_; }
  [[nodiscard]] const camera::CameraModel& camera() const { return camera_; }

 private:
  camera::CameraModel camera_;
  CalibratedPoseOptions options_;
  std::optional<Pose6> previous_;
  CalibratedPoseDiagnostics diag_;
  std::vector<Eigen::Vector2d> ideal_;  // per-frame scratch, reused (no allocation per frame)
};

}  // namespace vg::pose6
