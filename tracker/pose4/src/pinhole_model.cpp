#include "vg/pose4/pinhole_model.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace vg::pose4 {
namespace {

// The default 5 iterations leave ~0.1 px of error in the corners at k1 = -0.2; iterate on.
cv::TermCriteria criteria() {
  return cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-14);
}

}  // namespace

PinholeModel::PinholeModel(const CameraModel& camera, double baseline_m)
    : camera_matrix_(cv::Mat(camera.camera_matrix, true)),
      distortion_(camera.distortion.empty() ? cv::Mat()
                                            : cv::Mat(camera.distortion, true).reshape(1, 1)),
      distorted_(false),
      fx_(camera.fx()),
      fy_(camera.fy()),
      cx_(camera.cx()),
      cy_(camera.cy()),
      baseline_m_(baseline_m),
      focal_px_(camera.fx()) {
  if (!(fx_ > 0 && fy_ > 0)) throw std::invalid_argument("PinholeModel: focal length must be > 0");
  if (!(baseline_m > 0)) throw std::invalid_argument("PinholeModel: baseline must be positive");
  const std::size_t n = camera.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
    throw std::invalid_argument("PinholeModel: distortion needs 4, 5, 8, 12 or 14 coefficients");
  for (double k : camera.distortion) distorted_ = distorted_ || k != 0.0;
}

cv::Point2d PinholeModel::normalise(cv::Point2d pixel) const {
  if (!distorted_) return {(pixel.x - cx_) / fx_, (pixel.y - cy_) / fy_};
  cv::Point2d in[1] = {pixel};
  cv::Point2d out[1];
  cv::Mat src(1, 1, CV_64FC2, in);
  cv::Mat dst(1, 1, CV_64FC2, out);
  cv::undistortPoints(src, dst, camera_matrix_, distortion_, cv::noArray(), cv::noArray(),
                      criteria());
  return out[0];
}

std::optional<Pose4> PinholeModel::solve(cv::Point2d a, cv::Point2d b) const {
  cv::Point2d na, nb;
  if (!distorted_) {
    na = {(a.x - cx_) / fx_, (a.y - cy_) / fy_};
    nb = {(b.x - cx_) / fx_, (b.y - cy_) / fy_};
  } else {
    // Both points in one call: the per-call set-up of cv::undistortPoints dominates its cost.
    cv::Point2d in[2] = {a, b};
    cv::Point2d out[2];
    cv::Mat src(1, 2, CV_64FC2, in);
    cv::Mat dst(1, 2, CV_64FC2, out);
    cv::undistortPoints(src, dst, camera_matrix_, distortion_, cv::noArray(), cv::noArray(),
                        criteria());
    na = out[0];
    nb = out[1];
  }
  const cv::Point2d d = nb - na;
  const double span = std::hypot(d.x, d.y);
  if (!(span > 1e-12) || !std::isfinite(span)) return std::nullopt;
  // Both LEDs at depth Z: P = Z (n, 1), so |P_b - P_a| = Z |n_b - n_a| = B.
  const double z_m = baseline_m_ / span;
  const cv::Point2d mid = (na + nb) * 0.5;
  Pose4 p;
  p.position_m = {mid.x * z_m, mid.y * z_m, z_m};
  p.roll_rad = std::atan2(d.y, d.x);
  return p;
}

}  // namespace vg::pose4
