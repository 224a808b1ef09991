#pragma once
// What a pose filter sees and gives: a stamped position and orientation (docs/design.md 4).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vg/core/clock.hpp"

namespace vg::filter {

struct PoseSample {
  Nanos stamp_ns{0};  // capture time of the frame
  Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
};

}  // namespace vg::filter
