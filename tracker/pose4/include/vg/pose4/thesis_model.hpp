#pragma once
// The thesis's 4-DOF model (eq. 4.1.1-4.1.3): total image width at the device's depth from the
// baseline in pixels, Z from the horizontal FOV, X and Y from the image position of the
// midpoint at that scale, roll from the baseline angle. No distortion, principal point at the
// image centre.
#include "vg/pose4/pose4_model.hpp"

namespace vg::pose4 {

class ThesisModel final : public Pose4Model {
 public:
  // Throws std::invalid_argument on a non-positive size, baseline, or FOV outside (0, pi).
  ThesisModel(int image_width, int image_height, double hfov_rad, double baseline_m);

  std::optional<Pose4> solve(cv::Point2d a, cv::Point2d b) const override;
  double focal_px() const override { return focal_px_; }

 private:
  double width_px_;
  double centre_u_, centre_v_;
  double tan_half_fov_;
  double baseline_m_;
  double focal_px_;
};

}  // namespace vg::pose4
