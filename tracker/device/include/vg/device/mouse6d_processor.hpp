#pragma once
// The 6-DOF mouse (thesis chapter 5), frame by frame: detect the LEDs (vg::detect), re-centre
// them (windowed centroid), identify L1..L5 and Lt (vg::identify, on undistorted points), the
// planar pose (vg::pose6: calibrated, or the thesis's auto-calibration with --autocal), the
// pose filter, and the debounced trigger edges. The tracker publishes what this returns and
// the measurement protocol measures it.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vg/core/frame.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/detect/fragments.hpp"
#include "vg/detect/spot_fit.hpp"
#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/camera_source.hpp"
#include "vg/device/overlay.hpp"
#include "vg/device/tracking_state.hpp"
#include "vg/filter/pose_filter.hpp"
#include "vg/filter/pose_filter_factory.hpp"
#include "vg/identify/identifier.hpp"
#include "vg/identify/trigger_debouncer.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"

namespace vg::device {

// How each blob's centre is refined after detection: the detector's own centre, the windowed
// centroid (detect::windowed_centroid, the default), or a least-squares spot fit
// (detect::fit_spot: more precise and unbiased at the image border, ~20-40 us per spot; falls
// back to the windowed centroid when the fit fails).
enum class CentreRefinement { Detector, Windowed, SpotFit };

// ROI tracking (thesis 3.3). After a frame with a pose, the next one is searched only in a
// window around each LED's predicted position: its last centre plus its velocity times the
// frame interval; an LED not seen last frame (the trigger LED while the button is up) is
// predicted by projecting it through the last pose. Half-size = |v| dt + the spot's radius +
// margin. Whenever the windows fail (a corner or identification LED not found or cut by its
// window, two windows on one spot, identification or calibrated pose refused) the same frame
// is searched whole, so ROI tracking never loses a frame that the full search would keep.
struct RoiTracking {
  bool enabled{false};
  double margin_px{4.0};
  double max_speed_px_s{3000.0};      // predicted velocities are clamped to this
  double frame_period_s{1.0 / 60.0};  // the interval when frames carry no capture stamps
};

struct Mouse6dProcessing {
  detect::DetectParams detect{};  // see default_mouse6d_processing
  // Fragments of a spot (its halo broken up at the threshold, a hot pixel in it) are dropped
  // from the whole-frame search before identification (detect::remove_fragments).
  detect::FragmentRules fragments{};
  // Per-frame threshold of the whole-frame search: histogram median + k robust sigmas, never
  // below detect.threshold (a camera's high gain or long exposure lifts the background and
  // its noise over a fixed threshold), as Mouse4dProcessing's. Off: the fixed threshold.
  bool adaptive_threshold{false};
  double adaptive_k{8.0};
  CentreRefinement centre{CentreRefinement::Windowed};
  // The windowed centroid: Newton's steps, stopped once the error they leave is bounded below
  // 2e-4 px (detect::WindowedCentroidParams::newton_stop_px): one step from the detector's
  // centroid for ~95% of the LEDs, where the plain gain steps took two; the ring's background
  // from every other row (ring_row_step).
  detect::WindowedCentroidParams centroid{.newton_stop_px = 2e-4, .ring_row_step = 2};
  detect::SpotFitParams spot_fit{};
  identify::Pattern pattern{identify::default_pattern()};  // or identify::load_pattern(file)
  identify::IdentifyRules identify{};
  // Identification's focal range for its rigidity test, as factors of the camera's focal.
  double min_focal_factor{0.5}, max_focal_factor{2.0};
  // The thesis's focal auto-calibration (no camera file): 'initialising' until estimated.
  bool autocal{false};
  std::optional<pose6::AutocalPoseOptions> autocal_options;  // nullopt: options_for_image
  pose6::CalibratedPoseOptions calibrated{};
  bool trigger_in_pose{true};  // Lt (on the pattern plane) adds a point to the pose
  int trigger_confirm_frames{2};
  filter::PoseFilterKind filter{filter::PoseFilterKind::None};
  double axes_length_m{0.03};  // the preview's pose axes
  RoiTracking roi{};
  // Fill Mouse6dResult::observed (what the camera saw, for vg/observation6). Calibrated
  // cameras only: with autocal the normalised points of a guessed focal mean nothing.
  bool observations{false};
};

// One identified LED as this camera saw it: the undistorted normalised image point and its
// standard deviation in the same units.
struct ObservedPoint {
  int led{0};               // index in the pattern
  Eigen::Vector3d model_m;  // its position in the device frame (z = 0: a planar pattern)
  Eigen::Vector2d ideal;    // ideal normalised (x/z, y/z), the lens undone
  double sigma{0};          // of each coordinate of `ideal`
};

// The centre's standard deviation in pixels when the refinement gives none (the windowed
// centroid, the detector's weighted centre): the worst RMS of the centroid accuracy tests of
// docs/detect.md (0.047 px, 3 px spots) rounded up. The spot fit gives its own standard error,
// not below kMinCentreSigmaPx.
inline constexpr double kCentroidSigmaPx = 0.05;
inline constexpr double kMinCentreSigmaPx = 0.005;

// The tracker's defaults: default_led_detect_params() (threshold 25 DN, min area 2, max area
// 5000, 64 targets at most, weighted centres), windowed centroid, no ROI tracking.
Mouse6dProcessing default_mouse6d_processing();

struct Mouse6dResult {
  std::int64_t frame{0};
  Nanos capture_ns{0};
  TrackingState state{TrackingState::Lost};
  std::vector<detect::Target> blobs;  // image pixels (re-centred), as identified
  identify::Identification identification;
  std::optional<pose6::Pose6> raw_pose;          // the solver's pose, before the filter
  std::optional<pose6::Pose6> pose;              // what to publish: filtered, only when tracking
  std::string failure;                           // why there is no pose
  int leds{0};                                   // LEDs identified (blobs seen when not identified)
  std::optional<identify::TriggerEdge> trigger;  // a debounced press/release edge
  Overlay overlay;
  bool from_roi{false};  // the blobs came from the ROI windows (not the whole frame)
  // A whole-frame search: the blobs that passed the detector's filters, and how many of them
  // its max_targets cap left out (the largest, then brightest, were kept).
  std::size_t blobs_found{0};
  std::size_t blobs_dropped{0};
  // Mouse6dProcessing::observations: the identified LEDs (corners, identification, a lit
  // trigger) but one the calibrated pose leaves out (cut by the image's edge), empty when not
  // identified.
  std::vector<ObservedPoint> observed;
  bool tracking() const { return state == TrackingState::Tracking; }
};

class Mouse6dProcessor {
 public:
  // Throws std::invalid_argument for a filter kind it does not know or bad trigger or
  // identification rules.
  Mouse6dProcessor(CameraSource camera, Mouse6dProcessing config);

  // Bad images (empty, not 8-bit grey) give a lost result, never an exception; a frame whose
  // size a calibrated camera was not made for throws DeviceError.
  Mouse6dResult process(const Frame& frame);

  const Mouse6dProcessing& config() const { return config_; }
  // The camera model in use (after the first frame).
  const std::optional<camera::CameraModel>& camera() const { return camera_; }
  // The auto-calibration's solver (nullptr unless autocal, or before the first frame).
  const pose6::AutocalPoseSolver* autocal() const { return autocal_.get(); }
  pose6::AutocalPoseSolver* autocal() { return autocal_.get(); }

 private:
  void ensure_camera(int width, int height);
  // Blobs for identification (image px) from the whole frame; find_blobs_roi searches the
  // windows around the tracked LEDs instead.
  std::vector<detect::Target> find_blobs(const cv::Mat& image, Mouse6dResult& out);
  // The centre refined in place; returns the windowed centroid's background (-1: none), which
  // is also the hint for the same spot next frame (a hint changes the cost, never the centre).
  // `sigma_px` gets the centre's standard deviation (kCentroidSigmaPx unless the spot fit
  // gives one).
  int refine_centre(const cv::Mat& image, detect::Target& b, int background_hint,
                    double& sigma_px) const;
  // ROI tracking: the blobs of the tracked LEDs from their windows; false when a window fails.
  bool find_blobs_roi(const cv::Mat& image, double dt_s, std::vector<detect::Target>& blobs);
  void update_tracks(const Mouse6dResult& out, double dt_s);
  // Identification, pose, filter and overlay of one frame's blobs.
  void analyse(const Frame& frame, Mouse6dResult& out);
  // ROI tracking: asks the memory for the rows the windows and their centroids will read, all
  // at once at the start of the frame, so the misses overlap instead of coming one by one.
  void prefetch_windows(const cv::Mat& image, double dt_s) const;
  // The calibrated pose: on the ROI windows' blobs with the labelling held, Levenberg-Marquardt
  // from the predicted pose (pose6::CalibratedPoseSolver::track), else from the planar
  // initialisation.
  pose6::Expected<pose6::Pose6> solve_calibrated(const Frame& frame, const Mouse6dResult& out,
                                                 const pose6::Correspondences& c);
  identify::Identification identify_blobs(const std::vector<detect::Target>& blobs);
  // Per LED, the blob nearest its predicted position (within its window), -1 if none: the
  // labelling the identification tries first (identify::Identifier::identify).
  void expect_from_tracks(const std::vector<detect::Target>& blobs, double dt_s);
  // Also the undistorted points of the same LEDs, in the same order, into ideal_points_.
  pose6::Correspondences correspondences(const identify::Identification& id,
                                         const std::vector<detect::Target>& blobs,
                                         Overlay& overlay);
  void solve(const Frame& frame, Mouse6dResult& out);
  // Mouse6dResult::observed from the identified blobs (undistorted, sigma in normalised units).
  void observe(Mouse6dResult& out) const;
  std::array<cv::Point2d, 4> project_axes(const pose6::Pose6& pose) const;

  Mouse6dProcessing config_;
  CameraSource camera_source_;
  detect::BlobDetector detector_;
  identify::TriggerDebouncer trigger_;
  std::unique_ptr<filter::PoseFilter> filter_;
  std::optional<camera::CameraModel> camera_;
  std::unique_ptr<identify::Identifier> identifier_;
  std::unique_ptr<pose6::CalibratedPoseSolver> solver_;
  std::unique_ptr<pose6::AutocalPoseSolver> autocal_;
  std::vector<Eigen::Vector2d> px_scratch_, ideal_scratch_;  // reused per frame (per blob)
  std::vector<Eigen::Vector2d> ideal_points_;                // per correspondence
  // Per pattern LED: identified but left out of this frame's calibrated pose (its blob cut by
  // the image's edge), and so out of its observation too.
  std::vector<bool> left_out_;
  std::vector<detect::Target> undistorted_scratch_;
  std::vector<int> blob_background_;   // per blob of this frame: refine_centre's background
  std::vector<double> blob_sigma_px_;  // per blob of this frame: refine_centre's sigma
  struct LedTrack {
    cv::Point2d position;  // last centre (or the last pose's projection when not seen)
    cv::Point2d velocity;  // px/s
    double radius_px{0};
    bool seen{false};
    int background{-1};  // its windowed centroid's background last frame (-1: unknown)
  };
  std::vector<LedTrack> tracks_;  // per pattern LED; empty: no track (whole frame, full search)
  std::vector<int> expected_;     // per pattern LED: the blob expected to be it, -1 unknown
  Nanos last_capture_ns_{0};
  struct PastPose {
    Eigen::Matrix3d rotation;
    Eigen::Vector3d position_m;
    std::int64_t frame{0};
  };
  std::optional<PastPose> last_pose_, before_last_pose_;  // the raw poses of the last frames
  bool roi_blobs_{false};                                 // analyse() is on the ROI windows' blobs
};

}  // namespace vg::device
