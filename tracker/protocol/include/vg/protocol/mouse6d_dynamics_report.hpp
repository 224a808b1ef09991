#pragma once
// `vg-measure mouse6d-dynamics`: jitter, filter lag, resolution, Z range and orientation range
// of the 6-DOF mouse on rendered frames, as a Markdown report (thesis Table 5.1 beside ours)
// and the raw per-frame CSV.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "vg/protocol/mouse6d_dynamics.hpp"
#include "vg/protocol/mouse6d_range.hpp"

namespace vg::protocol {

struct Mouse6dDynamicsOptions {
  bool quick{false};  // fewer frames and coarser sweeps (a smoke run)
  std::uint64_t seed{1};
};

// One tuning of the One Euro filter measured the way the defaults are: the slowest of the
// three 10 mm steps, the static jitter at 30 cm (jitter_frames after settling) and the lag at
// 0.5 m/s.
struct FilterTuning6 {
  filter::OneEuroPoseParams params;
  double worst_step_settle_s{kNaN};  // NaN: a step did not settle within its hold
  double jitter_std_m{kNaN}, jitter_std_deg{kNaN};
  double lag_mean_m{kNaN};
};

struct Mouse6dDynamicsReport {
  Mouse6dSetup setup;
  filter::OneEuroPoseParams filter;
  int jitter_frames{0}, jitter_settle_frames{0};
  std::vector<Jitter6> jitter;
  LagSpec6 lag_spec;
  std::vector<Lag6> lag;               // one per prediction horizon
  std::vector<Step6> steps;            // a 10 mm step along X, Y and Z at the reference pose
  std::vector<FilterTuning6> tunings;  // the defaults first, then the alternatives tried
  // A smoother tuning for far work (beta / 10): jitter at 1 m and 2 m, and its lag.
  filter::OneEuroPoseParams far_filter;
  std::vector<Jitter6> far_jitter_default, far_jitter_tuned;
  Lag6 far_lag_tuned;
  Resolution6 resolution;      // at 30 cm (the reference case)
  Resolution6 resolution_far;  // at 1 m
  int resolution_frames_per_side{0};
  std::vector<RangeZ6> range_z;
  int range_frames{0};
  std::vector<AngleRange6> angles;
  int angle_frames{0};
  // The same far and tilt sweeps with the detector's threshold lowered (what limits them).
  double low_threshold_dn{15};
  RangeZ6 range_z_low_threshold;
  std::vector<AngleRange6> angles_low_threshold;  // RX, RY
  std::vector<Record6> records;
};

// The default jitter cases: 30 cm at the protocol's 20/20/20 degrees (the reference), 30 cm
// frontal and tilted, 15 cm frontal (tilted, the pattern leaves the view), 50 cm, 1 m, 2 m.
std::vector<StaticCase6> default_jitter_cases();

Mouse6dDynamicsReport run_mouse6d_dynamics(const Mouse6dDynamicsOptions& options);
void write_dynamics_markdown(const Mouse6dDynamicsReport& report, std::ostream& out,
                             const std::string& command);

}  // namespace vg::protocol
