#include "bundle_adjustment.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace vg::calib::detail {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using camera::left_update;
using camera::Mat26;
using camera::Vec6;

double cost(const BaProblem& p) {
  double c = 0;
  Eigen::Vector2d r;
  for (const auto& o : p.observations) {
    if (!residual(p, o, r)) return std::numeric_limits<double>::infinity();
    c += r.squaredNorm();
  }
  return c;
}

// The normal equations, blockwise: per instant H_ii, g_i and its coupling H_ic to the cameras;
// the cameras' own H_cc, g_c (camera k >= 1 at columns 6 (k - 1)).
struct Normal {
  std::vector<Mat6> hii;
  std::vector<Vec6> gi;
  std::vector<Eigen::MatrixXd> hic;
  Eigen::MatrixXd hcc;
  Eigen::VectorXd gc;
};

// d(residual) / d(instant's dw, dt) and d / d(camera's dw, dt) of one observation.
void jacobians(const BaProblem& p, const BaObservation& o, Mat26& ji, Mat26& jc) {
  camera::reprojection_jacobians(p.instants[static_cast<std::size_t>(o.instant)],
                                 p.cameras[static_cast<std::size_t>(o.camera)], o.model_m, o.sigma,
                                 ji, &jc);
}

Normal build_normal(const BaProblem& p) {
  const auto nc = static_cast<Eigen::Index>(6 * (p.cameras.size() - 1));
  Normal n;
  n.hii.assign(p.instants.size(), Mat6::Zero());
  n.gi.assign(p.instants.size(), Vec6::Zero());
  n.hic.assign(p.instants.size(), Eigen::MatrixXd::Zero(6, nc));
  n.hcc = Eigen::MatrixXd::Zero(nc, nc);
  n.gc = Eigen::VectorXd::Zero(nc);
  Mat26 ji, jc;
  Eigen::Vector2d r;
  for (const auto& o : p.observations) {
    if (!residual(p, o, r)) continue;
    jacobians(p, o, ji, jc);
    const auto i = static_cast<std::size_t>(o.instant);
    n.hii[i] += ji.transpose() * ji;
    n.gi[i] += ji.transpose() * r;
    if (o.camera == 0) continue;
    const Eigen::Index c = 6 * (o.camera - 1);
    n.hic[i].middleCols<6>(c) += ji.transpose() * jc;
    n.hcc.block<6, 6>(c, c) += jc.transpose() * jc;
    n.gc.segment<6>(c) += jc.transpose() * r;
  }
  return n;
}

// Solves (H + lambda diag H) d = -g by the Schur complement on the cameras; false when singular.
bool solve(const Normal& n, double lambda, std::vector<Vec6>& di, Eigen::VectorXd& dc) {
  const Eigen::Index nc = n.hcc.rows();
  Eigen::MatrixXd s = n.hcc;
  s.diagonal() *= 1 + lambda;
  Eigen::VectorXd rhs = -n.gc;
  std::vector<Eigen::LDLT<Mat6>> inv(n.hii.size());
  for (std::size_t i = 0; i < n.hii.size(); ++i) {
    Mat6 h = n.hii[i];
    h.diagonal() *= 1 + lambda;
    h.diagonal().array() += 1e-12;
    inv[i].compute(h);
    if (inv[i].info() != Eigen::Success) return false;
    if (nc == 0) continue;
    const Eigen::MatrixXd hinv_hic = inv[i].solve(n.hic[i]);
    s -= n.hic[i].transpose() * hinv_hic;
    rhs += hinv_hic.transpose() * n.gi[i];
  }
  dc = Eigen::VectorXd::Zero(nc);
  if (nc > 0) {
    const Eigen::LDLT<Eigen::MatrixXd> ls(s);
    if (ls.info() != Eigen::Success) return false;
    dc = ls.solve(rhs);
  }
  di.resize(n.hii.size());
  for (std::size_t i = 0; i < n.hii.size(); ++i)
    di[i] = inv[i].solve(-n.gi[i] - (nc > 0 ? Vec6(n.hic[i] * dc) : Vec6::Zero()));
  return dc.allFinite();
}

BaProblem stepped(const BaProblem& p, const std::vector<Vec6>& di, const Eigen::VectorXd& dc) {
  BaProblem q = p;
  for (std::size_t i = 0; i < q.instants.size(); ++i) left_update(q.instants[i], di[i]);
  for (std::size_t k = 1; k < q.cameras.size(); ++k)
    left_update(q.cameras[k], dc.segment<6>(static_cast<Eigen::Index>(6 * (k - 1))));
  return q;
}

}  // namespace

bool residual(const BaProblem& p, const BaObservation& o, Eigen::Vector2d& r) {
  return camera::reprojection_residual(p.instants[static_cast<std::size_t>(o.instant)],
                                       p.cameras[static_cast<std::size_t>(o.camera)], o.model_m,
                                       o.normalised, o.sigma, r);
}

BaReport bundle_adjust(BaProblem& p, int max_iterations) {
  BaReport report;
  double c = cost(p);
  report.initial_cost = c;
  double lambda = 1e-4;
  for (int it = 0; it < max_iterations && std::isfinite(c); ++it) {
    const Normal n = build_normal(p);
    bool accepted = false;
    double next = c;
    while (!accepted && lambda < 1e12) {
      std::vector<Vec6> di;
      Eigen::VectorXd dc;
      if (solve(n, lambda, di, dc)) {
        BaProblem q = stepped(p, di, dc);
        next = cost(q);
        if (next < c) {
          p = std::move(q);
          accepted = true;
          lambda = std::max(lambda / 10, 1e-12);
          continue;
        }
      }
      lambda *= 10;
    }
    report.iterations = it + 1;
    if (!accepted) break;
    const double gain = c - next;
    c = next;
    if (gain <= 1e-12 * c) break;
  }
  report.final_cost = c;
  return report;
}

}  // namespace vg::calib::detail
