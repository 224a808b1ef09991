#pragma once
// The synthetic camera's optics: a pinhole with OpenCV's distortion model (k1 k2 p1 p2 [k3]),
// in OpenCV's conventions (docs/design.md 4): camera frame x right, y down, z forward; pixel (u, v)
// with the origin at the centre of the top-left pixel. Projection matches cv::projectPoints,
// so cv::undistortPoints inverts it.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

namespace vg::synth {

struct CameraModel {
  int width{640};
  int height{480};
  cv::Matx33d camera_matrix{cv::Matx33d::eye()};
  std::vector<double> distortion;  // k1 k2 p1 p2 [k3]; empty = none

  double fx() const { return camera_matrix(0, 0); }
  double fy() const { return camera_matrix(1, 1); }
  double cx() const { return camera_matrix(0, 2); }
  double cy() const { return camera_matrix(1, 2); }
  double horizontal_fov_rad() const;  // 2 atan(W / (2 fx))

  // Pixel of a camera-frame point; nullopt behind (or within 1 mm of) the lens plane.
  std::optional<cv::Point2d> project(const Eigen::Vector3d& p_cam) const;
  // Pixel of a normalised image point (x/z, y/z): distortion then camera matrix.
  cv::Point2d project_normalised(double x, double y) const;
  // Inside the image area [-0.5, W - 0.5) x [-0.5, H - 0.5).
  bool in_frame(const cv::Point2d& uv) const;

  // Throws std::invalid_argument for a non-positive size or focal length, or a distortion
  // vector whose length is not 0, 4 or 5, or non-finite values.
  void validate() const;
};

// The thesis camera: square pixels, f = (W / 2) / tan(hfov / 2), principal point at the image
// centre ((W - 1) / 2, (H - 1) / 2), optional distortion. Throws std::invalid_argument on a
// non-positive size or a FOV outside (0, 180) degrees.
CameraModel camera_from_hfov(int width, int height, double hfov_rad,
                             std::vector<double> distortion = {});

}  // namespace vg::synth
