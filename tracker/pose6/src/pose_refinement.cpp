#include "vg/pose6/pose_refinement.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Sum of squared pixel residuals; infinity when a point is behind the camera.
double cost_of(const camera::CameraModel& camera, std::span<const Eigen::Vector2d> model,
               std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& r,
               const Eigen::Vector3d& t) {
  double sum = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d p = r.col(0) * model[i].x() + r.col(1) * model[i].y() + t;
    if (!(p.z() > 0.0)) return std::numeric_limits<double>::infinity();
    sum += (camera.project(p) - image[i]).squaredNorm();
  }
  return std::isfinite(sum) ? sum : std::numeric_limits<double>::infinity();
}

// The sum of squared pixel residuals as normal_equations computes it (the same bits), without
// the Jacobian: for a trial pose whose step already says the iteration ends there.
double cost_as_normal_equations(const camera::CameraModel& camera,
                                std::span<const Eigen::Vector2d> model,
                                std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& r,
                                const Eigen::Vector3d& t) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double cost = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d q = r.col(0) * model[i].x() + r.col(1) * model[i].y();
    const Eigen::Vector3d p = q + t;
    if (!(p.z() > 0.0)) return kInf;
    cost += (camera.project_no_jacobian(p) - image[i]).squaredNorm();
  }
  return std::isfinite(cost) ? cost : kInf;
}

// Normal equations J'J and gradient J'r at (r, t), accumulated point by point (no storage of
// J), and the sum of squared pixel residuals there (infinity when a point is behind the
// camera or a value is not finite: then J'J and J'r mean nothing). Parameters: a left rotation
// increment w (R <- exp([w]x) R, so dp/dw = -[R m]x) and t.
double normal_equations(const camera::CameraModel& camera, std::span<const Eigen::Vector2d> model,
                        std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& r,
                        const Eigen::Vector3d& t, Matrix6& jtj, Vector6& jtr) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  jtj.setZero();
  jtr.setZero();
  double cost = 0.0;
  Eigen::Matrix<double, 2, 3> dpix;
  Eigen::Matrix<double, 2, 6> j;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d q = r.col(0) * model[i].x() + r.col(1) * model[i].y();
    const Eigen::Vector3d p = q + t;
    if (!(p.z() > 0.0)) return kInf;
    const Eigen::Vector2d res = camera.project(p, dpix) - image[i];
    cost += res.squaredNorm();
    Eigen::Matrix3d minus_skew_q;
    minus_skew_q << 0, q.z(), -q.y(), -q.z(), 0, q.x(), q.y(), -q.x(), 0;
    j.leftCols<3>() = dpix * minus_skew_q;
    j.rightCols<3>() = dpix;
    // Plain fixed-size products: Eigen's rankUpdate takes its general (blocked) path here.
    jtj.noalias() += j.transpose() * j;
    jtr.noalias() += j.transpose() * res;
  }
  return std::isfinite(cost) && jtj.allFinite() && jtr.allFinite() ? cost : kInf;
}

}  // namespace

double reprojection_rms_px(const camera::CameraModel& camera,
                           std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation) {
  if (model.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(cost_of(camera, model, image, rotation, translation) /
                   static_cast<double>(model.size()));
}

RefinedPose refine_pose_lm(const camera::CameraModel& camera,
                           std::span<const Eigen::Vector2d> model,
                           std::span<const Eigen::Vector2d> image, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation, int max_iterations,
                           double step_tolerance) {
  RefinedPose best{rotation, translation, std::numeric_limits<double>::infinity(), 0};
  if (model.empty() || model.size() != image.size()) return best;
  // Each trial pose is evaluated once, with its normal equations: if the step is taken they
  // are the next iteration's.
  Matrix6 jtj, trial_jtj;
  Vector6 g, trial_g;
  double cost = normal_equations(camera, model, image, rotation, translation, jtj, g);
  if (!std::isfinite(cost)) {
    best.rms_px = std::sqrt(cost_of(camera, model, image, rotation, translation) /
                            static_cast<double>(model.size()));
    return best;
  }
  double mu = 1e-3;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    best.iterations = iteration + 1;
    bool improved = false;
    bool converged = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Matrix6 a = jtj;
      a.diagonal() *= 1.0 + mu;
      const Vector6 delta = a.ldlt().solve(-g);
      if (!delta.allFinite()) break;
      // A step this small changes no pixel measurably (1e-10 rad, 1e-10 of the distance).
      if (delta.head<3>().norm() < 1e-10 &&
          delta.tail<3>().norm() < 1e-10 * best.translation.norm())
        break;
      const Eigen::Matrix3d r_new = rotation_from_rotation_vector(delta.head<3>()) * best.rotation;
      const Eigen::Vector3d t_new = best.translation + delta.tail<3>();
      // After a step this small the iteration ends if the step is taken (what is left is a
      // small fraction of it), and the trial's normal equations would not be used: only its
      // cost is evaluated.
      const bool last_step = delta.head<3>().norm() < step_tolerance &&
                             delta.tail<3>().norm() < step_tolerance * t_new.norm();
      const double cost_new =
          last_step ? cost_as_normal_equations(camera, model, image, r_new, t_new)
                    : normal_equations(camera, model, image, r_new, t_new, trial_jtj, trial_g);
      if (cost_new < cost) {
        const double decrease = cost - cost_new;
        best.rotation = r_new;
        best.translation = t_new;
        cost = cost_new;
        if (!last_step) jtj = trial_jtj, g = trial_g;
        mu = std::max(mu * 0.1, 1e-12);
        improved = true;
        // At the fixed point when the decrease is negligible (far below any noise's effect),
        // or after the last step.
        converged = decrease < 1e-12 * (cost + 1e-30) || last_step;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved || converged) break;
  }
  // Products of exact rotations drift by round-off only: renormalise through the quaternion.
  best.rotation = Eigen::Quaterniond(best.rotation).normalized().toRotationMatrix();
  best.rms_px = std::sqrt(cost / static_cast<double>(model.size()));
  return best;
}

}  // namespace vg::pose6
