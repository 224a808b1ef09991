#pragma once
// The One Euro filter on an N-vector (N = 1 for a scalar). The speed that raises the cutoff
// is the norm of the filtered derivative, so all components share one cutoff and a moving
// point is not bent off its direction. The derivative is taken from the previous raw value,
// as in the authors' reference implementation. Time stamps are monotonic nanoseconds.
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "vg/core/clock.hpp"
#include "vg/filter/one_euro_params.hpp"

namespace vg::filter {

// Smoothing factor of a first-order low-pass of cutoff fc sampled every dt seconds.
inline double smoothing_alpha(double cutoff_hz, double dt_s) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + tau / dt_s);
}

inline double seconds_between(Nanos from, Nanos to) {
  return static_cast<double>(to - from) * 1e-9;
}

template <int N>
class OneEuroFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  explicit OneEuroFilter(OneEuroParams params = {}, double reset_gap_s = kDefaultResetGapS)
      : params_(params), reset_gap_s_(reset_gap_s) {}

  // Filters x taken at stamp_ns. A stamp not after the previous one leaves the state alone
  // and returns the previous output; a gap over reset_gap_s restarts the filter.
  Vector filter(const Vector& x, Nanos stamp_ns) {
    if (!started_ || seconds_between(last_stamp_, stamp_ns) > reset_gap_s_) {
      reset_to(x, stamp_ns);
      return x_hat_;
    }
    const double dt = seconds_between(last_stamp_, stamp_ns);
    if (!(dt > 0.0)) return x_hat_;
    const Vector dx = (x - last_raw_) / dt;
    dx_hat_ += smoothing_alpha(params_.d_cutoff_hz, dt) * (dx - dx_hat_);
    const double cutoff = params_.min_cutoff_hz + params_.beta * dx_hat_.norm();
    x_hat_ += smoothing_alpha(cutoff, dt) * (x - x_hat_);
    last_raw_ = x;
    last_stamp_ = stamp_ns;
    return x_hat_;
  }

  void reset() { started_ = false; }
  [[nodiscard]] const Vector& value() const { return x_hat_; }
  [[nodiscard]] const Vector& derivative() const { return dx_hat_; }  // per second
  [[nodiscard]] const OneEuroParams& params() const { return params_; }

 private:
  void reset_to(const Vector& x, Nanos stamp_ns) {
    x_hat_ = x;
    last_raw_ = x;
    dx_hat_.setZero();
    last_stamp_ = stamp_ns;
    started_ = true;
  }

  OneEuroParams params_;
  double reset_gap_s_;
  bool started_{false};
  Nanos last_stamp_{0};
  Vector x_hat_{Vector::Zero()};
  Vector last_raw_{Vector::Zero()};
  Vector dx_hat_{Vector::Zero()};
};

using OneEuroScalarFilter = OneEuroFilter<1>;
using OneEuroVector3Filter = OneEuroFilter<3>;

}  // namespace vg::filter
