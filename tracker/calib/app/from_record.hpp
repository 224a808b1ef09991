#pragma once
// vg-calibrate --from-record: self-calibration from frames of the 6-DOF mouse moving through
// the field of view (a --record-video folder, an image sequence or a video file).
#include <string>

#include "vg/calib/calibrator.hpp"

namespace vg::calib_app {

struct FromRecordOptions {
  std::string source;       // vg-tracker --source syntax: DIR/%06d.png, a video file
  std::string device_file;  // the 6-DOF LED pattern (empty: the design's)
  double fov_deg{50.0};     // the guess identification starts from
  int max_views{80};
  int min_views{12};
  int min_cells{12};  // coverage cells (of 48) the views must reach
  calib::CalibrationOptions options;
};

// The calibration, or throws: std::runtime_error for the input (exit 3),
// calib::CalibrationError when the views are too few or the fit fails (exit 4).
calib::CalibrationResult calibrate_from_record(const FromRecordOptions& o);

}  // namespace vg::calib_app
