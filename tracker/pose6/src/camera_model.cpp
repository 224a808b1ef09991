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
    m.rational_ = m.d_[5] != 0.0 || m.d_[6] != 0.0 || m.d_[7] != 0.0;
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
  std::vector<Eigen::Vector2d> out(px.size());
  undistort_normalised(px, out);
  return out;
}

void CameraModel::undistort_normalised(std::span<const Eigen::Vector2d> px,
                                       std::span<Eigen::Vector2d> out) const {
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d d = distorted_normalised(px[i]);
    if (dist_.empty()) {
      out[i] = d;
      continue;
    }
    if (undistort_newton(d, out[i])) continue;
    const std::vector<cv::Point2d> in_cv{{d.x(), d.y()}};
    std::vector<cv::Point2d> out_cv;
    cv::undistortPoints(
        in_cv, out_cv, cv::Mat::eye(3, 3, CV_64F), dist_, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
    out[i] = {out_cv[0].x, out_cv[0].y};
  }
}

// Newton's method on distort_normalised(x) = distorted, from x = distorted.
bool CameraModel::undistort_newton(const Eigen::Vector2d& distorted, Eigen::Vector2d& ideal) const {
  Eigen::Vector2d x = distorted;
  Eigen::Matrix2d j;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Eigen::Vector2d f = distort_normalised(x, &j) - distorted;
    const double det = j.determinant();
    if (!(det > 1e-12) || !f.allFinite()) return false;  // folded or non-finite model here
    const Eigen::Vector2d step = j.inverse() * f;
    x -= step;
    // Quadratic convergence: after a step below 1e-13 the error is far below double precision.
    if (step.squaredNorm() <= 1e-26 * (1.0 + x.squaredNorm())) {
      ideal = x;
      return x.allFinite() && (distort_normalised(x, nullptr) - distorted).norm() < 1e-12;
    }
  }
  return false;
}

// OpenCV's model: radial (1 + k1 r2 + k2 r4 + k3 r6) / (1 + k4 r2 + k5 r4 + k6 r6) and
// tangential p1, p2.
Eigen::Vector2d CameraModel::distort_normalised(const Eigen::Vector2d& ideal,
                                                Eigen::Matrix2d* jacobian) const {
  const double x = ideal.x(), y = ideal.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const auto& d = d_;
  const double num = 1 + d[0] * r2 + d[1] * r4 + d[4] * r6;
  // Without k4..k6 the denominator is exactly 1: the divisions below would change no bit.
  const double den = rational_ ? 1 + d[5] * r2 + d[6] * r4 + d[7] * r6 : 1.0;
  const double radial = rational_ ? num / den : num;
  const Eigen::Vector2d out(x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
                            y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y);
  if (jacobian) {
    // d radial / d r2, then the chain through r2 = x^2 + y^2.
    const double dnum = d[0] + 2 * d[1] * r2 + 3 * d[4] * r4;
    const double dden = d[5] + 2 * d[6] * r2 + 3 * d[7] * r4;
    const double dradial = rational_ ? (dnum * den - num * dden) / (den * den) : dnum;
    const double cross = 2 * x * y * dradial + 2 * d[2] * x + 2 * d[3] * y;
    (*jacobian) << radial + 2 * x * x * dradial + 2 * d[2] * y + 6 * d[3] * x, cross, cross,
        radial + 2 * y * y * dradial + 6 * d[2] * y + 2 * d[3] * x;
  }
  return out;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& ideal) const {
  return (k_ * distort_normalised(ideal, nullptr).homogeneous()).hnormalized();
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_cam) const {
  return distort(p_cam.hnormalized());
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p_cam,
                                     Eigen::Matrix<double, 2, 3>& jacobian) const {
  const double iz = 1.0 / p_cam.z();
  const Eigen::Vector2d ideal(p_cam.x() * iz, p_cam.y() * iz);
  Eigen::Matrix2d dd;
  const Eigen::Vector2d distorted = distort_normalised(ideal, &dd);
  // d ideal / d p_cam = [1/z 0 -x/z^2; 0 1/z -y/z^2]; pixels = K(0:2, 0:2) distorted + K(0:2, 2).
  Eigen::Matrix<double, 2, 3> dideal;
  dideal << iz, 0, -ideal.x() * iz, 0, iz, -ideal.y() * iz;
  jacobian = k_.topLeftCorner<2, 2>() * dd * dideal;
  return k_.topLeftCorner<2, 2>() * distorted + k_.topRightCorner<2, 1>();
}

Eigen::Vector2d CameraModel::project_no_jacobian(const Eigen::Vector3d& p_cam) const {
  const double iz = 1.0 / p_cam.z();
  const Eigen::Vector2d ideal(p_cam.x() * iz, p_cam.y() * iz);
  const Eigen::Vector2d distorted = distort_normalised(ideal, nullptr);
  return k_.topLeftCorner<2, 2>() * distorted + k_.topRightCorner<2, 1>();
}

}  // namespace vg::pose6
