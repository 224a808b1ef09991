#pragma once
// The error the perpendicular-baseline assumption makes when the device is tilted out of the
// image plane. Yaw about the device y axis brings one LED nearer and foreshortens the baseline
// by about cos(yaw), so Z grows by about Z (1/cos(yaw) - 1); pitch about the device x axis
// (the baseline itself) changes nothing.
#include <utility>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pose4_model.hpp"

namespace vg::pose4 {

struct TiltError {
  double yaw_rad{0};
  cv::Vec3d position_error_m;  // estimated - true
  double roll_error_rad{0};
};

// Image points of LEDs A and B for the device at `position` with roll about camera z, then yaw
// about the device y axis (R = Rz(roll) Ry(yaw)), through the camera (with its distortion).
std::pair<cv::Point2d, cv::Point2d> project_device(const camera::CameraModel& camera,
                                                   double baseline_m, cv::Vec3d position_m,
                                                   double roll_rad, double yaw_rad);

// Noise-free error of `model` for each yaw, the device at `position_m` with zero roll.
std::vector<TiltError> tilt_error_curve(const Pose4Model& model, const camera::CameraModel& camera,
                                        double baseline_m, cv::Vec3d position_m,
                                        const std::vector<double>& yaws_rad);

}  // namespace vg::pose4
