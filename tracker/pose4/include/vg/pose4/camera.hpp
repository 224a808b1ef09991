#pragma once
// What the 4-DOF pose knows of the camera: the thesis's horizontal FOV only (principal point at
// the image centre), or a calibrated pinhole with distortion (OpenCV's model).
#include <vector>

#include <opencv2/core/matx.hpp>

namespace vg::pose4 {

struct CameraModel {
  int width{640};
  int height{480};
  cv::Matx33d camera_matrix{cv::Matx33d::eye()};
  std::vector<double> distortion;  // OpenCV order k1 k2 p1 p2 [k3 ...]; empty = none

  double fx() const { return camera_matrix(0, 0); }
  double fy() const { return camera_matrix(1, 1); }
  double cx() const { return camera_matrix(0, 2); }
  double cy() const { return camera_matrix(1, 2); }
};

// The thesis camera: square pixels, f from the horizontal FOV (f = W / (2 tan(FOV/2))), the
// principal point at the image centre ((W-1)/2, (H-1)/2 in OpenCV pixel coordinates), no
// distortion. Throws std::invalid_argument on a non-positive size or FOV outside (0, pi).
CameraModel camera_from_fov(int width, int height, double hfov_rad);

// Horizontal FOV implied by a camera matrix (2 atan(W / (2 fx))).
double horizontal_fov(const CameraModel& camera);

}  // namespace vg::pose4
