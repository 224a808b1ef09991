#pragma once
// The laser pointer (thesis chapter 6), frame by frame. The first frames show the screen plain
// white (the viewer's calibration image): they are accumulated and the screen's four outer
// corners found, giving the camera -> screen homography. Then, per frame, the laser spot (the
// brightest small blob inside the screen) is mapped through it to a cursor in continuous
// screen pixels (docs/design.md 4: corners (0, 0) .. (W, H)).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vg/core/frame.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/device/camera_source.hpp"
#include "vg/device/laser_clicks.hpp"
#include "vg/device/overlay.hpp"
#include "vg/device/screen_corners.hpp"
#include "vg/device/tracking_state.hpp"

namespace vg::device {

// ROI tracking of the spot (thesis 3.3): after a frame with a cursor the next one is searched
// in a window around the predicted spot (last centre + velocity x frame interval; half-size
// |v| dt + the spot's radius + margin). When the window holds no valid spot, or the spot
// touches the window's edge, the same frame is searched over the whole screen, so ROI never
// loses a frame the full search keeps. A second spot elsewhere on the screen: every frame the
// window served also has a band of the screen outside the window checked (every second row,
// a different 1/screen_check_frames of the rows each frame) for a spot's pixels above the
// threshold; a hit runs the full search, whose hand-over rule (LaserProcessing::handover_*)
// decides between the tracked spot and the other one. So a spot two rows tall or more is seen
// within screen_check_frames frames (0: never, the window alone), at ~1/screen_check_frames
// of a scan of the whole screen per frame (the frame is cold in cache: the scan's cost is
// memory, not arithmetic).
struct LaserRoi {
  bool enabled{false};
  double margin_px{6.0};
  double max_speed_px_s{4000.0};      // predicted velocities are clamped to this
  double frame_period_s{1.0 / 60.0};  // the interval when frames carry no capture stamps
  int screen_check_frames{8};
};

struct LaserProcessing {
  int calibration_frames{10};
  // The calibration frames must show the same (white) screen: a frame with more than
  // calibration_change_fraction of its pixels over calibration_change_dn away from the first
  // one (a new slide: ~24 % of the frame in the synthetic scene; sensor noise on a bright
  // screen: < 0.03 %; a laser spot of ~50 px: 0.02 %, too small to matter) ends the
  // calibration on the frames before it when there are at least min_calibration_frames (at
  // most calibration_frames) of them, else restarts it from that frame (a live source may drop
  // frames: a screen shown white for just the calibration's frames must not let the slide
  // after it into the white level).
  int min_calibration_frames{3};
  int calibration_change_dn{40};
  double calibration_change_fraction{0.01};
  int spot_threshold{200};  // the laser spot saturates the sensor; the screen image does not
  // Raise the spot threshold to the white screen's level + spot_noise_k temporal noise sigmas
  // (both measured on the calibration frames), at most max_spot_threshold: the sensor noise on
  // a bright screen then never passes for a laser spot. Off: spot_threshold as given.
  bool adaptive_threshold{true};
  double spot_noise_k{6.0};
  int max_spot_threshold{250};
  double min_spot_area_px{3};  // smaller blobs are noise, not the laser
  double max_spot_area_px{400};
  // Two valid spots (two pointers, or a reflection and the true spot): without a track the
  // brightest peak wins (then the larger area). While a spot is tracked (the valid spot
  // nearest its predicted position, within the ROI window's reach) it keeps the cursor unless
  // another is clearly better: a peak handover_peak_dn brighter, or a peak as bright and
  // handover_area_ratio times the area. Hysteresis: two equal pointers never swap the cursor
  // frame to frame; the one tracked first keeps it until it goes.
  int handover_peak_dn{16};
  double handover_area_ratio{2.0};
  bool windowed_centroid{true};  // re-centre the spot (detect::windowed_centroid)
  int screen_width{1024};
  int screen_height{768};
  // The room's light after calibration (lights switched on, blinds, a dark slide followed by
  // a white one), with adaptive_threshold: per frame, the background_quantile of about
  // background_samples pixels spread over the screen gives the brightest background level B
  // (a spot or a hand covers too few of them to move it); a rise is taken at once, a fall
  // followed by background_release per frame. The threshold is then
  // B + (spot_noise_k - z) sigma(B), z the quantile's normal deviate (so that a plain white
  // screen gets the calibration's white + spot_noise_k sigma) and sigma(B) the calibrated
  // noise grown with the level as shot noise does. Above max_spot_threshold the screen is
  // washed out: no cursor until the light falls again. Below spot_threshold (the floor
  // holds: a dark slide) the quantile no longer vouches for the screen's brightest parts (a
  // white icon under 0.5 % of the screen is not among its samples, and the room light may have
  // lifted it to the floor): with saturated_at_floor a spot must then also reach
  // max_spot_threshold, as a laser does.
  bool follow_background{true};
  bool saturated_at_floor{true};
  int background_samples{1024};
  double background_quantile{0.995};
  double background_release{0.1};
  LaserRoi roi{};
  // The camera's lens. A calibrated model (a camera file) is undone before the homography: the
  // screen's outline is undistorted before its sides are fitted (a flat screen's edges are
  // straight only without the lens's bending) and every spot before it is mapped. The FOV
  // model (the default, no camera file) has no distortion: pixels are used as they are.
  CameraSource camera{CameraSource::from_fov(37.0)};
  // Without a calibrated model: estimate the lens's k1 from the white screen's sides, straight
  // lines in the world (plumb-line calibration, estimate_radial_distortion, with the FOV
  // model's focal length and centre), and undo it as a camera file's lens is undone when
  // |k1| >= plumb_min_k1 and it straightens the sides (their RMS distance from straight lines
  // below the image's as seen). Otherwise pixels are used as they are.
  bool estimate_lens{true};
  double plumb_min_k1{0.02};
  // Dwell and blink clicks from the cursor (laser_clicks.hpp), on the frames' capture stamps.
  LaserClickConfig clicks{};
};

struct ScreenCalibration {
  std::array<cv::Point2d, 4> corners_px{};  // TL, TR, BR, BL in the camera image, as seen
  // The same corners in undistorted camera pixels (the camera file's lens undone: K x the
  // ideal normalised ray); equal to corners_px without a lens model. The homography maps these
  // to (0, 0), (W, 0), (W, H), (0, H), and they are what the screen sample publishes.
  std::array<cv::Point2d, 4> undistorted_corners_px{};
  cv::Matx33d homography{};    // undistorted camera px -> screen px
  bool lens_corrected{false};  // a lens model with distortion was undone
  bool lens_estimated{false};  // ... estimated from the screen's sides (no camera file)
  double plumb_k1{0};          // the k1 the sides gave (estimate_lens; 0 when not estimated)
  double plumb_rms_px{0};      // the sides' RMS distance from lines with it (as seen: below)
  double plumb_rms_straight_px{0};
  double white_dn{0};  // mean level of the white screen (camera DN)
  double noise_dn{0};  // its temporal noise sigma (DN)
  // The calibration's threshold: used from then on without follow_background; with it, each
  // frame's own is LaserResult::spot_threshold.
  int spot_threshold{0};
  // False when the white screen is so bright (ambient light) that a saturating spot cannot
  // stand out from it: no cursor is given then, rather than a guess. With follow_background
  // this is the calibration's verdict; each frame's is LaserResult::washed_out.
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
  int spot_threshold{0};                 // the threshold this frame was searched with (DN)
  double background_dn{0};               // the screen's background level followed (DN)
  bool washed_out{false};                // the spot cannot be told from the screen: no cursor
  bool from_roi{false};                  // the spot was found in the ROI window
  std::optional<ClickEdge> click;        // a dwell or blink click's press, or its release
  Overlay overlay;
  bool calibration_frame() const { return state == TrackingState::Initialising || screen; }
};

class LaserProcessor {
 public:
  // Throws std::invalid_argument for a non-positive screen size or calibration frame count, or
  // click settings out of their ranges (check_click_config).
  explicit LaserProcessor(LaserProcessing config = {});

  // Bad images (empty, not 8-bit grey) give a lost (or still initialising) result.
  LaserResult process(const Frame& frame);

  bool calibrated() const noexcept { return screen_.has_value(); }
  const std::optional<ScreenCalibration>& screen() const noexcept { return screen_; }
  const LaserProcessing& config() const noexcept { return config_; }

 private:
  void accumulate(const Frame& frame, LaserResult& out);
  [[nodiscard]] bool differs_from_first_calibration_frame(const cv::Mat& image);
  void finish_calibration(const Frame& frame, LaserResult& out);
  void track(const Frame& frame, LaserResult& out);
  void prepare_background(const cv::Mat& inside);  // the screen mask, eroded
  // The threshold for this frame from the followed background level (or the calibration's).
  void follow_background(const cv::Mat& image, LaserResult& out);
  // The brightest valid spot among the targets found in `area`, nullptr if none.
  const detect::Target* best_spot(const cv::Mat& image, const cv::Rect& area, LaserResult& out);
  // ROI: a spot's pixels above `threshold` outside `window` in this frame's band of rows.
  bool bright_outside(const cv::Mat& image, const cv::Rect& window, int threshold);
  // The predicted spot and the window's half-size (needs track_).
  cv::Point2d predicted(double dt_s, int* half) const;
  bool spot_in_window(const cv::Mat& image, double dt_s, cv::Rect& window, LaserResult& out);
  void update_track(const LaserResult& out, double dt_s);
  void set_cursor(const cv::Mat& image, const detect::Target& spot, LaserResult& out);
  // The lens model for frames of this size (DeviceError: a camera file for another size).
  void take_lens(const cv::Mat& image);
  // The screen's outline as seen: each side sampled along the undistorted straight side and
  // put through the lens (a curved side is a polyline), or the four corners without a lens.
  std::vector<cv::Point> seen_outline(const ScreenCalibration& s) const;

  LaserProcessing config_;
  std::optional<camera::CameraModel> lens_;  // with distortion only
  std::optional<PlumbLine> plumb_;           // the sides' estimate (no camera file)
  std::optional<LaserClicks> clicks_;
  detect::BlobDetector detector_;
  static constexpr int kBackgroundColumnStep = 4;
  struct RowSpan {
    int row, begin, end;  // columns [begin, end) of the row are inside the screen
  };
  static std::vector<RowSpan> row_spans(const cv::Mat& mask, int step);
  std::vector<RowSpan> background_rows_;
  std::vector<RowSpan> screen_rows_;  // every second row's span inside the screen polygon
  bool saturated_only_{false};        // this frame's spots must reach max_spot_threshold
  int check_phase_{0};                // the band of them bright_outside checks next
  int background_row_step_{1};
  int background_phase_{0};
  double background_z_{0};  // normal deviate of background_quantile
  std::optional<double> background_;
  cv::Rect screen_box_;  // the full search area: the screen's bounding box in the image
  struct SpotTrack {
    cv::Point2d position, velocity;  // camera px, px/s
    double radius_px{0};
  };
  std::optional<SpotTrack> track_;
  double dt_s_{0};  // this frame's interval (for the hand-over's predicted position)
  detect::Detections last_detections_;  // best_spot's targets
  double spot_area_px_{0};              // the last cursor's spot
  Nanos last_capture_ns_{0};
  cv::Mat accumulated_;     // CV_32F sum of the calibration frames
  cv::Mat accumulated_sq_;  // ... and of their squares
  int accumulated_frames_{0};
  cv::Mat calibration_first_;  // the first frame of this calibration attempt
  cv::Mat calibration_diff_;   // work buffer of the change test
  std::optional<ScreenCalibration> screen_;
  std::vector<cv::Point> screen_polygon_;
};

}  // namespace vg::device
