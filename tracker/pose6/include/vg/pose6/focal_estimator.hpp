#pragma once
// Running focal-length estimate over many frames (improves on thesis 5.4, which froze the
// focal length of the first frame). Each well-conditioned frame adds its two constraints
// (vg/pose6/focal.hpp) to least-squares normal equations; a frame's equations carry its
// information naturally (their coefficients grow as sin^2 of the tilt, so its weight as
// sin^4, the inverse variance of its focal estimate), optionally down-weighted away from the
// image centre where distortion biases it. An optional forgetting factor lets the
// estimate follow a zoom change. Frames are refused when near fronto-parallel (tilt below
// min_tilt_deg), inconsistent (the two constraints of a rigid view agree on one f; those of
// four stray points do not), or outliers against a converged estimate.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"
#include "vg/pose6/focal.hpp"

namespace vg::pose6 {

struct FocalEstimatorOptions {
  FocalModel model{FocalModel::Single};
  Eigen::Vector2d principal_point_px{320.0, 240.0};
  double scale_px{640.0};         // normalising length s (the image width is fine)
  double min_tilt_deg{8.0};       // conditioning threshold (docs/pose6.md)
  double max_inconsistency{0.6};  // the frame's two constraints must agree on f
                                  //   (|c x - b| / |b|); stray points do not
  // > 0: weight a frame by max(exp(-(r / this)^2), 0.01), r the distance of the pattern's
  // origin from the principal point: uncorrected radial distortion biases f less near the
  // centre (thesis 5.4). options_for_image() sets 0.1 x the image width.
  double centre_weight_radius_px{0.0};
  double forgetting{1.0};            // applied before each accepted frame; 1 = keep all
  double outlier_fraction{0.25};     // refuse a frame whose own f is this far from a
  int outlier_test_after_frames{5};  //   converged estimate (after this many frames)
  double converged_relative_error{0.005};
};

struct FocalFrameVerdict {
  bool accepted{false};
  std::string reason;  // why refused; empty when accepted
  double tilt_deg{0.0};
  std::optional<FocalLengths> frame_estimate;  // this frame alone, when it has one
};

struct FocalConvergence {
  int frames_used{0};
  int frames_refused{0};
  std::optional<double> relative_std_error;  // of f, from the least-squares residuals
  double last_relative_change{0.0};          // |f_new - f_old| / f of the last accepted frame
  bool converged{false};                     // relative_std_error <= converged_relative_error
};

class FocalEstimator {
 public:
  explicit FocalEstimator(FocalEstimatorOptions options = {});

  // Offers the homography (model plane -> pixels) of one frame.
  FocalFrameVerdict add(const Eigen::Matrix3d& h_px);

  [[nodiscard]] std::optional<FocalLengths> estimate() const { return estimate_; }
  [[nodiscard]] FocalConvergence convergence() const;
  [[nodiscard]] const FocalEstimatorOptions& options() const { return options_; }
  void reset();

  // Small JSON file: the model, principal point, scale, the accumulated normal equations and
  // the estimate, so that a restarted tracker resumes where it was. save() returns an error
  // message or nullopt; load() takes the thresholds from `options` and the rest from the file.
  [[nodiscard]] std::optional<std::string> save(const std::string& path) const;
  static Expected<FocalEstimator> load(const std::string& path, FocalEstimatorOptions options);

 private:
  FocalEstimatorOptions options_;
  FocalNormalEquations equations_;
  std::optional<FocalLengths> estimate_;
  int frames_used_{0};
  int frames_refused_{0};
  double last_change_{0.0};
};

}  // namespace vg::pose6
