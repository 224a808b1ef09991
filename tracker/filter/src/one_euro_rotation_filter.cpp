#include "vg/filter/one_euro_rotation_filter.hpp"

#include <cmath>

#include "vg/filter/one_euro_filter.hpp"

namespace vg::filter {

Eigen::Vector3d log_map(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();  // small-angle limit
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond exp_map(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

OneEuroRotationFilter::OneEuroRotationFilter(OneEuroParams params, double reset_gap_s)
    : params_(params), reset_gap_s_(reset_gap_s) {}

Eigen::Quaterniond OneEuroRotationFilter::filter(const Eigen::Quaterniond& q_in, Nanos stamp_ns) {
  const Eigen::Quaterniond q = q_in.normalized();
  if (!started_ || seconds_between(last_stamp_, stamp_ns) > reset_gap_s_) {
    q_hat_ = q;
    last_raw_ = q;
    omega_hat_.setZero();
    last_stamp_ = stamp_ns;
    started_ = true;
    return q_hat_;
  }
  const double dt = seconds_between(last_stamp_, stamp_ns);
  if (!(dt > 0.0)) return q_hat_;
  const Eigen::Vector3d omega = log_map(q * last_raw_.conjugate()) / dt;
  omega_hat_ += smoothing_alpha(params_.d_cutoff_hz, dt) * (omega - omega_hat_);
  const double cutoff = params_.min_cutoff_hz + params_.beta * omega_hat_.norm();
  const double alpha = smoothing_alpha(cutoff, dt);
  q_hat_ = (exp_map(alpha * log_map(q * q_hat_.conjugate())) * q_hat_).normalized();
  last_raw_ = q;
  last_stamp_ = stamp_ns;
  return q_hat_;
}

}  // namespace vg::filter
