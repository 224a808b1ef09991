#include "vg/pose4/camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vg::pose4 {

CameraModel camera_from_fov(int width, int height, double hfov_rad) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera size must be positive");
  if (!(hfov_rad > 0 && hfov_rad < std::numbers::pi))
    throw std::invalid_argument("horizontal FOV must be in (0, 180) degrees");
  const double f = width / (2.0 * std::tan(hfov_rad / 2));
  CameraModel c;
  c.width = width;
  c.height = height;
  c.camera_matrix = cv::Matx33d(f, 0, (width - 1) / 2.0, 0, f, (height - 1) / 2.0, 0, 0, 1);
  return c;
}

double horizontal_fov(const CameraModel& camera) {
  return 2 * std::atan(camera.width / (2 * camera.fx()));
}

}  // namespace vg::pose4
