#pragma once
// The 4-DOF mouse (thesis chapter 4), frame by frame: detect the bright targets (vg::detect),
// re-centre them, find the LED pair and its pose (vg::pose4), then the pose filter. The tracker
// publishes what this returns and the measurement protocol measures it.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/core/frame.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/detect/fragments.hpp"
#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/camera_source.hpp"
#include "vg/device/overlay.hpp"
#include "vg/filter/pose_filter.hpp"
#include "vg/filter/pose_filter_factory.hpp"
#include "vg/pose4/pose4_estimator.hpp"

namespace vg::device {

// A spot whose light spreads far past what the threshold keeps of it (defocus: a 5 px blur
// circle makes a 2.2 px LED at 1.3 m a disc of ~110 px about 8 DN over the background, of
// which the 25 DN threshold keeps 2-8 px of noise peaks): the windowed centroid's window, sized
// from that area, lies inside the disc and follows the noise. When the window's background ring is
// brighter than a ring twice as far out by more than ring_excess of the spot's peak over the
// latter, the window is doubled (at most max_doublings times) and the centre measured again
// from where it is. A compact spot's rings both see the background: nothing changes.
// A smear (motion blur: an LED moving ~8 px in a whole-frame exposure) is longer than the round
// window of its area: when the blob's longest box side exceeds `elongation` times its
// equivalent diameter, the window starts as wide as that side (a round spot's box, or an LED
// with a hot pixel beside it, stays below 1.5).
struct SpreadSpots {
  int max_doublings{3};  // 0: off
  double ring_excess{0.05};
  double elongation{1.5};  // 0: off
};

struct Mouse4dProcessing {
  detect::DetectParams detect{};  // threshold etc. (see default_mouse4d_processing)
  // Fragments of a spot (its halo broken up at the threshold, a hot pixel in it) are dropped
  // before the pair search (detect::remove_fragments).
  detect::FragmentRules fragments{};
  // With more than two plausible LEDs, the pair near where the last frame's LEDs are expected
  // is the device (pose4::ExpectedPair): its reach is twice the spot's equivalent side + its
  // motion + this margin.
  bool expect_from_last_pair{true};
  // Per-frame threshold: histogram median + k robust sigmas, never below detect.threshold
  // (for scenes with ambient light). Off: the fixed threshold, cheapest.
  bool adaptive_threshold{false};
  double adaptive_k{8.0};
  // Re-centre each spot with detect::windowed_centroid (unbiased for symmetric spots).
  bool windowed_centroid{true};
  detect::WindowedCentroidParams centroid{};
  SpreadSpots spread{};
  // ROI tracking (thesis 3.3): once both LEDs are found, search only a window around each
  // predicted LED position; when a window does not hold exactly one target, the same frame
  // is searched whole again, so ROI tracking never loses a frame that full search would keep.
  bool roi_tracking{false};
  double roi_margin_px{6.0};
  pose4::Device4 device{};
  pose4::PlausibilityRules rules{};
  filter::PoseFilterKind filter{filter::PoseFilterKind::None};
};

// The tracker's defaults: threshold 25 DN, weighted refinement, windowed centroid, depth
// 0.1-5 m; the device is the built-in one (LED size unknown).
Mouse4dProcessing default_mouse4d_processing();

struct Mouse4dResult {
  std::int64_t frame{0};
  Nanos capture_ns{0};
  pose4::Result raw;                 // the estimator's result, before the filter
  std::optional<pose4::Pose4> pose;  // what to publish: filtered, present only when tracking
  Overlay overlay;
  // A whole-frame search: the spots that passed the detector's filters, and how many of them
  // its max_targets cap left out (the largest were kept; such a frame is tracked only when its
  // pair dominates every spot, kept or left out: Mouse4dProcessor::dominates_over_cap).
  std::size_t blobs_found{0};
  std::size_t blobs_dropped{0};
  bool tracking() const { return pose.has_value(); }
};

class Mouse4dProcessor {
 public:
  // A fixed pose model (the protocol: the model of its setup).
  Mouse4dProcessor(std::shared_ptr<const pose4::Pose4Model> model, Mouse4dProcessing config);
  // The tracker: the model is built on the first frame from the camera, the full pinhole model
  // with a calibrated camera, else the thesis's FOV model (eq. 4.1.1-4.1.3). Throws
  // std::invalid_argument for a filter kind it does not know.
  Mouse4dProcessor(CameraSource camera, Mouse4dProcessing config);

  // Bad images (empty, not 8-bit grey) give a lost result, never an exception; a frame whose
  // size a calibrated camera was not made for throws DeviceError.
  Mouse4dResult process(const Frame& frame);
  // The estimator's result only (no filter state is kept for it): the protocol's entry.
  pose4::Result process(const cv::Mat& image);

  const std::vector<detect::Target>& last_spots() const { return spots_; }
  // Frames searched whole (acquisitions) so far; with ROI tracking, the rest used windows.
  std::int64_t full_searches() const { return full_searches_; }
  const Mouse4dProcessing& config() const { return config_; }

 private:
  void ensure_model(int width, int height);
  pose4::Result estimate(const cv::Mat& image);
  bool detect_full(const cv::Mat& image);
  bool detect_windows(const cv::Mat& image);
  void add_spot(const cv::Mat& image, const detect::Target& t);
  // The windowed centroid of a spot, its window grown while the spot's light reaches past it
  // (SpreadSpots); nullopt when the centroid fails (the detector's centre is kept).
  std::optional<cv::Point2d> centre_of(const cv::Mat& image, const detect::Target& s) const;
  // A frame over the detector's cap: the chosen pair is the device only when both its spots
  // are at least rules.dominance_ratio times larger (area) than every other spot kept and than
  // the smallest kept (every spot left out is no larger): then no spot the cap left out could
  // make another pair the choice (pose4's dominance rule holds over all of them).
  bool dominates_over_cap(const pose4::Result& r) const;
  // Where the last pair's LEDs should be in this frame (none without a last pair).
  std::optional<pose4::ExpectedPair> expected_pair() const;

  Mouse4dProcessing config_;
  std::optional<CameraSource> camera_;  // set: the model follows the frame size
  detect::BlobDetector detector_;
  std::unique_ptr<pose4::Pose4Estimator> estimator_;
  std::unique_ptr<filter::PoseFilter> filter_;
  int width_{0}, height_{0};
  std::vector<detect::Target> spots_;
  std::vector<detect::Target> targets_;  // one detection's targets, before their refinement
  bool capped_{false};
  double cap_floor_area_{0};           // capped: the smallest area the cap kept
  std::size_t found_{0}, dropped_{0};  // the last whole-frame search's (0 with windows)
  std::int64_t full_searches_{0};
  // The last LED spots and their motion (px per frame): the ROI windows and the expected pair.
  bool have_track_{false};
  std::array<detect::Target, 2> track_{};
  std::array<cv::Point2d, 2> velocity_{};
};

}  // namespace vg::device
