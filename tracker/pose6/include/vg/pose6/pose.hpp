#pragma once
// A 6-DOF pose: the device frame in the camera frame, p_cam = R p_dev + t (docs/design.md 4).
#include <array>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

struct Pose6 {
  Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};  // t, metres (device file units)
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
  std::array<double, 4> quaternion_wxyz{1.0, 0.0, 0.0, 0.0};
  Eigen::Vector3d euler_deg{Eigen::Vector3d::Zero()};  // (rx, ry, rz), R = Rx Ry Rz
  double reprojection_rms_px{0.0};
  int points_used{0};
};

// Builds the output forms from R and t; fails on a non-finite value, a matrix that is not a
// rotation, or a device that is not in front of the camera (t_z <= 0).
Expected<Pose6> make_pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

}  // namespace vg::pose6
