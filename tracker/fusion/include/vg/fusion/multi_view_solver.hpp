#pragma once
// One device pose from several cameras' views of it: Levenberg-Marquardt on the sigma-weighted
// reprojection errors of every point of every view (vg/camera/reprojection.hpp), the cameras'
// poses fixed. docs/fusion.md, "The solve".
#include <vector>

#include <Eigen/Core>

#include "vg/camera/reprojection.hpp"

namespace vg::fusion {

using camera::RigidPose;

// One identified LED in one camera's image.
struct ViewPoint {
  Eigen::Vector3d model_m;     // in the device frame
  Eigen::Vector2d normalised;  // undistorted normalised image point (x/z, y/z)
  double sigma{1e-3};          // of each coordinate, normalised units
};

// The points one camera saw, with the camera's pose in the common (world) frame:
// p_world = R p_camera + t.
struct View {
  RigidPose world_from_camera;
  std::vector<ViewPoint> points;
};

struct SolveOptions {
  int max_iterations{20};
  // Stops when a step moves the pose by less than this (radians and metres alike).
  double min_step{1e-10};
};

struct SolveResult {
  bool ok{false};  // false: no finite solution in front of every camera (pose untouched)
  RigidPose world_from_device;
  int iterations{0};
  int points{0};
  double initial_cost{0}, final_cost{0};  // sum of squared weighted residuals
  // RMS of the weighted residual per coordinate (1: the points scatter as their sigma says).
  double rms_sigma{0};
};

// Minimises over the device pose, starting from `initial`. Needs at least 3 points in all
// (6 equations for 6 unknowns); fewer, a point behind its camera at the start, or a
// non-finite value: not ok.
SolveResult solve_device_pose(const std::vector<View>& views, const RigidPose& initial,
                              const SolveOptions& options = {});

// The sum of squared weighted residuals of `device` (infinity if a point is behind its camera).
double reprojection_cost(const std::vector<View>& views, const RigidPose& device);

}  // namespace vg::fusion
