#pragma once
// Pinhole camera intrinsics with OpenCV's distortion model, in OpenCV's image convention
// (docs/design.md 4: pixel (u, v), origin at the centre of the top-left pixel).
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

namespace vg::calib {

struct CameraModel {
  cv::Matx33d camera_matrix{cv::Matx33d::eye()};
  std::vector<double> distortion;  // k1 k2 p1 p2 [k3 [k4 k5 k6 [s1..s4 [tx ty]]]]; may be empty
  int image_width{0};
  int image_height{0};

  double fx() const { return camera_matrix(0, 0); }
  double fy() const { return camera_matrix(1, 1); }
  double cx() const { return camera_matrix(0, 2); }
  double cy() const { return camera_matrix(1, 2); }
  cv::Size image_size() const { return {image_width, image_height}; }
  double horizontal_fov_deg() const;
};

// The thesis's camera model (4.x): square pixels, principal point at the image centre, focal
// length from the horizontal field of view: f = (W / 2) / tan(hfov / 2); no distortion.
CameraModel camera_from_fov(double horizontal_fov_deg, int width, int height);

}  // namespace vg::calib
