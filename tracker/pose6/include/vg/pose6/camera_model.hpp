#pragma once
// A calibrated camera: 3x3 intrinsic matrix (skew allowed) and OpenCV distortion coefficients
// (k1, k2, p1, p2[, k3[, k4, k5, k6]]), as in an OpenCV calibration file.
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

class CameraModel {
 public:
  // Fails on a non-finite or singular matrix, a last row other than (0 0 1), or a
  // distortion vector that is not 0, 4, 5 or 8 long.
  static Expected<CameraModel> create(const cv::Mat& camera_matrix, const cv::Mat& dist_coeffs);
  static CameraModel pinhole(double fu, double fv, double cu, double cv);

  // Pixels -> ideal normalised coordinates (x/z, y/z): K^-1 (with its skew), then the
  // distortion inverted iteratively (cv::undistortPoints with K = I, up to 100 iterations).
  [[nodiscard]] std::vector<Eigen::Vector2d> undistort_normalised(
      std::span<const Eigen::Vector2d> px) const;
  // The same into `out` (px.size() elements), without allocating: the distortion is inverted
  // by Newton's method on its analytic Jacobian (converges to ~1e-16 in a few steps inside
  // any real field of view); a point where Newton fails falls back to cv::undistortPoints.
  void undistort_normalised(std::span<const Eigen::Vector2d> px,
                            std::span<Eigen::Vector2d> out) const;
  // Pixels -> distorted normalised coordinates (K^-1 only).
  [[nodiscard]] Eigen::Vector2d distorted_normalised(const Eigen::Vector2d& px) const;
  // Ideal normalised -> distorted normalised -> pixels.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& ideal_normalised) const;
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
  // The pixel and its Jacobian d(pixel) / d(p_cam) (analytic, distortion included).
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam,
                                        Eigen::Matrix<double, 2, 3>& jacobian) const;
  // The pixel of project(p_cam, jacobian) to the same bits, without the Jacobian (project(p_cam)
  // divides where this multiplies by 1 / z: the last bit may differ).
  [[nodiscard]] Eigen::Vector2d project_no_jacobian(const Eigen::Vector3d& p_cam) const;

  [[nodiscard]] const Eigen::Matrix3d& k() const { return k_; }
  [[nodiscard]] const cv::Mat& dist_coeffs() const { return dist_; }  // CV_64F, 1 x n
  [[nodiscard]] double mean_focal_px() const { return 0.5 * (k_(0, 0) + k_(1, 1)); }

 private:
  // Ideal -> distorted normalised coordinates, and d(distorted) / d(ideal) when asked.
  [[nodiscard]] Eigen::Vector2d distort_normalised(const Eigen::Vector2d& ideal,
                                                   Eigen::Matrix2d* jacobian) const;
  [[nodiscard]] bool undistort_newton(const Eigen::Vector2d& distorted,
                                      Eigen::Vector2d& ideal) const;

  Eigen::Matrix3d k_{Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d k_inv_{Eigen::Matrix3d::Identity()};
  cv::Mat dist_;
  std::array<double, 8> d_{};  // k1 k2 p1 p2 k3 k4 k5 k6 (zeros when absent)
  bool rational_{false};       // k4, k5 or k6 non-zero (OpenCV's rational model)
};

}  // namespace vg::pose6
