#include "vg/pose6/focal.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace vg::pose6 {

namespace {

constexpr double kMinSingleNorm = 1e-14;     // c.c below this: no information at all
constexpr double kMinSeparableRatio = 1e-9;  // |det(A'A)| / |A'A|^2: f_u, f_v not separable

Expected<FocalLengths> lengths_from(double x, double y, double s) {
  if (!(x > 0.0) || !(y > 0.0) || !std::isfinite(x) || !std::isfinite(y)) {
    return Failure{"no real focal length fits this view (constraints inconsistent)"};
  }
  return FocalLengths{s / std::sqrt(x), s / std::sqrt(y)};
}

}  // namespace

Expected<FocalConstraints> focal_constraints(const Eigen::Matrix3d& h_px,
                                             const Eigen::Vector2d& principal_point_px,
                                             double scale_px) {
  if (!h_px.allFinite()) return Failure{"homography is not finite"};
  if (!(scale_px > 0.0)) return Failure{"normalising scale must be positive"};
  if (!principal_point_px.allFinite()) return Failure{"principal point is not finite"};
  Eigen::Matrix3d t;
  t << 1.0 / scale_px, 0, -principal_point_px.x() / scale_px, 0, 1.0 / scale_px,
      -principal_point_px.y() / scale_px, 0, 0, 1;
  Eigen::Matrix3d h = t * h_px;
  const double block = h.topLeftCorner<2, 2>().norm();
  if (!(block > 0.0)) return Failure{"homography has a null in-plane block"};
  h *= std::sqrt(2.0) / block;

  FocalConstraints c;
  c.scale_px = scale_px;
  c.a << 2 * h(0, 0) * h(0, 1), 2 * h(1, 0) * h(1, 1),  //
      h(0, 0) * h(0, 0) - h(0, 1) * h(0, 1), h(1, 0) * h(1, 0) - h(1, 1) * h(1, 1);
  c.b << -2 * h(2, 0) * h(2, 1), -(h(2, 0) * h(2, 0) - h(2, 1) * h(2, 1));
  const double kappa = (c.a * Eigen::Vector2d::Ones()).norm();
  const double sin2 = std::clamp(2.0 * kappa / (2.0 + kappa), 0.0, 1.0);
  c.tilt_rad = std::asin(std::sqrt(sin2));
  return c;
}

void FocalNormalEquations::add(const FocalConstraints& c, double weight) {
  if (scale_px_ == 0.0) scale_px_ = c.scale_px;
  const Eigen::Vector2d single = c.a * Eigen::Vector2d::Ones();
  cc_ += weight * single.squaredNorm();
  cb_ += weight * single.dot(c.b);
  ata_ += weight * c.a.transpose() * c.a;
  atb_ += weight * c.a.transpose() * c.b;
  btb_ += weight * c.b.squaredNorm();
  rows_ += 2.0;  // equations counted, not weighted: the degrees of freedom
}

void FocalNormalEquations::decay(double factor) {
  cc_ *= factor;
  cb_ *= factor;
  ata_ *= factor;
  atb_ *= factor;
  btb_ *= factor;
  rows_ *= factor;
}

Expected<FocalLengths> FocalNormalEquations::solve(FocalModel model) const {
  if (rows_ <= 0.0) return Failure{"no focal constraints accumulated"};
  if (model == FocalModel::Single) {
    if (!(cc_ > kMinSingleNorm * rows_)) {
      return Failure{"focal length undefined: the device plane is parallel to the image"};
    }
    const double x = cb_ / cc_;
    return lengths_from(x, x, scale_px_);
  }
  const double det = ata_.determinant();
  if (!(std::abs(det) > kMinSeparableRatio * ata_.squaredNorm())) {
    return Failure{"f_u and f_v are not separable from these views"};
  }
  const Eigen::Vector2d xy = ata_.inverse() * atb_;
  return lengths_from(xy.x(), xy.y(), scale_px_);
}

std::optional<double> FocalNormalEquations::relative_std_error(FocalModel model) const {
  const double unknowns = model == FocalModel::Single ? 1.0 : 2.0;
  if (rows_ <= unknowns + 1e-9) return std::nullopt;
  if (model == FocalModel::Single) {
    if (!(cc_ > 0.0)) return std::nullopt;
    const double x = cb_ / cc_;
    const double rss = std::max(0.0, btb_ - x * cb_);
    const double var_x = rss / (rows_ - unknowns) / cc_;
    return 0.5 * std::sqrt(var_x) / std::abs(x);  // f ~ x^-1/2
  }
  if (!(std::abs(ata_.determinant()) > 0.0)) return std::nullopt;
  const Eigen::Matrix2d inv = ata_.inverse();
  const Eigen::Vector2d xy = inv * atb_;
  const double rss = std::max(0.0, btb_ - xy.dot(atb_));
  const double sigma2 = rss / (rows_ - unknowns);
  const double ex = 0.5 * std::sqrt(sigma2 * inv(0, 0)) / std::abs(xy.x());
  const double ey = 0.5 * std::sqrt(sigma2 * inv(1, 1)) / std::abs(xy.y());
  return std::max(ex, ey);
}

FocalNormalEquations::State FocalNormalEquations::state() const {
  return State{cc_, cb_, ata_, atb_, btb_, rows_, scale_px_};
}

FocalNormalEquations FocalNormalEquations::from_state(const State& s) {
  FocalNormalEquations n;
  n.cc_ = s.cc;
  n.cb_ = s.cb;
  n.ata_ = s.ata;
  n.atb_ = s.atb;
  n.btb_ = s.btb;
  n.rows_ = s.rows;
  n.scale_px_ = s.scale_px;
  return n;
}

Expected<FocalLengths> solve_focal(const FocalConstraints& c, FocalModel model) {
  FocalNormalEquations n;
  n.add(c);
  return n.solve(model);
}

}  // namespace vg::pose6
