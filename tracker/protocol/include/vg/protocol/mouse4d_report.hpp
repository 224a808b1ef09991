#pragma once
// The whole 4-DOF protocol over the four camera/model combinations, and its Markdown report
// (the thesis's Table 4.1 beside ours) and raw CSV.
#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "vg/pose4/tilt.hpp"
#include "vg/protocol/mouse4d_protocol.hpp"

namespace vg::protocol {

struct Mouse4dRunOptions {
  std::vector<double> depths_m{0.9, 1.0, 1.1};
  int frames_per_point{4};
  double orientation_deg{30.0};  // the fixed set angle of the orientation accuracy
  int jitter_frames{300};
  int resolution_frames{20};  // per side of each step
  int rate_frames{200};
  bool quick{false};  // fewer frames everywhere (for tests)
  std::uint64_t seed{1};
};

struct Mouse4dSetupResult {
  Mouse4dSetup setup;
  std::vector<Accuracy4> per_depth;  // same order as the depths
  Accuracy4 all_depths;
  Accuracy4 orientation;
  Jitter4 jitter;
  Resolution4 resolution;
  Range4 range;
  Rate rate_full;
  Rate rate_roi;
  std::vector<Susceptibility> susceptibility;
  std::vector<pose4::TiltError> tilt;  // noise-free error against yaw at (0, 0, 1 m)
};

struct Mouse4dReport {
  Mouse4dRunOptions options;
  std::vector<Mouse4dSetupResult>
      setups;  // calibrated k1, thesis k1, thesis ideal, calibrated ideal
  Records records;
  double roll_range_marked_worst_deg{0};  // roll sweep over 360 deg with B marked brighter
};

// The four setups of the report, the main one first.
std::vector<Mouse4dSetup> report_setups(std::uint64_t seed = 1);

Mouse4dReport run_mouse4d_protocol(const Mouse4dRunOptions& options);

void write_markdown(const Mouse4dReport& report, std::ostream& out, const std::string& command);
void write_csv(const Records& records, std::ostream& out);

}  // namespace vg::protocol
