#include "vg/pose6/camera_model.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace vg::pose6 {

Expected<CameraModel> CameraModel::create(const cv::Mat& camera_matrix,
                                          const cv::Mat& dist_coeffs) {
  if (camera_matrix.rows != 3 || camera_matrix.cols != 3 || camera_matrix.channels() != 1) {
    return Failure{"camera matrix must be 3x3"};
  }
  CameraModel m;
  cv::Mat k64;
  camera_matrix.convertTo(k64, CV_64F);
  cv::cv2eigen(k64, m.k_);
  if (!m.k_.allFinite()) return Failure{"camera matrix is not finite"};
  if (m.k_(2, 0) != 0.0 || m.k_(2, 1) != 0.0 || m.k_(2, 2) != 1.0 || m.k_(1, 0) != 0.0) {
    return Failure{"camera matrix must be upper triangular with K33 = 1"};
  }
  if (!(m.k_(0, 0) > 0.0) || !(m.k_(1, 1) > 0.0)) {
    return Failure{"camera focal lengths must be positive"};
  }
  m.k_inv_ = m.k_.inverse();
  if (!dist_coeffs.empty()) {
    const int n = static_cast<int>(dist_coeffs.total());
    if (n != 4 && n != 5 && n != 8) {
      return Failure{"distortion must have 4, 5 or 8 coefficients (got " + std::to_string(n) + ")"};
    }
    dist_coeffs.reshape(1, 1).convertTo(m.dist_, CV_64F);
    for (int i = 0; i < n; ++i) {
      const double v = m.dist_.at<double>(0, i);
      if (!std::isfinite(v)) return Failure{"distortion coefficient is not finite"};
      m.d_[static_cast<std::size_t>(i)] = v;
    }
  }
  return m;
}

CameraModel CameraModel::pinhole(double fu, double fv, double cu, double cv) {
  CameraModel m;
  m.k_ << fu, 0, cu, 0, fv, cv, 0, 0, 1;
  m.k_inv_ = m.k_.inverse();
  return m;
}

Eigen::Vector2d CameraModel::distorted_normalised(const Eigen::Vector2d& px) const {
  return (k_inv_ * px.homogeneous()).hnormalized();
}

std::vector<Eigen::Vector2d> CameraModel::undistort_normalised(
    std::span<const Eigen::Vector2d> px) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(px.size());
  for (const auto& p : px) out.push_back(distorted_normalised(p));
  if (dist_.empty() || out.empty()) return out;
  std::vector<cv::Point2d> in_cv, out_cv;
  in_cv.reserve(out.size());
  for (const auto& p : out) in_cv.emplace_back(p.x(), p.y());
  cv::undistortPoints(
      in_cv, out_cv, cv::Mat::eye(3, 3, CV_64F), dist_, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {out_cv[i].x, out_cv[i].y};
  return out;
}

// OpenCV's model: radial (1 + k1 r2 + k2 r4 + k3 r6) / (1 + k4 r2 + k5 r4 + k6 r6) and
// tangential p1, p2.
Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& ideal) const {
  const double x = ideal.x(), y = ideal.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const auto& d = d_;
  const double radial =
      (1 + d[0] * r2 + d[1] * r4 + d[4] * r6) / (1 + d[5] * r2 + d[6] * r4 + d[7] * r6);
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return (k_ * Eigen::Vector3d(xd, yd, 1.0)).hnormalized();
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_cam) const {
  return distort(p_cam.hnormalized());
}

}  // namespace vg::pose6
