#include "vg/pose6/calibrated_pose_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "vg/pose6/homography.hpp"
#include "vg/pose6/homography_pose.hpp"
#include "vg/pose6/ippe.hpp"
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

CalibratedPoseSolver::CalibratedPoseSolver(camera::CameraModel camera,
                                           CalibratedPoseOptions options)
    : camera_(std::move(camera)), options_(options) {}

namespace {

// Why the points cannot give a planar pose, if they cannot.
std::optional<std::string> find_problem(const Correspondences& points,
                                        std::span<const Eigen::Vector2d> ideal) {
  if (points.model.size() != points.image.size() || ideal.size() != points.image.size())
    return "model and image point counts differ";
  if (points.model.size() < 4) return "planar pose needs at least 4 points";
  if (auto problem = find_point_set_problem(points.model, "model")) return problem;
  if (auto problem = find_point_set_problem(points.image, "image")) return problem;
  return find_point_set_problem(ideal, "undistorted image");
}

}  // namespace

Expected<Pose6> CalibratedPoseSolver::solve(const Correspondences& points) {
  diag_ = {};
  // The image points are checked before they are undistorted (no NaN into the inversion).
  if (points.model.size() != points.image.size()) {
    return Failure{"model and image point counts differ"};
  }
  if (points.model.size() < 4) return Failure{"planar pose needs at least 4 points"};
  if (auto problem = find_point_set_problem(points.model, "model")) return Failure{*problem};
  if (auto problem = find_point_set_problem(points.image, "image")) return Failure{*problem};
  ideal_.resize(points.image.size());
  camera_.undistort_normalised(points.image, ideal_);
  return solve(points, ideal_);
}

Expected<Pose6> CalibratedPoseSolver::track(const Correspondences& points,
                                            std::span<const Eigen::Vector2d> ideal,
                                            const Eigen::Matrix3d& rotation,
                                            const Eigen::Vector3d& translation) {
  diag_ = {};
  if (auto problem = find_problem(points, ideal)) return Failure{*problem};
  const RefinedPose r = refine_pose_lm(camera_, points.model, points.image, rotation, translation,
                                       20, options_.track_step_tolerance);
  // Kept only when it reprojects within the ambiguity margin: then it is the best minimum, or
  // the other one reprojects within the margin too, which makes the frame ambiguous, where
  // the continuity rule of solve() keeps the minimum nearest the previous pose, the one LM
  // from it has reached. Anything else is solved from scratch.
  if (r.rms_px <= options_.ambiguity_margin_px) {
    auto pose = make_pose(r.rotation, r.translation);
    if (pose) {
      Pose6 out = *pose;
      out.reprojection_rms_px = r.rms_px;
      out.points_used = static_cast<int>(points.model.size());
      diag_.candidates = 1;
      diag_.tracked = true;
      diag_.best_rms_px = r.rms_px;
      previous_ = out;
      return out;
    }
  }
  return solve(points, ideal);
}

Expected<Pose6> CalibratedPoseSolver::solve(const Correspondences& points,
                                            std::span<const Eigen::Vector2d> ideal) {
  diag_ = {};
  if (auto problem = find_problem(points, ideal)) return Failure{*problem};

  std::array<Candidate, 2> candidates_store;
  std::size_t count = 0;
  auto add_candidate = [&](const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
    if (count == candidates_store.size() || !(t.z() > 0.0) || !r.allFinite() || !t.allFinite())
      return;
    Candidate c{r, t, reprojection_rms_px(camera_, points.model, points.image, r, t)};
    if (std::isfinite(c.rms_px)) candidates_store[count++] = c;
  };
  auto& candidates = candidates_store;
  try {
    if (options_.init == PlanarInit::Ippe) {
      const auto found = ippe_planar_pose(points.model, ideal);
      if (!found) return Failure{found.error()};
      for (int k = 0; k < found->count; ++k)
        add_candidate(found->pose[static_cast<std::size_t>(k)].rotation,
                      found->pose[static_cast<std::size_t>(k)].translation);
    } else if (options_.init == PlanarInit::OpenCvIppe) {
      std::vector<cv::Point3d> object;
      std::vector<cv::Point2d> ideal_cv;
      for (std::size_t i = 0; i < points.model.size(); ++i) {
        object.emplace_back(points.model[i].x(), points.model[i].y(), 0.0);
        ideal_cv.emplace_back(ideal[i].x(), ideal[i].y());
      }
      std::vector<cv::Vec3d> rvecs, tvecs;
      cv::solvePnPGeneric(object, ideal_cv, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvecs, tvecs,
                          false, cv::SOLVEPNP_IPPE);
      for (std::size_t i = 0; i < rvecs.size(); ++i)
        add_candidate(rotation_from_rotation_vector(to_eigen(rvecs[i])), to_eigen(tvecs[i]));
    } else {
      const auto h = homography_dlt(points.model, ideal);
      if (!h) return Failure{h.error()};
      const auto p = pose_from_homography(*h, Eigen::Matrix3d::Identity());
      if (!p) return Failure{p.error()};
      add_candidate(p->rotation, p->position_m);
    }
    if (count == 2 && candidates[1].rms_px < candidates[0].rms_px)
      std::swap(candidates[0], candidates[1]);
    // A second solution far worse than the first before refinement stays far worse after
    // (IPPE saw undistorted points): not worth refining.
    const double contender_limit = count == 0
                                       ? 0.0
                                       : 2.0 * (options_.ambiguity_ratio * candidates[0].rms_px +
                                                options_.ambiguity_margin_px);
    for (std::size_t i = 0; i < count; ++i) {
      Candidate& c = candidates[i];
      if (i > 0 && c.rms_px > contender_limit) continue;
      if (options_.refinement == Refinement::Own) {
        const RefinedPose r =
            refine_pose_lm(camera_, points.model, points.image, c.rotation, c.translation);
        if (r.rms_px <= c.rms_px) c = {r.rotation, r.translation, r.rms_px};
      } else if (options_.refinement == Refinement::OpenCv) {
        std::vector<cv::Point3d> object;
        std::vector<cv::Point2d> distorted_cv;
        for (std::size_t k = 0; k < points.model.size(); ++k) {
          object.emplace_back(points.model[k].x(), points.model[k].y(), 0.0);
          const Eigen::Vector2d d = camera_.distorted_normalised(points.image[k]);
          distorted_cv.emplace_back(d.x(), d.y());
        }
        cv::Vec3d rvec = to_cv(rotation_vector_from_rotation(c.rotation));
        cv::Vec3d tvec = to_cv(c.translation);
        cv::solvePnPRefineLM(object, distorted_cv, cv::Mat::eye(3, 3, CV_64F),
                             camera_.dist_coeffs(), rvec, tvec);
        const Eigen::Matrix3d r = rotation_from_rotation_vector(to_eigen(rvec));
        const double rms =
            reprojection_rms_px(camera_, points.model, points.image, r, to_eigen(tvec));
        if (rms <= c.rms_px) c = {r, to_eigen(tvec), rms};
      }
    }
  } catch (const cv::Exception& e) {
    return Failure{std::string("planar pose solver failed: ") + e.what()};
  }
  if (count == 0) return Failure{"no planar pose in front of the camera"};
  if (count == 2 && candidates[1].rms_px < candidates[0].rms_px)
    std::swap(candidates[0], candidates[1]);

  diag_.candidates = static_cast<int>(count);
  diag_.best_rms_px = candidates[0].rms_px;
  std::size_t chosen = 0;
  if (count > 1) {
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
  if (count > 1) diag_.other_rotation = candidates[1 - chosen].rotation;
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
