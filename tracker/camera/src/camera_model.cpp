#include "vg/camera/camera_model.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <opencv2/calib3d.hpp>

namespace vg::camera {
namespace {

[[noreturn]] void fail(const std::string& what) { throw CameraError("camera model: " + what); }

}  // namespace

CameraModel::CameraModel(const Intrinsics& intrinsics, cv::Size image_size,
                         std::vector<double> distortion)
    : size_(image_size), distortion_(std::move(distortion)) {
  k_ << intrinsics.fx, intrinsics.skew, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1;
  check_and_finish();
}

CameraModel CameraModel::from_opencv(cv::InputArray camera_matrix, cv::InputArray distortion,
                                     cv::Size image_size) {
  const cv::Mat k = camera_matrix.getMat();
  if (k.rows != 3 || k.cols != 3 || k.channels() != 1)
    fail("camera matrix must be 3x3, got " + std::to_string(k.rows) + "x" + std::to_string(k.cols) +
         "x" + std::to_string(k.channels()));
  cv::Mat k64;
  k.convertTo(k64, CV_64F);
  if (k64.at<double>(1, 0) != 0.0 || k64.at<double>(2, 0) != 0.0 || k64.at<double>(2, 1) != 0.0 ||
      k64.at<double>(2, 2) != 1.0)
    fail("camera matrix must be [fx s cx; 0 fy cy; 0 0 1]");
  CameraModel m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.k_(r, c) = k64.at<double>(r, c);
  m.size_ = image_size;
  const cv::Mat d = distortion.getMat();
  if (!d.empty()) {
    if (d.channels() != 1 || (d.rows != 1 && d.cols != 1))
      fail("distortion must be a 1xN or Nx1 single-channel matrix");
    cv::Mat d64;
    d.reshape(1, 1).convertTo(d64, CV_64F);
    m.distortion_.assign(d64.begin<double>(), d64.end<double>());
  }
  m.check_and_finish();
  return m;
}

void CameraModel::check_and_finish() {
  if (size_.width <= 0 || size_.height <= 0)
    fail("image size must be positive, got " + std::to_string(size_.width) + "x" +
         std::to_string(size_.height));
  if (!k_.allFinite()) fail("camera matrix is not finite");
  if (!(fx() > 0.0) || !(fy() > 0.0))
    fail("focal lengths must be positive, got fx " + std::to_string(fx()) + ", fy " +
         std::to_string(fy()));
  const std::size_t n = distortion_.size();
  if (n != 0 && n != 4 && n != 5 && n != 8)
    fail("distortion must have 0, 4 (k1 k2 p1 p2), 5 (+ k3) or 8 (+ k4 k5 k6) coefficients, got " +
         std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(distortion_[i])) fail("distortion coefficient is not finite");
    d_[i] = distortion_[i];
    distorted_ = distorted_ || distortion_[i] != 0.0;
  }
  rational_ = d_[5] != 0.0 || d_[6] != 0.0 || d_[7] != 0.0;
  if (n != 0) dist_ = cv::Mat(distortion_, true).reshape(1, 1);
  k_inv_ = k_.inverse();
}

cv::Matx33d CameraModel::camera_matrix() const {
  return {k_(0, 0), k_(0, 1), k_(0, 2), k_(1, 0), k_(1, 1), k_(1, 2), k_(2, 0), k_(2, 1), k_(2, 2)};
}

double CameraModel::horizontal_fov_rad() const {
  return 2.0 * std::atan(size_.width / (2.0 * fx()));
}

bool CameraModel::in_frame(const cv::Point2d& uv) const {
  return uv.x >= -0.5 && uv.x < size_.width - 0.5 && uv.y >= -0.5 && uv.y < size_.height - 0.5;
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

Eigen::Vector2d CameraModel::undistort_normalised(const Eigen::Vector2d& px) const {
  Eigen::Vector2d out;
  undistort_normalised(std::span<const Eigen::Vector2d>(&px, 1),
                       std::span<Eigen::Vector2d>(&out, 1));
  return out;
}

void CameraModel::undistort_normalised(std::span<const Eigen::Vector2d> px,
                                       std::span<Eigen::Vector2d> out) const {
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d d = distorted_normalised(px[i]);
    if (!distorted_) {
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

std::optional<cv::Point2d> CameraModel::project_in_front(const Eigen::Vector3d& p_cam) const {
  if (!(p_cam.z() > 1e-3) || !p_cam.allFinite()) return std::nullopt;
  const Eigen::Vector2d uv = project(p_cam);
  return cv::Point2d(uv.x(), uv.y());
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

CameraModel from_fov(int width, int height, double hfov_rad, std::vector<double> distortion) {
  if (!(hfov_rad > 0.0 && hfov_rad < std::numbers::pi))
    throw CameraError("camera model: horizontal FOV must be in (0, 180) degrees, got " +
                      std::to_string(hfov_rad * 180.0 / std::numbers::pi));
  const double f = (width / 2.0) / std::tan(hfov_rad / 2.0);
  return CameraModel({f, f, (width - 1) / 2.0, (height - 1) / 2.0, 0.0}, {width, height},
                     std::move(distortion));
}

}  // namespace vg::camera
