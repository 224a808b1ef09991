#pragma once
// Plane-to-plane homographies, image ~ H * model (thesis eq. 2.5.1).
#include <span>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

// The thesis's method (eq. 2.5.2, 2.5.3): h33 = 1 and the 8x8 linear system A C = B from four
// correspondences, solved by LU with partial pivoting (Eigen::PartialPivLU). Both point sets
// are first Hartley-normalised (centroid to the origin, mean distance sqrt(2)) so the system
// is well conditioned in pixels; the result is de-normalised and scaled to h33 = 1.
// Fails on non-finite, coincident or collinear points and on an ill-conditioned system.
Expected<Eigen::Matrix3d> homography_lu4(std::span<const Eigen::Vector2d, 4> model,
                                         std::span<const Eigen::Vector2d, 4> image);

// Normalised DLT (Hartley & Zisserman, Alg. 4.2) for four or more correspondences: the 2N x 9
// homogeneous system on normalised points; the null vector is the eigenvector of its 9x9
// normal matrix with the smallest eigenvalue (the right singular vector). Fails when the null space
// is not one-dimensional (degenerate configuration), besides the checks above. Scaled to h33 = 1
// when h33 is not near zero, otherwise to unit Frobenius norm.
Expected<Eigen::Matrix3d> homography_dlt(std::span<const Eigen::Vector2d> model,
                                         std::span<const Eigen::Vector2d> image);

// image point of a model point through H; nullopt-like NaN never escapes: returns false when
// the point maps to infinity.
bool apply_homography(const Eigen::Matrix3d& h, const Eigen::Vector2d& model,
                      Eigen::Vector2d& image);

}  // namespace vg::pose6
