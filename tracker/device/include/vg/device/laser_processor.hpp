#pragma once
// The laser pointer (thesis chapter 6), frame by frame. The first frames show the screen plain
// white (the viewer's calibration image): they are accumulated and the screen's four outer
// corners found, giving the camera -> screen homography. Then, per frame, the laser spot (the
// brightest small blob inside the screen) is mapped through it to a cursor in continuous
// screen pixels (DESIGN.md 4: corners (0, 0) .. (W, H)).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vg/core/frame.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/device/overlay.hpp"
#include "vg/device/tracking_state.hpp"

namespace vg::device {

struct LaserProcessing {
  int calibration_frames{10};
  int spot_threshold{200};  // the laser spot saturates the sensor; the screen image does not
  // Raise the spot threshold to the white screen's level + spot_noise_k temporal noise sigmas
  // (both measured on the calibration frames), at most max_spot_threshold: the sensor noise on
  // a bright screen then never passes for a laser spot. Off: spot_threshold as given.
  bool adaptive_threshold{true};
  double spot_noise_k{6.0};
  int max_spot_threshold{250};
  double min_spot_area_px{3};  // smaller blobs are noise, not the laser
  double max_spot_area_px{400};
  bool windowed_centroid{true};  // re-centre the spot (pose4::windowed_centroid)
  int screen_width{1024};
  int screen_height{768};
};

struct ScreenCalibration {
  std::array<cv::Point2d, 4> corners_px{};  // TL, TR, BR, BL in the camera image
  cv::Matx33d homography{};                 // camera px -> screen px
  double white_dn{0};                       // mean level of the white screen (camera DN)
  double noise_dn{0};                       // its temporal noise sigma (DN)
  int spot_threshold{0};                    // the threshold used from then on
  // False when the white screen is so bright (ambient light) that a saturating spot cannot
  // stand out from it: no cursor is given then, rather than a guess.
  bool spot_detectable{true};
  int camera_width{0}, camera_height{0};
  int screen_width{0}, screen_height{0};
};

struct LaserResult {
  std::int64_t frame{0};
  Nanos capture_ns{0};
  TrackingState state{TrackingState::Initialising};  // initialising until the screen is found
  // Set on the one frame that completes the screen calibration (that frame has no cursor).
  std::optional<ScreenCalibration> screen;
  std::optional<cv::Point2d> cursor_px;  // screen pixels, when the spot is seen
  std::optional<cv::Point2d> spot_px;    // the spot in the camera image
  Overlay overlay;
  bool calibration_frame() const { return state == TrackingState::Initialising || screen; }
};

class LaserProcessor {
 public:
  // Throws std::invalid_argument for a non-positive screen size or calibration frame count.
  explicit LaserProcessor(LaserProcessing config = {});

  // Bad images (empty, not 8-bit grey) give a lost (or still initialising) result.
  LaserResult process(const Frame& frame);

  bool calibrated() const noexcept { return screen_.has_value(); }
  const std::optional<ScreenCalibration>& screen() const noexcept { return screen_; }
  const LaserProcessing& config() const noexcept { return config_; }

 private:
  void accumulate(const Frame& frame, LaserResult& out);
  void track(const Frame& frame, LaserResult& out);

  LaserProcessing config_;
  detect::BlobDetector detector_;
  cv::Mat accumulated_;  // CV_32F sum of the calibration frames
  cv::Mat accumulated_sq_;  // ... and of their squares
  int accumulated_frames_{0};
  std::optional<ScreenCalibration> screen_;
  std::vector<cv::Point> screen_polygon_;
};

}  // namespace vg::device
