#pragma once
// Self-calibration from the 6-DOF mouse's views (docs/tracker.md, "Self-calibration"): whether
// the collected views can be fitted, and the fit. One rule for vg-calibrate --from-record and
// vg-tracker --self-calibrate.
#include <string>
#include <vector>

#include "vg/calib/calibrator.hpp"
#include "vg/calib/pattern_views.hpp"

namespace vg::calib {

struct SelfCalibrationRules {
  int min_views{12};
  int min_cells{12};  // coverage cells (of kCoverageCols x kCoverageRows) the views must reach
  int max_views{80};  // views fitted (PatternViewCollector::select)
  CalibrationOptions options{.zero_tangential = true};  // 5-6 points a view: k1 k2 only
};

// Empty when the views suffice; otherwise what is missing and what to do about it.
std::string missing_views(const PatternViewCollector& collector, const SelfCalibrationRules& rules);

// The views to fit (PatternViewCollector::select). Throws CalibrationError with the reason of
// missing_views.
std::vector<PatternView> views_to_fit(const PatternViewCollector& collector,
                                      const SelfCalibrationRules& rules);

// The fit of views_to_fit (calibrate_from_views). Throws CalibrationError: the reason of
// missing_views, or the fit's own.
PatternCalibration self_calibrate(const PatternViewCollector& collector,
                                  const SelfCalibrationRules& rules);

}  // namespace vg::calib
