#include "vg/pose6/autocal_pose_solver.hpp"

#include <cmath>
#include <span>

#include <Eigen/Geometry>

#include "vg/pose6/homography.hpp"
#include "vg/pose6/homography_pose.hpp"

namespace vg::pose6 {

Expected<Eigen::Matrix3d> frame_homography(const Correspondences& points) {
  if (points.model.size() != points.image.size()) {
    return Failure{"model and image point counts differ"};
  }
  if (points.model.size() == 4) {
    return homography_lu4(std::span<const Eigen::Vector2d, 4>(points.model.data(), 4),
                          std::span<const Eigen::Vector2d, 4>(points.image.data(), 4));
  }
  return homography_dlt(points.model, points.image);
}

double reprojection_rms_px(const Correspondences& points, const Pose6& pose,
                           const Eigen::Matrix3d& k) {
  double sum = 0.0;
  for (std::size_t i = 0; i < points.model.size(); ++i) {
    const Eigen::Vector3d p_cam =
        pose.rotation * Eigen::Vector3d(points.model[i].x(), points.model[i].y(), 0.0) +
        pose.position_m;
    const Eigen::Vector2d px = (k * p_cam).hnormalized();
    sum += (px - points.image[i]).squaredNorm();
  }
  return points.model.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(points.model.size()));
}

AutocalPoseSolver::AutocalPoseSolver(AutocalPoseOptions options)
    : options_(std::move(options)), focal_(options_.focal) {}

AutocalPoseOptions AutocalPoseSolver::options_for_image(int width, int height) {
  AutocalPoseOptions o;
  // Pixel centres are at integer coordinates, so the centre of a W-wide image is (W - 1) / 2.
  o.focal.principal_point_px = {0.5 * (width - 1), 0.5 * (height - 1)};
  o.focal.scale_px = width;
  o.focal.centre_weight_radius_px = 0.1 * width;
  return o;
}

Expected<Pose6> AutocalPoseSolver::solve(const Correspondences& points) {
  const auto h = frame_homography(points);
  if (!h) return Failure{h.error()};
  if (options_.learn_focal) last_verdict_ = focal_.add(*h);
  const auto f = focal_.estimate();
  if (!f) {
    return Failure{"focal length not estimated yet (tilt the device): " + last_verdict_.reason};
  }
  const Eigen::Matrix3d k = pinhole_matrix(f->fu, f->fv, options_.focal.principal_point_px);
  const double rigidity = rigidity_error(*h, k);
  if (!(rigidity <= options_.max_rigidity_error)) {
    return Failure{"points are not a rigid view of the pattern (rigidity error " +
                   std::to_string(rigidity) + ")"};
  }
  auto pose = pose_from_homography(*h, k);
  if (!pose) return pose;
  Pose6 out = *pose;
  out.reprojection_rms_px = reprojection_rms_px(points, out, k);
  out.points_used = static_cast<int>(points.model.size());
  if (!(out.reprojection_rms_px <= options_.max_rms_px)) {
    return Failure{"reprojection error " + std::to_string(out.reprojection_rms_px) +
                   " px is too large"};
  }
  return out;
}

}  // namespace vg::pose6
