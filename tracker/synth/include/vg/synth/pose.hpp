#pragma once
// A rigid pose: the device frame expressed in the camera frame, p_cam = R p_dev + t (docs/design.md
// 4). Euler angles follow R = Rx(rx) Ry(ry) Rz(rz), standard right-handed rotations.
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vg::synth {

struct Pose {
  Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d t{0.0, 0.0, 0.5};

  Eigen::Vector3d apply(const Eigen::Vector3d& p_dev) const { return R * p_dev + t; }

  static Pose from_euler(double rx, double ry, double rz, const Eigen::Vector3d& t);  // radians
  static Pose from_euler_deg(double rx_deg, double ry_deg, double rz_deg, const Eigen::Vector3d& t);

  std::array<double, 3> euler_rad() const;  // (rx, ry, rz), ry in [-90, 90] degrees
  std::array<double, 3> euler_deg() const;
  std::array<double, 4> quaternion_wxyz() const;  // unit, w >= 0
};

// Interpolates position linearly and orientation by slerp; s in [0, 1].
Pose interpolate(const Pose& a, const Pose& b, double s);

}  // namespace vg::synth
