#include "vg/pose6/homography.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "vg/pose6/point_set_checks.hpp"

namespace vg::pose6 {

namespace {

// Below these the solution is not unique (documented in docs/pose6.md).
constexpr double kMinRcondLu = 1e-10;
constexpr double kMinSingularRatioDlt = 1e-8;

// Hartley normalisation: centroid to the origin, mean distance from it sqrt(2).
Eigen::Matrix3d hartley_normalisation(std::span<const Eigen::Vector2d> points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  double mean_distance = 0.0;
  for (const auto& p : points) mean_distance += (p - centroid).norm();
  mean_distance /= static_cast<double>(points.size());
  const double s = std::sqrt(2.0) / mean_distance;
  Eigen::Matrix3d t;
  t << s, 0, -s * centroid.x(), 0, s, -s * centroid.y(), 0, 0, 1;
  return t;
}

Eigen::Vector2d transform(const Eigen::Matrix3d& t, const Eigen::Vector2d& p) {
  return {t(0, 0) * p.x() + t(0, 2), t(1, 1) * p.y() + t(1, 2)};
}

std::optional<std::string> check_inputs(std::span<const Eigen::Vector2d> model,
                                        std::span<const Eigen::Vector2d> image) {
  if (model.size() != image.size()) return "model and image point counts differ";
  if (model.size() < 4) return "a homography needs at least 4 correspondences";
  if (auto problem = find_point_set_problem(model, "model")) return problem;
  if (auto problem = find_point_set_problem(image, "image")) return problem;
  return std::nullopt;
}

Expected<Eigen::Matrix3d> finish(const Eigen::Matrix3d& h_normalised, const Eigen::Matrix3d& tm,
                                 const Eigen::Matrix3d& ti) {
  Eigen::Matrix3d h = ti.inverse() * h_normalised * tm;
  const double norm = h.norm();
  if (!h.allFinite() || !(norm > 0.0)) return Failure{"homography is not finite"};
  h /= norm;
  if (std::abs(h.determinant()) < 1e-12) return Failure{"homography is singular"};
  if (std::abs(h(2, 2)) > 1e-9) h /= h(2, 2);
  return h;
}

}  // namespace

Expected<Eigen::Matrix3d> homography_lu4(std::span<const Eigen::Vector2d, 4> model,
                                         std::span<const Eigen::Vector2d, 4> image) {
  if (auto problem = check_inputs(model, image)) return Failure{*problem};
  const Eigen::Matrix3d tm = hartley_normalisation(model);
  const Eigen::Matrix3d ti = hartley_normalisation(image);

  // Eq. 2.5.3: A C = B with C = (a b c d e f g h), h33 = 1.
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d m = transform(tm, model[static_cast<std::size_t>(i)]);
    const Eigen::Vector2d p = transform(ti, image[static_cast<std::size_t>(i)]);
    a.row(2 * i) << m.x(), m.y(), 1, 0, 0, 0, -p.x() * m.x(), -p.x() * m.y();
    a.row(2 * i + 1) << 0, 0, 0, m.x(), m.y(), 1, -p.y() * m.x(), -p.y() * m.y();
    b(2 * i) = p.x();
    b(2 * i + 1) = p.y();
  }
  const Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (!(lu.rcond() > kMinRcondLu)) return Failure{"8x8 homography system is singular"};
  const Eigen::Matrix<double, 8, 1> c = lu.solve(b);
  Eigen::Matrix3d hn;
  hn << c(0), c(1), c(2), c(3), c(4), c(5), c(6), c(7), 1.0;
  return finish(hn, tm, ti);
}

Expected<Eigen::Matrix3d> homography_dlt(std::span<const Eigen::Vector2d> model,
                                         std::span<const Eigen::Vector2d> image) {
  if (auto problem = check_inputs(model, image)) return Failure{*problem};
  const Eigen::Matrix3d tm = hartley_normalisation(model);
  const Eigen::Matrix3d ti = hartley_normalisation(image);

  // Normal matrix A'A of the 2N x 9 homogeneous system, accumulated row by row: 9x9
  // whatever N, and on normalised points well enough conditioned for its eigenvectors.
  Eigen::Matrix<double, 9, 9> ata = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> row_x, row_y;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector2d m = transform(tm, model[i]);
    const Eigen::Vector2d p = transform(ti, image[i]);
    row_x << -m.x(), -m.y(), -1, 0, 0, 0, p.x() * m.x(), p.x() * m.y(), p.x();
    row_y << 0, 0, 0, -m.x(), -m.y(), -1, p.y() * m.x(), p.y() * m.y(), p.y();
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row_x);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row_y);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(ata);
  if (eig.info() != Eigen::Success) return Failure{"homography eigen-solver failed"};
  const auto& ev = eig.eigenvalues();  // ascending; squared singular values of A
  // The second-smallest singular value must stand clear of zero, or the null space is not
  // one-dimensional.
  if (!(ev(1) > kMinSingularRatioDlt * kMinSingularRatioDlt * ev(8))) {
    return Failure{"homography is not unique: degenerate point configuration"};
  }
  const Eigen::Matrix<double, 9, 1> h = eig.eigenvectors().col(0);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  return finish(hn, tm, ti);
}

bool apply_homography(const Eigen::Matrix3d& h, const Eigen::Vector2d& model,
                      Eigen::Vector2d& image) {
  const Eigen::Vector3d q = h * model.homogeneous();
  if (!(std::abs(q.z()) > 1e-15 * q.norm())) return false;
  image = q.hnormalized();
  return image.allFinite();
}

}  // namespace vg::pose6
