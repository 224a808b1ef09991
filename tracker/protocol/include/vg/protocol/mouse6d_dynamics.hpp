#pragma once
// The 6-DOF mouse in time (docs/design.md 7) on rendered frames: jitter of a static
// device raw and through the One Euro filter, the lag the filter adds in motion (with and
// without its constant-velocity prediction), and the resolution.
#include <array>
#include <string>
#include <vector>

#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/protocol/mouse6d_frames.hpp"
#include "vg/protocol/stats.hpp"

namespace vg::protocol {

struct StaticCase6 {
  std::string name;
  Eigen::Vector3d position_m{0.0, 0.0, 0.30};
  std::array<double, 3> euler_deg{20.0, 20.0, 20.0};
};

// Spread of the six outputs: X, Y, Z (m) and RX, RY, RZ (deg), each std and peak-to-peak.
struct Spread6 {
  std::array<Spread, 6> axis;
  double worst_position_std_m() const;
  double worst_angle_std_deg() const;
};

struct Jitter6 {
  StaticCase6 pose;
  int frames{0};  // measured (after settling)
  int lost{0};
  Spread6 raw, filtered;
};

// The device held still for settle_frames + frames frames (60 Hz, sensor noise); the spread
// is taken over the last `frames` so the filter has forgotten its first sample.
Jitter6 measure_jitter6(const Mouse6dSetup& setup, const StaticCase6& pose, int frames,
                        int settle_frames, const filter::OneEuroPoseParams& params,
                        std::vector<Record6>* records = nullptr);

struct LagSpec6 {
  Eigen::Vector3d start_m{-0.10, 0.0, 0.50};
  Eigen::Vector3d velocity_mps{0.5, 0.0, 0.0};
  std::array<double, 3> euler_deg{20.0, 20.0, 20.0};
  int rest_frames{60};    // at rest first, so the filter starts settled
  int moving_frames{24};  // 0.4 s at 60 Hz: 0.2 m across the view at 50 cm
};

struct Lag6 {
  double prediction_s{0};
  // Along the motion, over the moving frames: truth - filtered (what the user sees), the raw
  // pose's own error, and raw - filtered (what the filter adds). Positive = behind.
  ErrorStats filtered_behind_m, raw_behind_m, added_m;
  double added_end_m{0};          // at the last moving frame (steadiest)
  double static_jitter_std_m{0};  // worst-axis position std at rest, with this prediction
  int lost{0};
};

Lag6 measure_lag6(const Mouse6dSetup& setup, const LagSpec6& spec,
                  const filter::OneEuroPoseParams& params, std::vector<Record6>* records = nullptr);

// A step of a resting device: at rest rest_frames (the filter settled), then moved by step_m
// from one frame to the next and held. The settling time is how long after the first frame at
// the new place the filtered position takes to come, and stay, within tolerance_m of where the
// raw poses put it (their mean over the second half of the hold: the raw pose's own bias is
// not the filter's), at the camera's 60 Hz stamps.
struct StepSpec6 {
  StaticCase6 pose{"reference", {0.0, 0.0, 0.30}, {20.0, 20.0, 20.0}};
  Eigen::Vector3d step_m{0.010, 0.0, 0.0};
  int rest_frames{120};  // 2 s
  int hold_frames{60};   // 1 s
  double tolerance_m{1e-4};
};

struct Step6 {
  StepSpec6 spec;
  int settle_frames{-1};  // frames after the first one at the new place; -1: not within the hold
  double settle_s{kNaN};  // the same in seconds of capture stamps
  double first_error_m{kNaN};  // filtered - target on the first frame at the new place
  double raw_worst_m{kNaN};    // the raw poses' worst distance from the target over the hold
  int lost{0};
};

Step6 measure_step6(const Mouse6dSetup& setup, const StepSpec6& spec,
                    const filter::OneEuroPoseParams& params,
                    std::vector<Record6>* records = nullptr);

// Smallest step after which every output frame lies beyond all the outputs before it
// (frames_per_side each side), for each of the six raw outputs; NaN when no tried step
// resolves. The frames after the step have their own noise (another seed).
struct Resolution6 {
  StaticCase6 pose;
  std::array<double, 6> step{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};  // m, m, m, deg, deg, deg
};
Resolution6 measure_resolution6(const Mouse6dSetup& setup, const StaticCase6& pose,
                                int frames_per_side);

}  // namespace vg::protocol
