#pragma once
// The tracker's 4-DOF processing of one frame: detect the bright targets (vg::detect), then
// the 4-DOF pose (vg::pose4). What the protocol times and measures.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/pose4/pose4_estimator.hpp"
#include "vg/pose4/windowed_centroid.hpp"

namespace vg::protocol {

struct Mouse4dProcessing {
  detect::DetectParams detect{};  // threshold etc. (see Mouse4dProcessor for the defaults)
  // Per-frame threshold: histogram median + k robust sigmas, never below detect.threshold
  // (for scenes with ambient light). Off: the fixed threshold, cheapest.
  bool adaptive_threshold{false};
  double adaptive_k{8.0};
  // Re-centre each spot with pose4::windowed_centroid (unbiased for symmetric spots).
  bool windowed_centroid{true};
  pose4::WindowedCentroidParams centroid{};
  // ROI tracking (thesis 3.3): once both LEDs are found, search only a window around each
  // predicted LED position; when a window does not hold exactly one target, the same frame
  // is searched whole again, so ROI tracking never loses a frame that full search would keep.
  bool roi_tracking{false};
  double roi_margin_px{6.0};
  pose4::Device4 device{};
  pose4::PlausibilityRules rules{};
};

Mouse4dProcessing default_mouse4d_processing();

class Mouse4dProcessor {
 public:
  Mouse4dProcessor(std::shared_ptr<const pose4::Pose4Model> model, Mouse4dProcessing config);

  // Bad images (empty, not 8-bit grey) give a lost result, never an exception.
  pose4::Result process(const cv::Mat& image);

  const std::vector<pose4::Spot>& last_spots() const { return spots_; }
  // Frames searched whole (acquisitions) so far; with ROI tracking, the rest used windows.
  std::int64_t full_searches() const { return full_searches_; }

 private:
  bool detect_full(const cv::Mat& image);
  bool detect_windows(const cv::Mat& image);
  void add_spot(const cv::Mat& image, const detect::Target& t);

  Mouse4dProcessing config_;
  detect::BlobDetector detector_;
  pose4::Pose4Estimator estimator_;
  std::vector<pose4::Spot> spots_;
  bool capped_{false};
  std::int64_t full_searches_{0};
  // ROI state: the last LED spots and their motion (px per frame).
  bool have_track_{false};
  std::array<pose4::Spot, 2> track_{};
  std::array<cv::Point2d, 2> velocity_{};
};

}  // namespace vg::protocol
