#include "vg/synth/camera_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vg::synth {

double CameraModel::horizontal_fov_rad() const { return 2.0 * std::atan(width / (2.0 * fx())); }

cv::Point2d CameraModel::project_normalised(double x, double y) const {
  double xd = x, yd = y;
  if (!distortion.empty()) {
    const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3];
    const double k3 = distortion.size() > 4 ? distortion[4] : 0.0;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  }
  const cv::Matx33d& K = camera_matrix;
  return {K(0, 0) * xd + K(0, 1) * yd + K(0, 2), K(1, 1) * yd + K(1, 2)};
}

std::optional<cv::Point2d> CameraModel::project(const Eigen::Vector3d& p_cam) const {
  if (!(p_cam.z() > 1e-3) || !p_cam.allFinite()) return std::nullopt;
  return project_normalised(p_cam.x() / p_cam.z(), p_cam.y() / p_cam.z());
}

bool CameraModel::in_frame(const cv::Point2d& uv) const {
  return uv.x >= -0.5 && uv.x < width - 0.5 && uv.y >= -0.5 && uv.y < height - 0.5;
}

void CameraModel::validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("synthetic camera model: " + what);
  };
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    fail("image size must be 1..16384 px per side, got " + std::to_string(width) + "x" +
         std::to_string(height));
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(camera_matrix.val[i])) fail("camera matrix has a non-finite entry");
  if (!(fx() > 0.0) || !(fy() > 0.0)) fail("focal lengths must be > 0");
  if (camera_matrix(1, 0) != 0.0 || camera_matrix(2, 0) != 0.0 || camera_matrix(2, 1) != 0.0 ||
      camera_matrix(2, 2) != 1.0)
    fail("camera matrix must be [fx s cx; 0 fy cy; 0 0 1]");
  if (!distortion.empty() && distortion.size() != 4 && distortion.size() != 5)
    fail("distortion must have 0, 4 (k1 k2 p1 p2) or 5 (k1 k2 p1 p2 k3) coefficients, got " +
         std::to_string(distortion.size()));
  for (double d : distortion)
    if (!std::isfinite(d)) fail("distortion coefficient is not finite");
}

CameraModel camera_from_hfov(int width, int height, double hfov_rad,
                             std::vector<double> distortion) {
  if (!(hfov_rad > 0.0 && hfov_rad < std::numbers::pi))
    throw std::invalid_argument("horizontal FOV must be in (0, 180) degrees, got " +
                                std::to_string(hfov_rad * 180.0 / std::numbers::pi));
  CameraModel c;
  c.width = width;
  c.height = height;
  const double f = (width / 2.0) / std::tan(hfov_rad / 2.0);
  c.camera_matrix = cv::Matx33d(f, 0, (width - 1) / 2.0, 0, f, (height - 1) / 2.0, 0, 0, 1);
  c.distortion = std::move(distortion);
  c.validate();
  return c;
}

}  // namespace vg::synth
