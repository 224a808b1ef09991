#pragma once
// The reprojection error of one device point seen by one camera, both posed in a common frame,
// and its Jacobians: what the rig calibration's bundle adjustment (tracker/calib) and the
// several-camera fusion (tracker/fusion) minimise. Header-only, Eigen only.
//   p_cam = Rc^T (Rd m + td - tc),  r = ((x/z, y/z) of p_cam - n) / sigma
// with (Rd, td) the device's pose and (Rc, tc) the camera's pose in the common frame, m the
// point in the device frame, n its undistorted normalised image point and sigma its standard
// deviation. Rotations are updated on the left: R <- exp([dw]x) R, t <- t + dt.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vg::camera {

using Mat26 = Eigen::Matrix<double, 2, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

inline Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// A rigid transform p_a = R p_b + t.
struct RigidPose {
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d translation{Eigen::Vector3d::Zero()};
};

// The left update of `pose` by d = (dw, dt).
inline void left_update(RigidPose& pose, const Vec6& d) {
  pose.rotation = exp_so3(d.head<3>()) * pose.rotation;
  pose.translation += d.tail<3>();
}

// The weighted residual; false when the point is not in front of the camera (r untouched).
inline bool reprojection_residual(const RigidPose& device, const RigidPose& cam,
                                  const Eigen::Vector3d& model_m, const Eigen::Vector2d& normalised,
                                  double sigma, Eigen::Vector2d& r) {
  const Eigen::Vector3d pc =
      cam.rotation.transpose() * (device.rotation * model_m + device.translation - cam.translation);
  if (!(pc.z() > 1e-6)) return false;
  r = (pc.head<2>() / pc.z() - normalised) / sigma;
  return true;
}

// d(residual) / d(device's dw, dt) into jd and, when jc is given, d / d(camera's dw, dt).
inline void reprojection_jacobians(const RigidPose& device, const RigidPose& cam,
                                   const Eigen::Vector3d& model_m, double sigma, Mat26& jd,
                                   Mat26* jc = nullptr) {
  const Eigen::Vector3d rm = device.rotation * model_m;
  const Eigen::Vector3d d = rm + device.translation - cam.translation;
  const Eigen::Matrix3d rt = cam.rotation.transpose();
  const Eigen::Vector3d pc = rt * d;
  Eigen::Matrix<double, 2, 3> proj;  // d(x/z, y/z) / d(p_cam)
  proj << 1 / pc.z(), 0, -pc.x() / (pc.z() * pc.z()), 0, 1 / pc.z(), -pc.y() / (pc.z() * pc.z());
  const Eigen::Matrix<double, 2, 3> a = proj * rt / sigma;
  jd.leftCols<3>() = -a * skew(rm);
  jd.rightCols<3>() = a;
  if (jc == nullptr) return;
  jc->leftCols<3>() = a * skew(d);
  jc->rightCols<3>() = -a;
}

}  // namespace vg::camera
