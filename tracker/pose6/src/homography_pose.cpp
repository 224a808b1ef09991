#include "vg/pose6/homography_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "vg/pose6/rotation.hpp"

namespace vg::pose6 {

Eigen::Matrix3d pinhole_matrix(double fu, double fv, const Eigen::Vector2d& principal_point) {
  Eigen::Matrix3d k;
  k << fu, 0, principal_point.x(), 0, fv, principal_point.y(), 0, 0, 1;
  return k;
}

double rigidity_error(const Eigen::Matrix3d& h, const Eigen::Matrix3d& k) {
  const Eigen::Matrix3d m = k.inverse() * h;
  const double n1 = m.col(0).norm();
  const double n2 = m.col(1).norm();
  if (!(n1 > 0.0) || !(n2 > 0.0) || !m.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  return std::max(std::abs(m.col(0).dot(m.col(1))) / (n1 * n2), std::abs(n1 / n2 - 1.0));
}

Expected<Pose6> pose_from_homography(const Eigen::Matrix3d& h, const Eigen::Matrix3d& k) {
  if (!h.allFinite() || !k.allFinite()) return Failure{"homography or camera is not finite"};
  if (!(std::abs(k.determinant()) > 0.0)) return Failure{"camera matrix is singular"};
  const Eigen::Matrix3d m = k.inverse() * h;
  const double n1 = m.col(0).norm();
  const double n2 = m.col(1).norm();
  if (!(n1 > 0.0) || !(n2 > 0.0)) return Failure{"homography has a null column"};
  double lambda = 2.0 / (n1 + n2);
  if (lambda * m(2, 2) < 0.0) lambda = -lambda;
  const Eigen::Vector3d r1 = lambda * m.col(0);
  const Eigen::Vector3d r2 = lambda * m.col(1);
  Eigen::Matrix3d r;
  r << r1, r2, r1.cross(r2);
  return make_pose(nearest_rotation(r), lambda * m.col(2));
}

}  // namespace vg::pose6
