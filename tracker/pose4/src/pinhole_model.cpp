#include "vg/pose4/pinhole_model.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace vg::pose4 {

PinholeModel::PinholeModel(camera::CameraModel camera, double baseline_m)
    : camera_(std::move(camera)), baseline_m_(baseline_m) {
  if (!(baseline_m > 0)) throw std::invalid_argument("PinholeModel: baseline must be positive");
}

cv::Point2d PinholeModel::normalise(cv::Point2d pixel) const {
  const Eigen::Vector2d n = camera_.undistort_normalised(Eigen::Vector2d(pixel.x, pixel.y));
  return {n.x(), n.y()};
}

std::optional<Pose4> PinholeModel::solve(cv::Point2d a, cv::Point2d b) const {
  const std::array<Eigen::Vector2d, 2> px{Eigen::Vector2d(a.x, a.y), Eigen::Vector2d(b.x, b.y)};
  std::array<Eigen::Vector2d, 2> n;
  camera_.undistort_normalised(px, n);
  const cv::Point2d na(n[0].x(), n[0].y()), nb(n[1].x(), n[1].y());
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
