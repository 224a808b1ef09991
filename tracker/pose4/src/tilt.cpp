#include "vg/pose4/tilt.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace vg::pose4 {

std::pair<cv::Point2d, cv::Point2d> project_device(const camera::CameraModel& camera,
                                                   double baseline_m, cv::Vec3d position_m,
                                                   double roll_rad, double yaw_rad) {
  const double h = baseline_m / 2;
  // R = Rz(roll) Ry(yaw) applied to (+-h, 0, 0).
  const cv::Vec3d dir(std::cos(roll_rad) * std::cos(yaw_rad),
                      std::sin(roll_rad) * std::cos(yaw_rad), -std::sin(yaw_rad));
  std::vector<cv::Point3d> pts{cv::Point3d(position_m - h * dir),
                               cv::Point3d(position_m + h * dir)};
  std::vector<cv::Point2d> img;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(camera.camera_matrix()),
                    camera.dist_coeffs(), img);
  return {img[0], img[1]};
}

std::vector<TiltError> tilt_error_curve(const Pose4Model& model, const camera::CameraModel& camera,
                                        double baseline_m, cv::Vec3d position_m,
                                        const std::vector<double>& yaws_rad) {
  std::vector<TiltError> out;
  for (double yaw : yaws_rad) {
    const auto [a, b] = project_device(camera, baseline_m, position_m, 0.0, yaw);
    const auto pose = model.solve(a, b);
    if (!pose) throw std::invalid_argument("tilt_error_curve: degenerate projection");
    out.push_back({yaw, pose->position_m - position_m, pose->roll_rad});
  }
  return out;
}

}  // namespace vg::pose4
