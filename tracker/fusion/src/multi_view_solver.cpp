#include "vg/fusion/multi_view_solver.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace vg::fusion {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using camera::Mat26;
using camera::Vec6;

void normal_equations(const std::vector<View>& views, const RigidPose& device, Mat6& h, Vec6& g) {
  h.setZero();
  g.setZero();
  Mat26 j;
  Eigen::Vector2d r;
  for (const auto& v : views) {
    for (const auto& p : v.points) {
      if (!camera::reprojection_residual(device, v.world_from_camera, p.model_m, p.normalised,
                                         p.sigma, r))
        continue;
      camera::reprojection_jacobians(device, v.world_from_camera, p.model_m, p.sigma, j);
      h += j.transpose() * j;
      g += j.transpose() * r;
    }
  }
}

int point_count(const std::vector<View>& views) {
  int n = 0;
  for (const auto& v : views) n += static_cast<int>(v.points.size());
  return n;
}

}  // namespace

double reprojection_cost(const std::vector<View>& views, const RigidPose& device) {
  double c = 0;
  Eigen::Vector2d r;
  for (const auto& v : views) {
    for (const auto& p : v.points) {
      if (!camera::reprojection_residual(device, v.world_from_camera, p.model_m, p.normalised,
                                         p.sigma, r))
        return std::numeric_limits<double>::infinity();
      c += r.squaredNorm();
    }
  }
  return c;
}

SolveResult solve_device_pose(const std::vector<View>& views, const RigidPose& initial,
                              const SolveOptions& options) {
  SolveResult out;
  out.world_from_device = initial;
  out.points = point_count(views);
  double c = reprojection_cost(views, initial);
  out.initial_cost = c;
  if (out.points < 3 || !std::isfinite(c)) return out;
  RigidPose pose = initial;
  double lambda = 1e-6;
  Mat6 h;
  Vec6 g;
  for (int it = 0; it < options.max_iterations; ++it) {
    normal_equations(views, pose, h, g);
    bool accepted = false;
    double step = 0;
    while (!accepted && lambda < 1e10) {
      Mat6 a = h;
      a.diagonal() *= 1 + lambda;
      a.diagonal().array() += 1e-12;
      const Eigen::LDLT<Mat6> ldlt(a);
      const Vec6 d = -ldlt.solve(g);
      if (ldlt.info() == Eigen::Success && d.allFinite()) {
        RigidPose q = pose;
        camera::left_update(q, d);
        const double next = reprojection_cost(views, q);
        if (next <= c) {
          pose = q;
          c = next;
          step = d.norm();
          accepted = true;
          lambda = std::max(lambda / 10, 1e-12);
          continue;
        }
      }
      lambda *= 10;
    }
    out.iterations = it + 1;
    if (!accepted || step < options.min_step) break;
  }
  if (!pose.rotation.allFinite() || !pose.translation.allFinite()) return out;
  out.ok = true;
  out.world_from_device = pose;
  out.final_cost = c;
  out.rms_sigma = std::sqrt(c / (2.0 * out.points));
  return out;
}

}  // namespace vg::fusion
