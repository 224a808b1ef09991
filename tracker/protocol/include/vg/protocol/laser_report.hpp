#pragma once
// The whole laser-pointer protocol (thesis Table 6.1) and its Markdown report (the thesis's
// column beside ours) and raw CSV.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "vg/protocol/laser_protocol.hpp"

namespace vg::protocol {

struct LaserRunOptions {
  int frames_per_point{4};
  int jitter_frames{300};
  int rate_frames{120};
  int rate_repeats{5};
  bool quick{false};  // fewer frames everywhere (for tests)
  std::uint64_t seed{1};
};

struct LaserReport {
  LaserRunOptions options;
  LaserSetup setup;           // the thesis's setup: 2 m, 15° off-axis, indoor ambient
  LaserAccuracy accuracy;     // 5 x 5 grid at 15°
  LaserAccuracy accuracy_30;  // the same at 30° off-axis (the thesis's informal limit)
  LaserJitter jitter;
  LaserRate rate;      // full search (the screen's box) every frame
  LaserRate rate_roi;  // the same frames with ROI tracking (vg-tracker --roi)
  std::vector<OffAxisRow> off_axis;
  std::vector<LensRow> lens;  // k1 = -0.2: ideal, no lens model, self-calibrated, camera file
  std::vector<SusceptibilityRow> susceptibility;
  std::vector<RoomChangeRow> room_changes;
  // The same changes with the threshold fixed at calibration (follow_background off).
  std::vector<RoomChangeRow> room_changes_fixed;
  LaserRecords records;
};

LaserReport run_laser_protocol(const LaserRunOptions& options);
void write_laser_markdown(const LaserReport& report, std::ostream& out, const std::string& command);
void write_laser_csv(const LaserRecords& records, std::ostream& out);

}  // namespace vg::protocol
