#pragma once
// Rotation conventions of docs/design.md 4: R = Rx(rx) Ry(ry) Rz(rz), standard right-handed
// rotations (the order of thesis eq. 5.1.7, but with the standard R_Y: the thesis's printed
// R_Y is its transpose, docs/design.md 9). Quaternions are (w, x, y, z) with w >= 0.
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vg::pose6 {

// |cos(ry)| below this counts as gimbal lock: rz is then set to 0 and rx carries the rest.
inline constexpr double kGimbalLockCos = 1e-9;

Eigen::Matrix3d rotation_from_euler_xyz(const Eigen::Vector3d& angles_rad);

// (rx, ry, rz) in radians, ry in [-pi/2, pi/2], rx and rz in (-pi, pi].
Eigen::Vector3d euler_xyz_from_rotation(const Eigen::Matrix3d& r);

// Unit quaternion (w, x, y, z), sign chosen so that w >= 0.
std::array<double, 4> quaternion_wxyz_from_rotation(const Eigen::Matrix3d& r);
Eigen::Matrix3d rotation_from_quaternion_wxyz(const std::array<double, 4>& q);

// The rotation nearest to m in the Frobenius norm (SVD, determinant forced to +1).
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

// Angle (rad) of the rotation taking a to b.
double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

// Rodrigues vector <-> matrix (axis * angle).
Eigen::Matrix3d rotation_from_rotation_vector(const Eigen::Vector3d& v);
Eigen::Vector3d rotation_vector_from_rotation(const Eigen::Matrix3d& r);

}  // namespace vg::pose6
