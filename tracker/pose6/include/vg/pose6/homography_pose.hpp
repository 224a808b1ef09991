#pragma once
// Pose from a plane's homography and known focal lengths (thesis eq. 5.1.3-5.1.6 and 5.1.13,
// corrected as in docs/design.md 9). With M = K^-1 H = [m1 m2 m3] and K = [f_u 0 c_u; 0 f_v c_v;
// 0 0 1]: lambda = 2 / (|m1| + |m2|) (eq. 5.1.3 uses |m1| only and puts f_u under h21),
// its sign chosen so that t_z > 0; t = lambda m3 (eq. 5.1.4-5.1.6); R = the rotation nearest
// to [lambda m1, lambda m2, lambda m1 x lambda m2] (eq. 5.1.13's columns, projected by SVD
// instead of the element formulas 5.1.14-5.1.16).
#include <Eigen/Core>

#include "vg/pose6/expected.hpp"
#include "vg/pose6/pose.hpp"

namespace vg::pose6 {

// h maps model-plane coordinates (device frame, z = 0) to pixels; k is the pinhole matrix.
Expected<Pose6> pose_from_homography(const Eigen::Matrix3d& h, const Eigen::Matrix3d& k);

// How far the homography is from a rigid view of the plane through K: with M = K^-1 H, the
// larger of |cos(angle(m1, m2))| and ||m1| / |m2| - 1| (0 for a perfect view). Four points
// always fit a homography; this is what tells a view of the pattern from four stray points.
double rigidity_error(const Eigen::Matrix3d& h, const Eigen::Matrix3d& k);

Eigen::Matrix3d pinhole_matrix(double fu, double fv, const Eigen::Vector2d& principal_point);

}  // namespace vg::pose6
