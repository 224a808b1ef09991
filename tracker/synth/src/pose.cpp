#include "vg/synth/pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vg::synth {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Pose Pose::from_euler(double rx, double ry, double rz, const Eigen::Vector3d& t) {
  Pose p;
  p.R = (Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
  p.t = t;
  return p;
}

Pose Pose::from_euler_deg(double rx_deg, double ry_deg, double rz_deg, const Eigen::Vector3d& t) {
  return from_euler(rx_deg * kDeg, ry_deg * kDeg, rz_deg * kDeg, t);
}

std::array<double, 3> Pose::euler_rad() const {
  // R = Rx(a) Ry(b) Rz(c): R02 = sin b, R12 = -sin a cos b, R22 = cos a cos b,
  // R01 = -cos b sin c, R00 = cos b cos c.
  const double sb = std::clamp(R(0, 2), -1.0, 1.0);
  const double b = std::asin(sb);
  if (std::abs(sb) > 1.0 - 1e-12) {  // gimbal lock: put all of the x/z rotation into a
    const double a = std::atan2(R(2, 1), R(1, 1));
    return {a, b, 0.0};
  }
  return {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
}

std::array<double, 3> Pose::euler_deg() const {
  const auto e = euler_rad();
  return {e[0] / kDeg, e[1] / kDeg, e[2] / kDeg};
}

std::array<double, 4> Pose::quaternion_wxyz() const {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return {q.w(), q.x(), q.y(), q.z()};
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose p;
  const Eigen::Quaterniond qa(a.R), qb(b.R);
  p.R = qa.slerp(s, qb).toRotationMatrix();
  p.t = (1.0 - s) * a.t + s * b.t;
  return p;
}

}  // namespace vg::synth
