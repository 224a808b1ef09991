#pragma once
// Exact synthetic views for the fusion tests: the 6-DOF pattern (docs/design.md 4) seen by
// cameras around it, projected without noise or with gaussian noise of a given pixel sigma.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "vg/fusion/fuser.hpp"
#include "vg/synth/rig.hpp"

namespace vg::fusion::test {

inline constexpr double kFocalPx = 900.0;  // normalised sigma = px / focal

inline std::vector<Eigen::Vector3d> pattern() {
  return {
      {-0.025, -0.018, 0}, {-0.04, -0.03, 0}, {0.04, -0.03, 0}, {0.04, 0.03, 0}, {-0.04, 0.03, 0}};
}

inline double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

inline RigidPose pose(double rx, double ry, double rz, const Eigen::Vector3d& t) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(deg(rx), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(deg(ry), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(deg(rz), Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return {r, t};
}

inline RigidPose inverse(const RigidPose& p) {
  return {p.rotation.transpose(), -(p.rotation.transpose() * p.translation)};
}

inline RigidPose compose(const RigidPose& a, const RigidPose& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

// A camera at `distance` from `centre`, at `yaw` degrees about the world's y axis from the
// world's -z side, looking at the centre (image y down).
inline RigidPose camera_around(const Eigen::Vector3d& centre, double distance, double yaw) {
  const Eigen::Vector3d position =
      centre + distance * Eigen::Vector3d(std::sin(deg(yaw)), 0, -std::cos(deg(yaw)));
  const synth::Pose p = synth::look_at(position, centre);  // the synthetic rig's placement
  return {p.R, p.t};
}

// The points camera `cam` (world pose) sees of the device at `device` (world pose), with
// gaussian noise of `noise_px` (0: exact); sigma is `sigma_px` in normalised units.
inline std::vector<ViewPoint> project(const RigidPose& cam, const RigidPose& device,
                                      double noise_px, double sigma_px, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ViewPoint> out;
  for (const auto& m : pattern()) {
    const Eigen::Vector3d pc =
        cam.rotation.transpose() * (device.rotation * m + device.translation - cam.translation);
    Eigen::Vector2d xy = pc.head<2>() / pc.z();
    if (noise_px > 0) xy += Eigen::Vector2d(n(rng), n(rng)) * noise_px / kFocalPx;
    out.push_back({m, xy, sigma_px / kFocalPx});
  }
  return out;
}

// An observation of camera `id` with its single-view pose (the truth, or `single` if given).
inline Observation observe(const std::string& id, std::int64_t stamp, const RigidPose& cam,
                           const RigidPose& device, double noise_px, std::mt19937& rng,
                           const RigidPose* single = nullptr) {
  Observation o;
  o.camera = id;
  o.capture_ns = stamp;
  o.tracking = true;
  o.camera_from_device = single ? *single : compose(inverse(cam), device);
  o.points = project(cam, device, noise_px, 0.05, rng);
  return o;
}

inline double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / 3.14159265358979323846;
}

}  // namespace vg::fusion::test
