#pragma once
// A camera model that turns the two LED image points into the 4-DOF pose, assuming (as the
// thesis does) that the A-B baseline is perpendicular to the optical axis.
#include <optional>

#include <opencv2/core/types.hpp>

#include "vg/pose4/pose4.hpp"

namespace vg::pose4 {

class Pose4Model {
 public:
  virtual ~Pose4Model() = default;
  // Pose of the midpoint and roll of the A->B direction; nullopt when a and b coincide.
  virtual std::optional<Pose4> solve(cv::Point2d a, cv::Point2d b) const = 0;
  // Focal length in pixels (for plausibility bounds and size-based depth).
  virtual double focal_px() const = 0;
};

}  // namespace vg::pose4
