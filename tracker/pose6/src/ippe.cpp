#include "vg/pose6/ippe.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace vg::pose6 {

namespace {

struct Normalisation {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
  double scale{1.0};  // mean distance from the centre becomes sqrt(2)

  [[nodiscard]] Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    return (p - centre) * scale;
  }
};

Normalisation hartley(std::span<const Eigen::Vector2d> points) {
  Normalisation n;
  for (const auto& p : points) n.centre += p;
  n.centre /= static_cast<double>(points.size());
  double mean = 0;
  for (const auto& p : points) mean += (p - n.centre).norm();
  mean /= static_cast<double>(points.size());
  n.scale = mean > 0 ? std::sqrt(2.0) / mean : 0.0;
  return n;
}

// A pivoted LDLT of a positive semi-definite matrix: its smallest pivot relative to the
// largest measures the conditioning (rcond() misses exact zero pivots, and costs more).
template <class Ldlt>
bool well_conditioned(const Ldlt& ldlt, double tolerance) {
  if (ldlt.info() != Eigen::Success) return false;
  const auto d = ldlt.vectorD();
  return d.minCoeff() > tolerance * d.maxCoeff();
}

// The rotation that turns the camera to look along `direction`: it takes direction / |direction|
// to the optical axis (0, 0, 1), about the axis perpendicular to both.
Eigen::Matrix3d look_at_rotation(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.normalized();
  const double s = std::hypot(d.x(), d.y());  // sin of the angle to the optical axis
  if (s < 1e-15) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d axis(d.y() / s, -d.x() / s, 0.0);  // d x (0, 0, 1), normalised
  return Eigen::AngleAxisd(std::atan2(s, d.z()), axis).toRotationMatrix();
}

// Least-squares translation for a known rotation: x_i (r3 . m_i + t_z) = r1 . m_i + t_x and
// likewise for y_i, linear in t.
bool translation_for(const Eigen::Matrix3d& r, std::span<const Eigen::Vector2d> model,
                     std::span<const Eigen::Vector2d> normalised, Eigen::Vector3d& t) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d q = r.col(0) * model[i].x() + r.col(1) * model[i].y();
    const double x = normalised[i].x(), y = normalised[i].y();
    const double bx = x * q.z() - q.x(), by = y * q.z() - q.y();
    ata(0, 0) += 1, ata(1, 1) += 1;
    ata(0, 2) -= x, ata(1, 2) -= y;
    ata(2, 2) += x * x + y * y;
    atb += Eigen::Vector3d(bx, by, -x * bx - y * by);
  }
  ata(2, 0) = ata(0, 2), ata(2, 1) = ata(1, 2);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (!well_conditioned(ldlt, 1e-12)) return false;
  t = ldlt.solve(atb);
  return t.allFinite();
}

}  // namespace

Expected<Eigen::Matrix3d> homography_least_squares(std::span<const Eigen::Vector2d> model,
                                                   std::span<const Eigen::Vector2d> image) {
  if (model.size() != image.size() || model.size() < 4) {
    return Failure{"a homography needs at least 4 correspondences"};
  }
  const Normalisation nm = hartley(model), ni = hartley(image);
  if (!(nm.scale > 0) || !(ni.scale > 0) || !std::isfinite(nm.scale) ||
      !std::isfinite(ni.scale)) {
    return Failure{"homography points all coincide"};
  }
  // Thesis eq. 2.5.3, one pair of rows per point, h33 = 1, accumulated as normal equations.
  Eigen::Matrix<double, 8, 8> ata = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> atb = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 1> row;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector2d m = nm.apply(model[i]), p = ni.apply(image[i]);
    row << m.x(), m.y(), 1, 0, 0, 0, -p.x() * m.x(), -p.x() * m.y();
    ata.noalias() += row * row.transpose();
    atb += row * p.x();
    row << 0, 0, 0, m.x(), m.y(), 1, -p.y() * m.x(), -p.y() * m.y();
    ata.noalias() += row * row.transpose();
    atb += row * p.y();
  }
  const Eigen::LDLT<Eigen::Matrix<double, 8, 8>> ldlt(ata);
  if (!well_conditioned(ldlt, 1e-14)) return Failure{"homography system is singular"};
  const Eigen::Matrix<double, 8, 1> c = ldlt.solve(atb);
  Eigen::Matrix3d hn;
  hn << c(0), c(1), c(2), c(3), c(4), c(5), c(6), c(7), 1.0;
  Eigen::Matrix3d tm, ti_inv;
  tm << nm.scale, 0, -nm.scale * nm.centre.x(), 0, nm.scale, -nm.scale * nm.centre.y(), 0, 0, 1;
  ti_inv << 1 / ni.scale, 0, ni.centre.x(), 0, 1 / ni.scale, ni.centre.y(), 0, 0, 1;
  const Eigen::Matrix3d h = ti_inv * hn * tm;
  if (!h.allFinite()) return Failure{"homography is not finite"};
  return h;
}

Expected<PlanarPoseCandidates> ippe_planar_pose(std::span<const Eigen::Vector2d> model,
                                                std::span<const Eigen::Vector2d> normalised) {
  if (model.size() != normalised.size() || model.size() < 4) {
    return Failure{"planar pose needs at least 4 points"};
  }
  const auto h_raw = homography_least_squares(model, normalised);
  if (!h_raw) return Failure{h_raw.error()};
  // Linearise at the model centroid c: H_c = H [I c; 0 1] maps centred model points.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& m : model) c += m;
  c /= static_cast<double>(model.size());
  Eigen::Matrix3d hc = *h_raw;
  hc.col(2) = *h_raw * c.homogeneous();
  if (!(std::abs(hc(2, 2)) > 1e-300)) return Failure{"the model centroid maps to infinity"};
  hc /= hc(2, 2);
  // Image v of the centroid and the Jacobian J of the homography there.
  const Eigen::Vector2d v(hc(0, 2), hc(1, 2));
  Eigen::Matrix2d j;
  j << hc(0, 0) - hc(2, 0) * v.x(), hc(0, 1) - hc(2, 1) * v.x(), hc(1, 0) - hc(2, 0) * v.y(),
      hc(1, 1) - hc(2, 1) * v.y();
  // Seen from the camera turned by rv towards v, the centroid is on the optical axis at depth
  // d and the Jacobian is A = R'(0:2, 0:2) / d with R' = rv R.
  const Eigen::Vector3d ray = v.homogeneous();
  const Eigen::Matrix3d rv = look_at_rotation(ray);
  const Eigen::Matrix2d a = rv.topLeftCorner<2, 2>() * j / ray.norm();
  // d = 1 / (largest singular value of A): the columns of R'(0:3, 0:2) are unit vectors, so the
  // top-left block's largest singular value is 1.
  const Eigen::Matrix2d ata = a.transpose() * a;
  const double half_trace = 0.5 * (ata(0, 0) + ata(1, 1));
  const double gamma2 =
      half_trace + std::sqrt(std::max(0.0, 0.25 * (ata(0, 0) - ata(1, 1)) * (ata(0, 0) - ata(1, 1)) +
                                              ata(0, 1) * ata(0, 1)));
  if (!(gamma2 > 0) || !std::isfinite(gamma2)) return Failure{"planar pose is degenerate"};
  const Eigen::Matrix2d b22 = a / std::sqrt(gamma2);
  // The third row (b0, b1) completes both columns to unit, orthogonal vectors; its sign is the
  // two-fold ambiguity.
  const double b0 = std::sqrt(std::max(0.0, 1 - b22.col(0).squaredNorm()));
  double b1 = std::sqrt(std::max(0.0, 1 - b22.col(1).squaredNorm()));
  if (b22.col(0).dot(b22.col(1)) > 0) b1 = -b1;

  PlanarPoseCandidates out;
  const int solutions = (b0 == 0 && b1 == 0) ? 1 : 2;
  for (int k = 0; k < solutions; ++k) {
    const double sign = k == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d c1(b22(0, 0), b22(1, 0), sign * b0);
    const Eigen::Vector3d c2(b22(0, 1), b22(1, 1), sign * b1);
    Eigen::Matrix3d r_rot;
    r_rot << c1, c2, c1.cross(c2);
    // Back to the real camera, snapped onto the rotations (round-off in the clamp above).
    const Eigen::Matrix3d r =
        Eigen::Quaterniond(rv.transpose() * r_rot).normalized().toRotationMatrix();
    Eigen::Vector3d t;
    if (!r.allFinite() || !translation_for(r, model, normalised, t)) continue;
    out.pose[static_cast<std::size_t>(out.count++)] = {r, t};
  }
  if (out.count == 0) return Failure{"planar pose is degenerate"};
  return out;
}

}  // namespace vg::pose6
