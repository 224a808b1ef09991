#include "vg/pose6/pose_refinement.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {

namespace {

// Sum of squared pixel residuals; false when a point is behind the camera.
bool residuals(const CameraModel& camera, std::span<const Eigen::Vector2d> model,
               std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& r,
               const Eigen::Vector3d& t, Eigen::VectorXd& out) {
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d p = r.col(0) * model[i].x() + r.col(1) * model[i].y() + t;
    if (!(p.z() > 0.0)) return false;
    out.segment<2>(static_cast<Eigen::Index>(2 * i)) = camera.project(p) - image[i];
  }
  return out.allFinite();
}

}  // namespace

double reprojection_rms_px(const CameraModel& camera, std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation) {
  Eigen::VectorXd r(2 * static_cast<Eigen::Index>(model.size()));
  if (model.empty() || !residuals(camera, model, image, rotation, translation, r)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(r.squaredNorm() / static_cast<double>(model.size()));
}

RefinedPose refine_pose_lm(const CameraModel& camera, std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation, int max_iterations) {
  const auto m = 2 * static_cast<Eigen::Index>(model.size());
  RefinedPose best{rotation, translation, std::numeric_limits<double>::infinity(), 0};
  Eigen::VectorXd r(m), r_try(m), r_step(m);
  if (model.empty() || !residuals(camera, model, image, rotation, translation, r)) return best;
  double cost = r.squaredNorm();
  Eigen::Matrix<double, Eigen::Dynamic, 6> j(m, 6);
  double mu = 1e-3;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    best.iterations = iteration + 1;
    const double h_rot = 1e-7;
    const double h_t = 1e-7 * std::max(best.translation.norm(), 1e-3);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix3d rk = best.rotation;
      Eigen::Vector3d tk = best.translation;
      const double h = k < 3 ? h_rot : h_t;
      if (k < 3) {
        rk = rotation_from_rotation_vector(h * Eigen::Vector3d::Unit(k)) * best.rotation;
      } else {
        tk(k - 3) += h;
      }
      if (!residuals(camera, model, image, rk, tk, r_step)) {
        iteration = max_iterations;  // at the edge of validity: keep what we have
        break;
      }
      j.col(k) = (r_step - r) / h;
    }
    if (iteration >= max_iterations) break;
    const Eigen::Matrix<double, 6, 6> jtj = j.transpose() * j;
    const Eigen::Matrix<double, 6, 1> g = j.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Eigen::Matrix<double, 6, 6> a = jtj;
      a.diagonal() *= 1.0 + mu;
      const Eigen::Matrix<double, 6, 1> delta = a.ldlt().solve(-g);
      if (!delta.allFinite()) break;
      const Eigen::Matrix3d r_new = rotation_from_rotation_vector(delta.head<3>()) * best.rotation;
      const Eigen::Vector3d t_new = best.translation + delta.tail<3>();
      if (residuals(camera, model, image, r_new, t_new, r_try) && r_try.squaredNorm() < cost) {
        const double decrease = cost - r_try.squaredNorm();
        best.rotation = r_new;
        best.translation = t_new;
        r = r_try;
        cost = r_try.squaredNorm();
        mu = std::max(mu * 0.1, 1e-12);
        improved = true;
        if (delta.head<3>().norm() < 1e-12 && delta.tail<3>().norm() < 1e-12 * t_new.norm()) {
          iteration = max_iterations;
        }
        if (decrease < 1e-14 * (cost + 1e-30)) iteration = max_iterations;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved) break;
  }
  best.rotation = nearest_rotation(best.rotation);
  best.rms_px = std::sqrt(cost / static_cast<double>(model.size()));
  return best;
}

}  // namespace vg::pose6
