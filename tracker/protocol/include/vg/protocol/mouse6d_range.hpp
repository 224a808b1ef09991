#pragma once
// The 6-DOF mouse's working range (docs/design.md 7) on rendered frames: the Z interval
// along the optical axis where tracking holds, with the accuracy at each depth, and the
// orientation range of each angle swept alone, with where and why it ends.
#include <array>
#include <string>
#include <vector>

#include "vg/protocol/mouse6d_frames.hpp"
#include "vg/protocol/stats.hpp"

namespace vg::protocol {

// Tracking holds at a pose when every frame gives a pose and none is false: position error
// within max(2 mm, 2 % of Z) and orientation error within 5 degrees.
struct HoldRule6 {
  double min_position_tolerance_m{0.002};
  double position_tolerance_of_z{0.02};
  double angle_tolerance_deg{5.0};
};

struct PoseCheck6 {
  int frames{0};
  int tracked{0};
  int false_poses{0};
  ErrorStats position_m;      // |position error| (3-D)
  ErrorStats angle_deg;       // rotation angle of the error
  Spread z_raw, z_filtered;   // jitter of Z (the noisiest axis)
  double min_led_flux_dn{0};  // faintest visible LED (truth), for the "why"
  double min_led_peak_dn{0};  // its brightest pixel, against the detection threshold
  int visible_leds{0};        // fewest LEDs showing in a frame (truth)
  std::string failure;        // first failure seen
  bool holds() const { return frames > 0 && tracked == frames && false_poses == 0; }
};

PoseCheck6 check_pose6(
    const Mouse6dSetup& setup, const synth::Pose& pose, int frames, const HoldRule6& rule = {},
    const std::string& case_name = "", std::vector<Record6>* records = nullptr,
    const device::Mouse6dProcessing& processing = device::default_mouse6d_processing());

struct DepthPoint6 {
  double z_m{0};
  PoseCheck6 check;
};

struct RangeZ6 {
  std::array<double, 3> euler_deg{20, 20, 20};
  std::vector<DepthPoint6> points;      // in the order swept
  double min_z_m{kNaN}, max_z_m{kNaN};  // the contiguous interval around the start that holds
  std::string below_min, above_max;     // why the first depth outside fails
};

// Sweeps Z on the optical axis from `start_z_m` down through `near_z_m` and up through
// `far_z_m`; stops each way at the first depth that fails.
RangeZ6 measure_range_z6(
    const Mouse6dSetup& setup, const std::array<double, 3>& euler_deg, double start_z_m,
    const std::vector<double>& near_z_m, const std::vector<double>& far_z_m, int frames_per_depth,
    std::vector<Record6>* records = nullptr,
    const device::Mouse6dProcessing& processing = device::default_mouse6d_processing());

struct AngleRange6 {
  int axis{0};  // 0 RX, 1 RY, 2 RZ
  double z_m{0.3};
  std::vector<std::pair<double, PoseCheck6>> points;
  double min_deg{kNaN}, max_deg{kNaN};  // holds over [min, max] around 0
  std::string below_min, above_max;
};

// Sweeps one Euler angle (the others 0) at Z on the optical axis, by step_deg from 0 each
// way up to limit_deg, stopping each way at the first angle that fails.
AngleRange6 measure_angle_range6(
    const Mouse6dSetup& setup, int axis, double z_m, double step_deg, double limit_deg,
    int frames_per_angle, std::vector<Record6>* records = nullptr,
    const device::Mouse6dProcessing& processing = device::default_mouse6d_processing());

// "lost: too few blobs (3 LEDs visible, faintest 40 DN)" and the like.
std::string describe_failure(const PoseCheck6& c);

}  // namespace vg::protocol
