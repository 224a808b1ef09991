#pragma once
// The measurement protocol for the 6-DOF mouse (thesis Table 5.1): the synthetic camera
// renders the default pattern, the tracker's processing (device::Mouse6dProcessor: vg::detect
// blobs -> spot centre -> vg::identify labelling -> vg::pose6 pose, calibrated or
// auto-calibrated) runs on the images.
#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/device/mouse6d_processor.hpp"
#include "vg/identify/identifier.hpp"
#include "vg/identify/trigger_debouncer.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/pose.hpp"
#include "vg/protocol/mouse4d_protocol.hpp"
#include "vg/protocol/stats.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

// Calibrated: the true intrinsics and distortion (a perfect calibration). Autocal: the
// thesis's method, no camera file: focal length learnt online, principal point at the centre.
enum class PoseMode { Calibrated, Autocal };
// How each blob's centre is refined: the gaussian-windowed centroid (detect::windowed_centroid,
// the tracker's default) or the spot-profile fit (detect::fit_spot: at the noise floor).
enum class CentreMethod { Windowed, SpotFit };

struct Mouse6dSetup {
  Lens lens{Lens::Distorted};
  int width{640};
  int height{480};
  double hfov_deg{37.0};
  double k1{-0.2};
  double read_noise_dn{2.0};
  std::uint64_t seed{1};
  PoseMode mode{PoseMode::Calibrated};
  CentreMethod centre{CentreMethod::Windowed};  // as vg-tracker
  bool noise{true};                             // false: noise-free rendering (only 8-bit rounding)

  std::string label() const;
};

synth::Scene mouse6d_scene(const Mouse6dSetup& setup, synth::Motion motion);

// What Mouse6dProcessor runs for a setup: the tracker's processing (no filter, the setup's
// centre method) and camera (the renderer's in calibrated mode, the FOV in auto-calibrated).
device::Mouse6dProcessing mouse6d_processing(const Mouse6dSetup& setup);
device::CameraSource mouse6d_camera(const Mouse6dSetup& setup);

struct Mouse6dOutput {
  identify::Identification identification;
  std::optional<pose6::Pose6> pose;  // the solver's raw pose, present only when tracking
  std::string failure;               // why not, when no pose
  int blobs{0};
};

// The tracker's own 6-DOF processing (device::Mouse6dProcessor, as vg-tracker runs it) set up
// for the protocol's camera: the true intrinsics and distortion in calibrated mode, the FOV
// only in auto-calibrated mode; the spot centre method and the sensor's noise model; no
// filter (the protocol filters beside it to report both).
class Mouse6dProcessor {
 public:
  explicit Mouse6dProcessor(const Mouse6dSetup& setup);
  Mouse6dOutput process(const cv::Mat& image);
  // The auto-calibrated solver (nullptr in calibrated mode).
  const pose6::AutocalPoseSolver* autocal() const { return device_.autocal(); }

 private:
  device::Mouse6dProcessor device_;
  std::int64_t frame_{0};
};

// Errors of the six pose axes: X, Y, Z (metres), RX, RY, RZ (degrees).
struct Errors6 {
  std::array<ErrorStats, 6> axis;
  void add(const std::array<double, 6>& e) {
    for (std::size_t i = 0; i < 6; ++i) axis[i].add(e[i]);
  }
};

struct Accuracy6 {
  ErrorStats x, y, z;     // metres, every frame (raw, no filter)
  ErrorStats rx, ry, rz;  // degrees
  ErrorStats z_centred;   // Z at the centre of each plane (the thesis's Z row: "when centred")
  int frames{0};
  int lost{0};
  int positions{0};
  // Per position: the mean error over its frames (bias; its own noise is std / sqrt(N)) and
  // the RMS over positions of the per-position standard deviation (noise).
  Errors6 bias;
  std::array<double, 6> noise_std{};
  // The tracker's default output (One Euro filter, default parameters, reset when the device
  // is set down at a position): the error at the last frame of each position (settled).
  Errors6 filtered;
  // Cramer-Rao bound of the pose per frame (calibrated model, the renderer's spot and sensor):
  // RMS and worst over the positions of each axis's standard deviation.
  std::array<double, 6> crb_rms{}, crb_worst{};
  // Auto-calibration: the focal estimate at the end and its relative error.
  double focal_px{0}, focal_error{0};

  std::array<const ErrorStats*, 6> raw() const { return {&x, &y, &z, &rx, &ry, &rz}; }
};

// 5 x 5 positions at each depth with the orientation fixed (thesis 1.4.2; Table 5.1 at 30 cm,
// "Z centred at 30 cm +- 5 cm"): +-30 x +-20 mm at 30 cm, scaled with depth so that the whole
// pattern stays in view at 25 cm (+-25 x +-16.7 mm there).
synth::GridSpec mouse6d_grid(std::vector<double> depths_m = {0.25, 0.30, 0.35},
                             double angle_deg = 20.0, int frames_per_point = 1);

// Auto-calibrated mode first runs `warmup_passes` passes over the grid (its focal estimate
// converges over the well-conditioned frames), then measures.
Accuracy6 measure_accuracy6(const Mouse6dSetup& setup, const synth::GridSpec& grid,
                            int warmup_passes = 1);

// Per-axis pose standard deviations (X, Y, Z in m; RX, RY, RZ in deg) that the Cramer-Rao
// bound of each visible LED's centre gives for the calibrated pose at this frame's truth.
std::array<double, 6> pose_crb(const synth::Scene& scene, const synth::FrameTruth& truth);

// The thesis's Figure 5.3: error against X at Z = 30 cm, Y = 0 (frames_per_point frames per
// X, mean error).
struct ErrorAlongX {
  std::vector<double> x_m;
  std::vector<std::array<double, 6>> mean_error;  // per X: X, Y, Z (m), RX, RY, RZ (deg)
  std::vector<int> lost;
};
ErrorAlongX measure_error_along_x(const Mouse6dSetup& setup, const std::vector<double>& x_m,
                                  double angle_deg, int frames_per_point, int warmup_passes = 1);

struct TriggerTiming {
  int presses{0}, releases{0};  // edges emitted
  int true_presses{0}, true_releases{0};
  int worst_delay_frames{0};  // emitted frame - first frame showing the change
  int spurious{0};
};
// A moving device whose button is pressed for 30 of every 120 frames.
TriggerTiming measure_trigger(const Mouse6dSetup& setup, int frames, int confirm_frames);

void write_mouse6d_markdown(const std::vector<std::pair<Mouse6dSetup, Accuracy6>>& results,
                            const synth::GridSpec& grid, std::ostream& out,
                            const std::string& command);
// Figure 5.3: error against X, one series per label (an SVG with an X-error and an RX-error
// panel), and the same as a Markdown table.
void write_error_along_x_svg(const std::vector<std::pair<std::string, ErrorAlongX>>& series,
                             std::ostream& out);
void write_error_along_x_markdown(const std::vector<std::pair<std::string, ErrorAlongX>>& series,
                                  std::ostream& out);

// The whole 6-DOF accuracy report (vg-measure mouse6d): Table 5.1 for the calibrated and
// auto-calibrated modes on both lenses, the windowed-centroid and noise-free references, the
// comparison along X (Figure 5.3; `svg` gets the plot) and the trigger timing.
struct Mouse6dReportOptions {
  int frames_per_point{4};
  std::uint64_t seed{1};
};
void write_mouse6d_report(const Mouse6dReportOptions& options, std::ostream& markdown,
                          std::ostream& svg, const std::string& command);

}  // namespace vg::protocol
