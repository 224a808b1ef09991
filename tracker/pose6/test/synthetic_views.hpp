#pragma once
// Test helper: views of a planar pattern through a known camera, projected with
// cv::projectPoints (an implementation independent of the solvers under test), plus
// gaussian pixel noise.
#include <random>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/pose6/correspondences.hpp"

namespace vg::pose6::testing {

struct SyntheticCamera {
  cv::Mat k;     // 3x3 CV_64F
  cv::Mat dist;  // 1x5 CV_64F
  int width{640};
  int height{480};
  // The thesis camera: 640x480, 37 deg horizontal FOV, principal point at the centre.
  static SyntheticCamera thesis(double k1 = 0.0);
  [[nodiscard]] double focal_px() const { return k.at<double>(0, 0); }
  [[nodiscard]] camera::CameraModel model() const {
    return camera::CameraModel::from_opencv(k, dist, {width, height});
  }
};

// The position (device plane, metres) of the default 6-DOF pattern's LED `name` (L1..L5, Lt;
// identify::default_pattern, docs/design.md 4).
Eigen::Vector2d led_position(std::string_view name);

// Pixels of model-plane points (z = 0) seen at pose (r, t), plus N(0, noise_px^2) noise.
std::vector<Eigen::Vector2d> project(const SyntheticCamera& camera,
                                     const std::vector<Eigen::Vector2d>& model,
                                     const Eigen::Matrix3d& r, const Eigen::Vector3d& t,
                                     double noise_px, std::mt19937& rng);

// All six LEDs of the default pattern (L2..L5 first, then L1, Lt) at pose (r, t).
Correspondences pattern_view(const SyntheticCamera& camera, const Eigen::Matrix3d& r,
                             const Eigen::Vector3d& t, double noise_px, std::mt19937& rng,
                             bool with_interior = true);

// Poses of the accuracy protocol (docs/design.md 7): a 5x5 grid on the plane z (spanning
// +-fraction of the field of view), orientation Rx(a) Ry(a) Rz(a).
struct ProtocolPose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};
std::vector<ProtocolPose> protocol_poses(const SyntheticCamera& camera, double z_m,
                                         double angle_deg, double fraction = 0.6);

}  // namespace vg::pose6::testing
