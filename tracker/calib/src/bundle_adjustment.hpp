#pragma once
// The bundle adjustment of calibrate_extrinsics (extrinsics.hpp, step 3): Levenberg-Marquardt
// on the normalised reprojection errors of every observed point, weighted by 1 / sigma. The
// device poses of the instants and the cameras' poses (camera 0 fixed) are the unknowns; their
// rotations are updated on the left, R <- exp([dw]x) R. The normal equations are solved by
// eliminating the instants' 6x6 blocks (a Schur complement on the cameras' 6(K-1) unknowns).
// The residual and its Jacobians are vg/camera/reprojection.hpp's.
#include <vector>

#include <Eigen/Core>

#include "vg/calib/extrinsics.hpp"

namespace vg::calib::detail {

struct BaObservation {
  int instant{0};
  int camera{0};
  Eigen::Vector3d model_m;
  Eigen::Vector2d normalised;
  double sigma{1};
};

struct BaProblem {
  std::vector<RigidPose> cameras;   // camera 0 frame <- camera k; [0] is the identity, fixed
  std::vector<RigidPose> instants;  // camera 0 frame <- device, per instant
  std::vector<BaObservation> observations;
};

struct BaReport {
  int iterations{0};
  double initial_cost{0}, final_cost{0};  // sum of squared weighted residuals
};

// The residual (normalised error / sigma) of one observation; false when the point is not in
// front of its camera.
bool residual(const BaProblem& p, const BaObservation& o, Eigen::Vector2d& r);

BaReport bundle_adjust(BaProblem& problem, int max_iterations);

}  // namespace vg::calib::detail
