#pragma once
// Self-calibration's views: the 6-DOF mouse's own LED pattern, moved through the field of view,
// is a known planar target seen many times (docs/tracker.md, "Self-calibration"). Each frame
// goes through the mouse6d processing (detection, centre refinement, identification on the raw
// pixels with an approximate pinhole, relaxed rigidity because the lens is not known yet); a
// frame where every corner and identification LED is identified is a view: pattern points
// (metres, z = 0) and their image points (pixels, distorted as seen). select() keeps at most N
// views spread over the image and over the pattern's orientations, for calibrate_from_points.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "vg/calib/calibrator.hpp"
#include "vg/core/frame.hpp"
#include "vg/identify/pattern.hpp"

namespace vg::device {
class Mouse6dProcessor;
}

namespace vg::calib {

struct PatternView {
  std::int64_t frame{0};
  std::vector<int> led;               // the pattern LED of each point
  std::vector<cv::Point3f> object_m;  // pattern plane, z = 0
  std::vector<cv::Point2f> image_px;
};

// Which parts of the image the views cover: a grid of kCoverageCols x kCoverageRows cells, each
// counting the identified LEDs that fell in it.
inline constexpr int kCoverageCols = 8;
inline constexpr int kCoverageRows = 6;
struct Coverage {
  std::array<int, kCoverageCols * kCoverageRows> leds_in_cell{};
  int cells_covered() const;
  // The grid as text, one row per line: '#' 20 LEDs or more, '+' 5 to 19, '.' 1 to 4, ' ' none.
  std::string picture() const;
};

class PatternViewCollector {
 public:
  // `fov_deg`: the horizontal field of view guessed for the identification's pinhole (its
  // rigidity test allows focal lengths from half to twice it).
  PatternViewCollector(identify::Pattern pattern, double fov_deg);
  ~PatternViewCollector();
  PatternViewCollector(const PatternViewCollector&) = delete;
  PatternViewCollector& operator=(const PatternViewCollector&) = delete;

  // True when the frame gave a view. The first frame fixes the image size; a frame of another
  // size throws std::invalid_argument.
  bool add(const Frame& frame);

  std::int64_t frames_seen() const { return frames_; }
  const std::vector<PatternView>& views() const { return views_; }
  const Coverage& coverage() const { return coverage_; }
  cv::Size image_size() const { return size_; }

  // At most `max_views` views: the image's coverage cells and the pattern's tilt taken in
  // turn, so that neither one region nor one orientation dominates the fit.
  std::vector<PatternView> select(std::size_t max_views) const;

 private:
  identify::Pattern pattern_;
  double fov_deg_;
  std::unique_ptr<device::Mouse6dProcessor> processor_;
  cv::Size size_;
  std::int64_t frames_{0};
  std::vector<PatternView> views_;
  Coverage coverage_;
};

// The calibration of the selected views (calibrate_from_points, view names "frame N"), then
// without the views it explains worst (over 3x the median view's RMS, at least 0.05 px: a
// blurred frame, an LED cut by the image's edge, two spots touching), twice at most and never
// below `min_views`.
struct PatternCalibration {
  CalibrationResult result;
  std::size_t views_used{0};
  std::size_t views_dropped{0};
};
PatternCalibration calibrate_from_views(std::vector<PatternView> views, cv::Size image_size,
                                        const CalibrationOptions& options, std::size_t min_views);

}  // namespace vg::calib
