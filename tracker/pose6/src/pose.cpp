#include "vg/pose6/pose.hpp"

#include <cmath>
#include <numbers>

#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {

Expected<Pose6> make_pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  if (!rotation.allFinite() || !translation.allFinite()) return Failure{"pose is not finite"};
  const double orthogonality =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || rotation.determinant() < 0.0) {
    return Failure{"orientation is not a rotation"};
  }
  if (!(translation.z() > 0.0)) return Failure{"device is not in front of the camera"};
  Pose6 pose;
  pose.position_m = translation;
  pose.rotation = rotation;
  pose.quaternion_wxyz = quaternion_wxyz_from_rotation(rotation);
  pose.euler_deg = euler_xyz_from_rotation(rotation) * (180.0 / std::numbers::pi);
  return pose;
}

}  // namespace vg::pose6
