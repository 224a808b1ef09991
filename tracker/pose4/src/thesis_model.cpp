#include "vg/pose4/thesis_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vg::pose4 {

ThesisModel::ThesisModel(int image_width, int image_height, double hfov_rad, double baseline_m)
    : width_px_(image_width),
      centre_u_((image_width - 1) / 2.0),
      centre_v_((image_height - 1) / 2.0),
      tan_half_fov_(std::tan(hfov_rad / 2)),
      baseline_m_(baseline_m),
      focal_px_(image_width / (2 * std::tan(hfov_rad / 2))) {
  if (image_width <= 0 || image_height <= 0)
    throw std::invalid_argument("ThesisModel: image size must be positive");
  if (!(hfov_rad > 0 && hfov_rad < std::numbers::pi))
    throw std::invalid_argument("ThesisModel: horizontal FOV must be in (0, 180) degrees");
  if (!(baseline_m > 0)) throw std::invalid_argument("ThesisModel: baseline must be positive");
}

std::optional<Pose4> ThesisModel::solve(cv::Point2d a, cv::Point2d b) const {
  const cv::Point2d d = b - a;
  const double baseline_px = std::hypot(d.x, d.y);
  if (!(baseline_px > 1e-9)) return std::nullopt;
  const double tiw_m = width_px_ / baseline_px * baseline_m_;  // eq. 4.1.1
  const double z_m = (tiw_m / 2) / tan_half_fov_;              // eq. 4.1.3
  const double metres_per_px = tiw_m / width_px_;              // the same scale across the image
  const cv::Point2d mid = (a + b) * 0.5;
  Pose4 p;
  p.position_m = {(mid.x - centre_u_) * metres_per_px, (mid.y - centre_v_) * metres_per_px, z_m};
  p.roll_rad = std::atan2(d.y, d.x);
  return p;
}

}  // namespace vg::pose4
