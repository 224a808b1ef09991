#pragma once
// Planar pose in closed form by IPPE, Infinitesimal Plane-based Pose Estimation (Collins and
// Bartoli, IJCV 2014): the homography from the model plane to the ideal normalised image is
// linearised at the model points' centroid; its 2x2 Jacobian there, seen from a camera turned
// to look straight at that point, is the top-left block of the rotation divided by the depth.
// That block fixes the rotation up to the sign of its third row: the two solutions of the
// planar two-fold ambiguity. The translation of each follows by linear least squares over all
// points. No allocation, no OpenCV: about a microsecond for six points (bench/pose6).
#include <array>
#include <span>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

struct PlanarPoseCandidate {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

struct PlanarPoseCandidates {
  std::array<PlanarPoseCandidate, 2> pose;
  int count{0};  // 2, or 1 when the two coincide (the plane seen exactly face-on)
};

// model: points on the device plane (z = 0), at least 4, not collinear; normalised: their
// ideal (undistorted) normalised image coordinates (x/z, y/z). Fails on a degenerate
// configuration (the least-squares homography is singular) or a non-finite result.
Expected<PlanarPoseCandidates> ippe_planar_pose(std::span<const Eigen::Vector2d> model,
                                                std::span<const Eigen::Vector2d> normalised);

// The homography (h33 = 1) from model to image points by linear least squares on
// Hartley-normalised points: 8x8 normal equations, no allocation. For four points it is the
// exact solution of thesis eq. 2.5.3. Fails when the system is singular.
Expected<Eigen::Matrix3d> homography_least_squares(std::span<const Eigen::Vector2d> model,
                                                   std::span<const Eigen::Vector2d> image);

}  // namespace vg::pose6
