#pragma once
// The calibrated 4-DOF model: undistort both LED points (the camera model's Newton inversion),
// then intersect their rays with the plane Z = const in which the 100 mm baseline lies:
// Z = B / |n_b - n_a| in normalised coordinates, exactly, for a perpendicular baseline.
#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pose4_model.hpp"

namespace vg::pose4 {

class PinholeModel final : public Pose4Model {
 public:
  // Throws std::invalid_argument on a non-positive baseline.
  PinholeModel(camera::CameraModel camera, double baseline_m);

  std::optional<Pose4> solve(cv::Point2d a, cv::Point2d b) const override;
  double focal_px() const override { return camera_.fx(); }

  // Undistorted normalised coordinates of an image point (x/z, y/z of its ray).
  cv::Point2d normalise(cv::Point2d pixel) const;

 private:
  camera::CameraModel camera_;
  double baseline_m_;
};

}  // namespace vg::pose4
