#pragma once
// The camera model every module shares: a pinhole with skew and OpenCV's distortion model, for
// one image size, in OpenCV's conventions (docs/design.md 4): camera frame x right, y down,
// z forward; pixel (u, v) with the origin at the centre of the top-left pixel. Projection is
// OpenCV's (cv::projectPoints gives the same pixels), undistortion its inverse. docs/camera.md.
#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

namespace vg::camera {

// A camera that cannot exist: the message names the parameter.
class CameraError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// K = [fx skew cx; 0 fy cy; 0 0 1], in pixels.
struct Intrinsics {
  double fx{0};
  double fy{0};
  double cx{0};
  double cy{0};
  double skew{0};
};

class CameraModel {
 public:
  // Throws CameraError on a non-positive or non-finite focal length, a non-finite principal
  // point or skew, a non-positive image size, or a distortion vector that is not 0, 4, 5 or 8
  // long (k1 k2 p1 p2 [k3 [k4 k5 k6]]: OpenCV's thin-prism and tilt terms are not modelled)
  // or has a non-finite value. Only the structure is checked; distortion_check.hpp tells
  // whether the distortion is one of a real lens.
  CameraModel(const Intrinsics& intrinsics, cv::Size image_size,
              std::vector<double> distortion = {});
  // From OpenCV's matrices (any depth, 1 channel): a 3x3 camera matrix whose last row is
  // (0 0 1) and K21 = 0, and a 1xN or Nx1 distortion vector (empty: none).
  static CameraModel from_opencv(cv::InputArray camera_matrix, cv::InputArray distortion,
                                 cv::Size image_size);

  [[nodiscard]] double fx() const { return k_(0, 0); }
  [[nodiscard]] double fy() const { return k_(1, 1); }
  [[nodiscard]] double cx() const { return k_(0, 2); }
  [[nodiscard]] double cy() const { return k_(1, 2); }
  [[nodiscard]] double skew() const { return k_(0, 1); }
  [[nodiscard]] Intrinsics intrinsics() const { return {fx(), fy(), cx(), cy(), skew()}; }
  [[nodiscard]] double mean_focal_px() const { return 0.5 * (k_(0, 0) + k_(1, 1)); }
  [[nodiscard]] cv::Matx33d camera_matrix() const;
  [[nodiscard]] const Eigen::Matrix3d& k() const { return k_; }
  // As given (0, 4, 5 or 8 values); dist_coeffs() is the same as CV_64F 1 x n (empty: none).
  [[nodiscard]] const std::vector<double>& distortion() const { return distortion_; }
  [[nodiscard]] const cv::Mat& dist_coeffs() const { return dist_; }
  // Some coefficient is non-zero.
  [[nodiscard]] bool has_distortion() const { return distorted_; }
  [[nodiscard]] cv::Size image_size() const { return size_; }
  [[nodiscard]] int width() const { return size_.width; }
  [[nodiscard]] int height() const { return size_.height; }
  // 2 atan(W / (2 fx)), radians; the distortion is not taken into account.
  [[nodiscard]] double horizontal_fov_rad() const;
  // Inside the image area [-0.5, W - 0.5) x [-0.5, H - 0.5).
  [[nodiscard]] bool in_frame(const cv::Point2d& uv) const;

  // Camera-frame point -> pixel: x/z, y/z, distortion, K.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
  // The pixel and its Jacobian d(pixel) / d(p_cam) (analytic, distortion included).
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam,
                                        Eigen::Matrix<double, 2, 3>& jacobian) const;
  // The pixel of project(p_cam, jacobian) to the same bits, without the Jacobian (project(p_cam)
  // divides where this multiplies by 1 / z: the last bit may differ).
  [[nodiscard]] Eigen::Vector2d project_no_jacobian(const Eigen::Vector3d& p_cam) const;
  // project(p_cam), or nullopt for a point behind (or within 1 mm of) the lens plane or not
  // finite.
  [[nodiscard]] std::optional<cv::Point2d> project_in_front(const Eigen::Vector3d& p_cam) const;
  // Ideal normalised (x/z, y/z) -> distorted normalised -> pixels.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& ideal_normalised) const;

  // Pixels -> distorted normalised coordinates (K^-1 only).
  [[nodiscard]] Eigen::Vector2d distorted_normalised(const Eigen::Vector2d& px) const;
  // Pixels -> ideal normalised coordinates: K^-1 (with its skew), then the distortion inverted
  // by Newton's method on its analytic Jacobian (converges to ~1e-16 in a few steps inside any
  // real field of view); a point where Newton fails falls back to cv::undistortPoints (K = I,
  // up to 100 iterations).
  [[nodiscard]] std::vector<Eigen::Vector2d> undistort_normalised(
      std::span<const Eigen::Vector2d> px) const;
  // The same into `out` (px.size() elements), without allocating.
  void undistort_normalised(std::span<const Eigen::Vector2d> px,
                            std::span<Eigen::Vector2d> out) const;
  [[nodiscard]] Eigen::Vector2d undistort_normalised(const Eigen::Vector2d& px) const;

 private:
  CameraModel() = default;
  void check_and_finish();
  // Ideal -> distorted normalised coordinates, and d(distorted) / d(ideal) when asked.
  [[nodiscard]] Eigen::Vector2d distort_normalised(const Eigen::Vector2d& ideal,
                                                   Eigen::Matrix2d* jacobian) const;
  [[nodiscard]] bool undistort_newton(const Eigen::Vector2d& distorted,
                                      Eigen::Vector2d& ideal) const;

  Eigen::Matrix3d k_{Eigen::Matrix3d::Identity()};
  Eigen::Matrix3d k_inv_{Eigen::Matrix3d::Identity()};
  cv::Size size_;
  std::vector<double> distortion_;
  cv::Mat dist_;
  std::array<double, 8> d_{};  // k1 k2 p1 p2 k3 k4 k5 k6 (zeros when absent)
  bool rational_{false};       // k4, k5 or k6 non-zero (OpenCV's rational model)
  bool distorted_{false};
};

// The thesis's camera (4.1): square pixels, f = (W / 2) / tan(hfov / 2), the principal point
// at the image centre ((W - 1) / 2, (H - 1) / 2 in the pixel convention above), and the given
// distortion (none by default). The FOV is in radians. Throws CameraError on a FOV outside
// (0, pi) or what the constructor refuses.
CameraModel from_fov(int width, int height, double hfov_rad, std::vector<double> distortion = {});

}  // namespace vg::camera
