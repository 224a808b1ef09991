#include "vg/calib/self_calibration.hpp"

namespace vg::calib {

std::string missing_views(const PatternViewCollector& collector,
                          const SelfCalibrationRules& rules) {
  const auto views = static_cast<int>(collector.views().size());
  if (views < rules.min_views) {
    return "only " + std::to_string(views) + " frames show the whole pattern (" +
           std::to_string(rules.min_views) +
           " needed): move the 6-DOF mouse through the field of view, turned in several directions";
  }
  const int cells = collector.coverage().cells_covered();
  if (cells < rules.min_cells) {
    return "the pattern covered " + std::to_string(cells) + " of the image's " +
           std::to_string(kCoverageCols * kCoverageRows) + " cells (" +
           std::to_string(rules.min_cells) +
           " needed): the lens cannot be estimated where the pattern never went; move it closer to "
           "the image's sides and corners";
  }
  return {};
}

std::vector<PatternView> views_to_fit(const PatternViewCollector& collector,
                                      const SelfCalibrationRules& rules) {
  if (const std::string why = missing_views(collector, rules); !why.empty())
    throw CalibrationError(why);
  return collector.select(static_cast<std::size_t>(rules.max_views));
}

PatternCalibration self_calibrate(const PatternViewCollector& collector,
                                  const SelfCalibrationRules& rules) {
  return calibrate_from_views(views_to_fit(collector, rules), collector.image_size(), rules.options,
                              static_cast<std::size_t>(rules.min_views));
}

}  // namespace vg::calib
