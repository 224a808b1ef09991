#pragma once
// The measurement protocol (docs/design.md 7, thesis 6.4-6.5) for the laser pointer, on the
// synthetic camera: a projected screen (thesis: camera and projector ~2 m from the screen, the
// optical axes 15 degrees apart), rendered by vg::synth, processed by the tracker's own
// device::LaserProcessor (screen calibration from the first white frames, then the cursor) and
// compared with the renderer's ground truth.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "vg/device/laser_processor.hpp"
#include "vg/protocol/stats.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

struct LaserSetup {
  int width{640};
  int height{480};
  double hfov_deg{37.0};
  double read_noise_dn{2.0};
  double ambient_dn{6.0};     // light on the whole scene, screen included (synth default)
  double distance_m{2.0};     // camera to screen centre
  double off_axis_deg{15.0};  // angle between the camera's axis and the screen's normal
  double screen_width_m{1.0}, screen_height_m{0.75};
  double screen_level_dn{170.0};         // a white slide pixel in the camera (DN)
  double content_contrast{0.3};          // the slide's checkerboard; 0: plain white
  std::vector<synth::Spot> distractors;  // extra lights (camera pixels)
  // The camera's lens: OpenCV's k1 k2 p1 p2 [k3] (empty: an ideal pinhole). The screen is
  // rendered through it (a flat screen's edges curve, docs/synth.md).
  std::vector<double> distortion;
  // The processor is given the camera's true model, as a camera file gives it (vg-tracker
  // --camera): the lens is undone before the homography. Off: the processor knows no lens.
  bool camera_file{false};
  std::uint64_t seed{1};
  device::LaserProcessing processing{};

  std::string label() const;  // e.g. "15° off-axis, ambient 6 DN"
};

// The scene: calibration (white) frames first, then frame k shows the laser at laser(k)
// (nullopt: laser off). `frames` counts the calibration frames too.
synth::Scene laser_scene(const LaserSetup& setup,
                         std::function<std::optional<cv::Point2d>(std::int64_t)> laser,
                         std::int64_t frames);

// One processed frame, for the raw CSV.
struct LaserRecord {
  std::string measure;
  std::string setup;
  std::int64_t frame{0};
  bool laser_on{false};
  cv::Point2d true_px;  // screen px (when the laser is on)
  bool cursor{false};
  cv::Point2d cursor_px;
};
using LaserRecords = std::vector<LaserRecord>;

struct ScreenCalibrationError {
  bool found{false};
  double worst_px{kNaN};  // largest corner distance, camera px
  double rms_px{kNaN};
  bool lens_estimated{false};  // k1 taken from the screen's sides (no camera file)
  double plumb_k1{0};          // the k1 the sides gave
};

struct LaserAccuracy {
  ScreenCalibrationError screen;
  ErrorStats x, y;  // screen px
  ErrorStats dist;  // Euclidean, screen px
  int frames{0};
  int missed{0};  // laser on the screen, no cursor
};

// 5 x 5 laser positions uniformly over the screen (cell centres of a 5 x 5 split),
// `frames_per_point` frames each.
LaserAccuracy measure_laser_accuracy(const LaserSetup& setup, int frames_per_point = 2,
                                     LaserRecords* records = nullptr);

struct LaserJitter {
  Spread x, y;  // screen px
  int frames{0};
  int missed{0};
};
// A static laser spot (at 0.3 W, 0.6 H: off the screen's centre lines) over `frames` frames.
LaserJitter measure_laser_jitter(const LaserSetup& setup, int frames = 200,
                                 LaserRecords* records = nullptr);

struct LaserRate {
  double cpu_us_per_frame{0};
  double frames_per_s{0};  // 1e6 / cpu_us_per_frame: one core, algorithm only
  int frames{0};
};
// CPU time of device::LaserProcessor::process on cursor frames (after calibration), frames
// rendered beforehand.
LaserRate measure_laser_rate(const LaserSetup& setup, int frames = 120, int repeats = 5);

struct OffAxisRow {
  double off_axis_deg{0};
  LaserAccuracy accuracy;  // 3 x 3 grid
};
// Off-axis angles 0, 10, ..., `max_deg`: screen calibration and a 3 x 3 accuracy grid each.
std::vector<OffAxisRow> measure_off_axis(const LaserSetup& setup, double max_deg = 70,
                                         double step_deg = 10);

struct SusceptibilityRow {
  std::string condition;
  LaserAccuracy accuracy;  // 5 x 5 grid, one frame per point
  int laser_off_frames{0};
  int false_cursors{0};  // cursors while the laser is off
};
// Ambient light (dark room, indoor, brighter, sunlit) and distractor lights (lamps outside and
// reflections on the screen) against the same grid, and frames with the laser off.
std::vector<SusceptibilityRow> measure_laser_susceptibility(const LaserSetup& setup);

// The lens (docs/device.md, "The lens"): the same screen seen through an ideal lens, through
// `distortion` with no lens model (estimate_lens off), self-calibrated from the screen's sides
// (plumb line, no camera file) and with the camera file; a plain white
// slide (the geometry alone, not the checkerboard's spot-centre error), a 9 x 9 grid of cell
// centres (out to 5.6 % of the screen from its sides), one frame per point.
struct LensRow {
  std::string lens;  // "ideal", "k1 = -0.2, no lens model", ...
  LaserAccuracy accuracy;
};
std::vector<LensRow> measure_laser_lens(const LaserSetup& setup,
                                        const std::vector<double>& distortion);

// The room's light or the slide changing after the screen calibration (a real presentation:
// lights switched on or off, a dark slide followed by a white one).
struct RoomChange {
  std::string name;
  double ambient_before_dn{6.0}, ambient_after_dn{6.0};
  double level_before_dn{170.0}, level_after_dn{170.0};  // the slide's white (a dark slide: dim)
  double contrast_before{0.3}, contrast_after{0.3};      // 0: plain white
  bool usable_after{true};  // false: the spot cannot be told from the screen any more
  // After the change the slide shows a white icon: a disc of this diameter (camera px) at the
  // projector's white (170 DN before the room light) centred on grid point (0.3 W, 0.3 H),
  // where the 7th laser position of the grid falls. 0: none.
  double icon_after_px{0};
};
std::vector<RoomChange> default_room_changes();

struct RoomChangeRow {
  RoomChange change;
  bool screen_found{false};
  LaserAccuracy before;      // 10 grid points between the calibration and the change
  int laser_off_frames{0};   // right after the change, laser off
  int false_cursors{0};      // cursors in those frames
  LaserAccuracy after;       // then the 5 x 5 grid, 1 frame per point
  int washed_out_frames{0};  // frames after the change the processor called washed out
  int threshold_before{0}, threshold_after{0};  // the spot threshold used (last frame of each)
};
// Calibration (white, the light before), 10 grid points, the change, 30 frames with the laser
// off, then the 5 x 5 grid.
RoomChangeRow measure_room_change(const LaserSetup& setup, const RoomChange& change);
std::vector<RoomChangeRow> measure_room_changes(const LaserSetup& setup);

}  // namespace vg::protocol
