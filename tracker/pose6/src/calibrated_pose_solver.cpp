#include "vg/pose6/calibrated_pose_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "vg/pose6/homography.hpp"
#include "vg/pose6/homography_pose.hpp"
#include "vg/pose6/point_set_checks.hpp"
#include "vg/pose6/pose_refinement.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {

namespace {

struct Candidate {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  double rms_px{0.0};
};

cv::Vec3d to_cv(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

CalibratedPoseSolver::CalibratedPoseSolver(CameraModel camera, CalibratedPoseOptions options)
    : camera_(std::move(camera)), options_(options) {}

Expected<Pose6> CalibratedPoseSolver::solve(const Correspondences& points) {
  diag_ = {};
  if (points.model.size() != points.image.size()) {
    return Failure{"model and image point counts differ"};
  }
  if (points.model.size() < 4) return Failure{"planar pose needs at least 4 points"};
  if (auto problem = find_point_set_problem(points.model, "model")) return Failure{*problem};
  if (auto problem = find_point_set_problem(points.image, "image")) return Failure{*problem};
  const std::vector<Eigen::Vector2d> ideal = camera_.undistort_normalised(points.image);
  if (auto problem = find_point_set_problem(ideal, "undistorted image")) {
    return Failure{*problem};
  }

  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> ideal_cv, distorted_cv;
  for (std::size_t i = 0; i < points.model.size(); ++i) {
    object.emplace_back(points.model[i].x(), points.model[i].y(), 0.0);
    ideal_cv.emplace_back(ideal[i].x(), ideal[i].y());
    const Eigen::Vector2d d = camera_.distorted_normalised(points.image[i]);
    distorted_cv.emplace_back(d.x(), d.y());
  }
  const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);

  std::vector<Candidate> candidates;
  try {
    std::vector<cv::Vec3d> rvecs, tvecs;
    if (options_.init == PlanarInit::Ippe) {
      cv::solvePnPGeneric(object, ideal_cv, identity, cv::noArray(), rvecs, tvecs, false,
                          cv::SOLVEPNP_IPPE);
    } else {
      const auto h = homography_dlt(points.model, ideal);
      if (!h) return Failure{h.error()};
      const auto p = pose_from_homography(*h, Eigen::Matrix3d::Identity());
      if (!p) return Failure{p.error()};
      rvecs.push_back(to_cv(rotation_vector_from_rotation(p->rotation)));
      tvecs.push_back(to_cv(p->position_m));
    }
    for (std::size_t i = 0; i < rvecs.size(); ++i) {
      if (!(tvecs[i][2] > 0.0)) continue;
      Candidate c{rotation_from_rotation_vector(to_eigen(rvecs[i])), to_eigen(tvecs[i]), 0.0};
      if (!c.rotation.allFinite() || !c.translation.allFinite()) continue;
      c.rms_px =
          reprojection_rms_px(camera_, points.model, points.image, c.rotation, c.translation);
      if (std::isfinite(c.rms_px)) candidates.push_back(c);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.rms_px < b.rms_px; });
    // A second solution far worse than the first before refinement stays far worse after
    // (IPPE saw undistorted points): not worth refining.
    const double contender_limit = candidates.empty()
                                       ? 0.0
                                       : 2.0 * (options_.ambiguity_ratio * candidates[0].rms_px +
                                                options_.ambiguity_margin_px);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      Candidate& c = candidates[i];
      if (i > 0 && c.rms_px > contender_limit) continue;
      if (options_.refinement == Refinement::Own) {
        const RefinedPose r =
            refine_pose_lm(camera_, points.model, points.image, c.rotation, c.translation);
        if (r.rms_px <= c.rms_px) c = {r.rotation, r.translation, r.rms_px};
      } else if (options_.refinement == Refinement::OpenCv) {
        cv::Vec3d rvec = to_cv(rotation_vector_from_rotation(c.rotation));
        cv::Vec3d tvec = to_cv(c.translation);
        cv::solvePnPRefineLM(object, distorted_cv, identity, camera_.dist_coeffs(), rvec, tvec);
        const Eigen::Matrix3d r = rotation_from_rotation_vector(to_eigen(rvec));
        const double rms =
            reprojection_rms_px(camera_, points.model, points.image, r, to_eigen(tvec));
        if (rms <= c.rms_px) c = {r, to_eigen(tvec), rms};
      }
    }
  } catch (const cv::Exception& e) {
    return Failure{std::string("planar pose solver failed: ") + e.what()};
  }
  if (candidates.empty()) return Failure{"no planar pose in front of the camera"};
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.rms_px < b.rms_px; });

  diag_.candidates = static_cast<int>(candidates.size());
  diag_.best_rms_px = candidates[0].rms_px;
  std::size_t chosen = 0;
  if (candidates.size() > 1) {
    diag_.other_rms_px = candidates[1].rms_px;
    diag_.ambiguous = candidates[1].rms_px <= options_.ambiguity_ratio * candidates[0].rms_px +
                                                  options_.ambiguity_margin_px;
    if (diag_.ambiguous && previous_) {
      const double d0 = rotation_angle_between(previous_->rotation, candidates[0].rotation);
      const double d1 = rotation_angle_between(previous_->rotation, candidates[1].rotation);
      if (d1 < d0) chosen = 1;
      diag_.chosen_by_continuity = true;
    }
  }
  if (candidates.size() > 1) diag_.other_rotation = candidates[1 - chosen].rotation;
  const Candidate& c = candidates[chosen];
  if (!(c.rms_px <= options_.max_rms_px)) {
    return Failure{"reprojection error " + std::to_string(c.rms_px) + " px is too large"};
  }
  auto pose = make_pose(c.rotation, c.translation);
  if (!pose) return pose;
  Pose6 out = *pose;
  out.reprojection_rms_px = c.rms_px;
  out.points_used = static_cast<int>(points.model.size());
  previous_ = out;
  return out;
}

}  // namespace vg::pose6
