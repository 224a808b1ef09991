#pragma once
// The One Euro filter on orientation, on the rotation manifold (not on Euler angles): the
// angular velocity is the log map of the raw increment, omega = log(q_i q_{i-1}^-1) / dt
// (camera frame), filtered with d_cutoff; its norm sets the cutoff; the output moves from
// the previous output towards the new sample along the geodesic by the adaptive alpha,
// q_hat_i = slerp(q_hat_{i-1}, q_i, alpha). The shortest path is always taken (q ~ -q).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vg/core/clock.hpp"
#include "vg/filter/one_euro_params.hpp"

namespace vg::filter {

// Rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion, and back.
Eigen::Vector3d log_map(const Eigen::Quaterniond& q);
Eigen::Quaterniond exp_map(const Eigen::Vector3d& v);

class OneEuroRotationFilter {
 public:
  explicit OneEuroRotationFilter(OneEuroParams params = kDefaultOrientationParams,
                                 double reset_gap_s = kDefaultResetGapS);

  Eigen::Quaterniond filter(const Eigen::Quaterniond& q, Nanos stamp_ns);
  void reset() { started_ = false; }

  [[nodiscard]] const Eigen::Quaterniond& value() const { return q_hat_; }
  [[nodiscard]] const Eigen::Vector3d& angular_velocity() const { return omega_hat_; }  // rad/s

 private:
  OneEuroParams params_;
  double reset_gap_s_;
  bool started_{false};
  Nanos last_stamp_{0};
  Eigen::Quaterniond q_hat_{Eigen::Quaterniond::Identity()};
  Eigen::Quaterniond last_raw_{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d omega_hat_{Eigen::Vector3d::Zero()};
};

}  // namespace vg::filter
