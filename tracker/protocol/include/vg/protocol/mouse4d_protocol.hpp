#pragma once
// The measurement protocol (docs/design.md 7, thesis 1.4) for the 4-DOF mouse, on the synthetic
// camera: the scene is rendered by vg::synth, processed by the tracker's own
// device::Mouse4dProcessor (vg::detect + vg::pose4) and compared with the renderer's ground
// truth.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "vg/device/mouse4d_processor.hpp"
#include "vg/pose4/pose4_model.hpp"
#include "vg/protocol/stats.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

enum class Lens { Ideal, Distorted };

// The tracker's processing (device::default_mouse4d_processing) told the synthetic device's
// LED size (vg::synth::mouse4d_device: 3 mm), as a device file would.
device::Mouse4dProcessing protocol_mouse4d_processing();
enum class Pose4ModelKind { Thesis, Calibrated };

// One camera + model combination. The calibrated model is given the renderer's true camera
// matrix and distortion (a perfect calibration); the thesis model only the FOV.
struct Mouse4dSetup {
  Lens lens{Lens::Distorted};
  Pose4ModelKind model{Pose4ModelKind::Calibrated};
  int width{640};
  int height{480};
  double hfov_deg{37.0};
  double k1{-0.2};  // the distorted lens
  double read_noise_dn{2.0};
  std::uint64_t seed{1};
  device::Mouse4dProcessing processing{protocol_mouse4d_processing()};

  std::string label() const;  // e.g. "calibrated, k1=-0.2"
};

synth::Scene mouse4d_scene(const Mouse4dSetup& setup, synth::Motion motion);
std::shared_ptr<const pose4::Pose4Model> make_model(const Mouse4dSetup& setup);

// One processed frame, for the raw CSV.
struct FrameRecord {
  std::string measure;
  std::string setup;
  std::int64_t frame{0};
  cv::Vec3d true_position_m;
  double true_roll_deg{0};
  bool tracking{false};
  cv::Vec3d position_m;
  double roll_deg{0};
};
using Records = std::vector<FrameRecord>;

struct Accuracy4 {
  ErrorStats x, y, z, roll;  // over every tracked frame (roll in degrees, x/y/z metres)
  ErrorStats z_centred;      // the grid's centre point(s) only (thesis: +-3 mm centred)
  ErrorStats z_off_centre;   // the others (thesis: +-5 mm off-centre)
  int frames{0};
  int lost{0};
};

struct Jitter4 {
  Spread x, y, z, roll;  // metres, degrees
  int lost{0};
};

// Smallest step that moves every output frame beyond all the outputs before the step (NaN:
// none of the steps tried).
struct Resolution4 {
  double x_m{kNaN}, y_m{kNaN}, z_m{kNaN}, roll_deg{kNaN};
};

struct Range4 {
  double min_z_m{kNaN};           // roll 0 (baseline along the image rows)
  double min_z_diagonal_m{kNaN};  // baseline along the image diagonal
  double max_z_m{kNaN};
};

struct Rate {
  double frames_per_s{0};
  double us_per_frame{0};
  int frames{0};
  double tracked_fraction{0};
  double full_search_fraction{0};  // frames searched whole (all of them without ROI)
};

struct Susceptibility {
  std::string condition;
  int frames{0};
  int tracked{0};
  int wrong{0};  // tracked with a position error over 5 mm: a false pose
  double worst_error_m{0};
};

// Grid of the accuracy measurement: 5 x 5 positions at each depth (thesis 1.4.2).
synth::GridSpec accuracy_grid(std::vector<double> depths_m = {0.9, 1.0, 1.1}, double roll_deg = 0.0,
                              int frames_per_point = 1);

Accuracy4 measure_accuracy(const Mouse4dSetup& setup, const synth::GridSpec& grid,
                           Records* records = nullptr);
Jitter4 measure_jitter(const Mouse4dSetup& setup, cv::Vec3d position_m, int frames,
                       Records* records = nullptr);
Resolution4 measure_resolution(const Mouse4dSetup& setup, cv::Vec3d position_m,
                               int frames_per_side);
Range4 measure_range(const Mouse4dSetup& setup);
// Algorithm-only rate: detection + pose on `frames` frames of a smooth motion at 1 m rendered
// beforehand, processed in a loop for 0.3 s of this thread's CPU time, i.e. the rate of one
// dedicated core (setup.processing.roi_tracking
// selects full-frame or ROI search).
Rate measure_rate(const Mouse4dSetup& setup, int frames);
std::vector<Susceptibility> measure_susceptibility(const Mouse4dSetup& setup);

// Truth of a 4-DOF frame: the LED midpoint and the roll of A->B about the camera z axis.
cv::Vec3d true_position(const synth::FrameTruth& truth);
double true_roll_rad(const synth::FrameTruth& truth);
// Roll error, wrapped to the range the device can tell (180 degrees for identical LEDs).
double roll_error_rad(double estimate, double truth, bool full_range);

}  // namespace vg::protocol
