#pragma once
// The calibrated 4-DOF model: undistort both LED points (cv::undistortPoints, iterated to
// convergence), then intersect their rays with the plane Z = const in which the 100 mm baseline
// lies: Z = B / |n_b - n_a| in normalised coordinates, exactly, for a perpendicular baseline.
#include <opencv2/core/mat.hpp>

#include "vg/pose4/camera.hpp"
#include "vg/pose4/pose4_model.hpp"

namespace vg::pose4 {

class PinholeModel final : public Pose4Model {
 public:
  // Throws std::invalid_argument on a non-positive focal length or baseline.
  PinholeModel(const CameraModel& camera, double baseline_m);

  std::optional<Pose4> solve(cv::Point2d a, cv::Point2d b) const override;
  double focal_px() const override { return focal_px_; }

  // Undistorted normalised coordinates of an image point (x/z, y/z of its ray).
  cv::Point2d normalise(cv::Point2d pixel) const;

 private:
  cv::Mat camera_matrix_;
  cv::Mat distortion_;
  bool distorted_;
  double fx_, fy_, cx_, cy_;
  double baseline_m_;
  double focal_px_;
};

}  // namespace vg::pose4
