#include "vg/calib/camera_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vg::calib {

double CameraModel::horizontal_fov_deg() const {
  if (fx() <= 0 || image_width <= 0) return 0;
  return 2.0 * std::atan(image_width / (2.0 * fx())) * 180.0 / std::numbers::pi;
}

CameraModel camera_from_fov(double horizontal_fov_deg, int width, int height) {
  if (!(horizontal_fov_deg > 0 && horizontal_fov_deg < 180))
    throw std::invalid_argument("field of view must be in (0, 180) degrees, got " +
                                std::to_string(horizontal_fov_deg));
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  const double f = (width / 2.0) / std::tan(horizontal_fov_deg * std::numbers::pi / 360.0);
  CameraModel m;
  // Centre of the image in OpenCV's pixel convention (centre of pixel (0,0) is the origin).
  m.camera_matrix = cv::Matx33d(f, 0, (width - 1) / 2.0, 0, f, (height - 1) / 2.0, 0, 0, 1);
  m.image_width = width;
  m.image_height = height;
  return m;
}

}  // namespace vg::calib
