#pragma once
// Runs a scripted motion of the 6-DOF mouse through the synthetic camera and the tracker's
// processing (vg::device::Mouse6dProcessor, defaults) and the pose filter the tracker applies;
// hands each frame's truth, raw and filtered pose to a callback. The building block of the jitter,
// lag, resolution and range measurements (docs/design.md 7).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vg/device/mouse6d_processor.hpp"
#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/pose6/pose.hpp"
#include "vg/protocol/mouse6d_protocol.hpp"
#include "vg/synth/frame_truth.hpp"
#include "vg/synth/motion.hpp"

namespace vg::protocol {

struct Frame6 {
  const synth::FrameTruth* truth{nullptr};
  std::optional<pose6::Pose6> raw;       // the processor's pose (absent: lost)
  std::optional<pose6::Pose6> filtered;  // through the filter (absent when raw is)
  std::string failure;                   // why lost
  double min_led_flux_dn{0};             // faintest visible LED's total signal (truth)
  double min_led_peak_dn{0};  // of the visible LEDs, the lowest brightest pixel at its spot
  int visible_leds{0};        // LEDs the truth says show in the image
};

// Renders every frame of `motion`, processes it, filters the pose (reset when lost, as the
// tracker does) and calls `on_frame`. The filter sees the frames' capture stamps.
// `processing` configures the processor (its `filter` is ignored: `filter_params` is used);
// of `setup` only the camera, lens, sensor noise and seed are used (not `setup.centre`: the
// centre refinement is `processing.centre`, the tracker's default unless set).
void run_mouse6d_frames(
    const Mouse6dSetup& setup, synth::Motion motion, const filter::OneEuroPoseParams& filter_params,
    const std::function<void(const Frame6&)>& on_frame,
    const device::Mouse6dProcessing& processing = device::default_mouse6d_processing());

// Angle (deg) of the rotation between the estimate and the truth.
double angle_error_deg(const pose6::Pose6& estimate, const synth::Pose& truth);
// A pose at `t` with the protocol's Euler angles (degrees, R = Rx Ry Rz).
synth::Pose pose_deg(double rx, double ry, double rz, const Eigen::Vector3d& t);

// One CSV row per processed frame (the raw data behind the report).
struct Record6 {
  std::string measure;  // jitter, lag, resolution, range-z, range-angle
  std::string case_name;
  std::int64_t frame{0};
  std::array<double, 6> truth{};  // x y z (m), rx ry rz (deg)
  bool tracking{false};
  std::array<double, 6> raw{};
  std::array<double, 6> filtered{};
  std::string failure;
};
Record6 make_record(const std::string& measure, const std::string& case_name, const Frame6& f);
void write_records_csv(const std::vector<Record6>& records, std::ostream& out);

}  // namespace vg::protocol
