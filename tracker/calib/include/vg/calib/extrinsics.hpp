#pragma once
// Camera-to-camera calibration (a rig's extrinsics) from one 6-DOF device seen by several
// cameras at the same instants: each camera's pose in the first camera's frame. No DDS, no
// files: the views come in as plain values (vg-calibrate extrinsics reads them from records of
// vg/observation6). docs/tracker.md, "vg-calibrate extrinsics".
//  1. Match: instants where the first camera and another both have a single-view pose, by
//     capture stamp within max_stamp_gap_ns.
//  2. Initial rig: for each other camera k, T_0k = T_0,dev(t) T_k,dev(t)^-1 at every shared
//     instant, averaged robustly (rotations: chordal mean projected onto SO(3), refined after
//     dropping those more than 3 median deviations away; translations: the mean of the kept).
//  3. Bundle adjustment: Levenberg-Marquardt over every observed point of every camera at the
//     matched instants, unknowns the device's pose per instant (in camera 0's frame) and each
//     camera's pose (camera 0 fixed), residuals the normalised reprojection errors divided by
//     each point's sigma.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vg/camera/reprojection.hpp"

namespace vg::calib {

// A rigid transform p_a = R p_b + t (the reprojection's, shared with tracker/fusion).
using RigidPose = camera::RigidPose;

struct ObservedPoint {
  Eigen::Vector3d model_m;     // in the device frame
  Eigen::Vector2d normalised;  // undistorted normalised image point
  double sigma{1e-3};          // of each coordinate
};

// What one camera saw at one instant.
struct CameraView {
  std::int64_t capture_ns{0};
  std::optional<RigidPose> device_pose;  // single-view pose: p_cam = R p_dev + t
  std::vector<ObservedPoint> points;
};

struct CameraViews {
  std::string id;
  std::vector<CameraView> views;  // in any order
};

struct ExtrinsicsOptions {
  // Two cameras' views are one instant when their capture stamps differ by at most this much
  // (0: equal stamps; unsynchronised cameras need the device still, or nearly, meanwhile).
  std::int64_t max_stamp_gap_ns{1'000'000};
  int min_shared_instants{20};  // per camera with the first one; fewer: refused
  int max_instants{150};        // used in the adjustment, spread evenly over the matched ones
  int max_iterations{50};
};

struct CameraFit {
  std::string id;
  RigidPose pose;            // in the first camera's frame: p_cam0 = R p_cam + t
  int shared_instants{0};    // with the first camera
  int residuals{0};          // points of this camera in the adjustment
  double rms_normalised{0};  // RMS of the reprojection error (per coordinate), normalised units
  double rms_sigma{0};       // the same in units of each point's sigma
};

struct ExtrinsicsResult {
  std::vector<CameraFit> cameras;  // in input order; the first is the identity
  int instants{0};                 // in the adjustment
  int iterations{0};
  double initial_rms_sigma{0}, final_rms_sigma{0};
};

// Refused input: fewer than two cameras, or too little overlap; the message says which camera,
// how many instants it shares with the first, and how many are needed.
class ExtrinsicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ExtrinsicsResult calibrate_extrinsics(const std::vector<CameraViews>& cameras,
                                      const ExtrinsicsOptions& options = {});

// The robust mean of step 2 (exposed for tests).
RigidPose robust_mean(const std::vector<RigidPose>& poses);

}  // namespace vg::calib
