#pragma once
// What vg-tracker was asked to do: the command line of docs/design.md 6, or a YAML config file
// that mirrors it with one section per device (several devices in one process).
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vg/core/clock.hpp"
#include "vg/filter/pose_filter_factory.hpp"

namespace vg::app {

enum class Mode { Mouse4d, Mouse6d, Laser };
std::string to_string(Mode mode);
inline constexpr filter::PoseFilterKind kDefaultFilter = filter::PoseFilterKind::OneEuro;
std::optional<Mode> parse_mode(const std::string& text);

// One tracked device: its own camera and graph.
struct DeviceOptions {
  Mode mode{Mode::Mouse6d};
  bool mode_given{false};   // by --mode or the config key: a device without one is refused
  std::string source;       // empty: the built-in synthetic camera for the mode
  std::string camera_file;  // OpenCV / ROS camera YAML; empty: the FOV model
  double fov_deg{37.0};     // horizontal FOV when there is no camera file
  std::string device_file;  // LED geometry (6-DOF pattern or 4-DOF pair); empty: defaults
  int screen_width{1024};
  int screen_height{768};
  // The pose filter (mouse4d, mouse6d); unset: the One Euro filter (kDefaultFilter), the one
  // people want. Measurements that need the raw pose give none.
  std::optional<filter::PoseFilterKind> filter;
  std::string device_id;  // DDS key; empty: the mode name (+ index when several)
  int threshold{-1};      // detector threshold, -1: the mode's default
  // mouse4d, mouse6d: the threshold raised per whole-frame search to the histogram's median
  // + 8 robust sigmas when that is higher (Mouse4dProcessing / Mouse6dProcessing::
  // adaptive_threshold), for a background lifted by gain or exposure.
  bool adaptive_threshold{false};
  // mouse4d, mouse6d: the detector's cap (DetectParams::max_targets; the largest kept), and the
  // 4-DOF pair search's spot limit with it; unset: the default (64).
  std::optional<int> max_blobs;
  bool autocal{false};  // mouse6d: the thesis's focal auto-calibration (no camera file)
  // mouse6d: self-calibrate the lens from the LED pattern's views and write this camera file
  // (SelfCalibrationNode); empty: off.
  std::string self_calibrate;
  bool roi{false};  // mouse6d and laser: ROI tracking (device::Mouse6dProcessing::roi, LaserRoi)
  // mouse6d: also publish what the camera saw (vg/observation6), under this camera id.
  bool publish_observations{false};
  std::string camera_id;  // empty: "cam0"
  // The clock of the capture stamps it publishes and records (docs/fusion.md, "Time base");
  // inside the process every time stays on CLOCK_MONOTONIC.
  StampClock clock{StampClock::Monotonic};
  // laser: dwell and blink clicks (device::LaserClickConfig; unset: its defaults).
  std::optional<double> dwell_s, dwell_radius_px, blink_s, blink_min_s, blink_radius_px;
  std::string record_video;  // folder for the raw frames (replay with --source DIR/%06d.png)
  // The frame rate: V4L2's (default 60); the rate a video or a plain image sequence is stamped
  // at (default the video's own, 30 for images; io/frame_stamps.hpp). Refused with a synthetic
  // source (its fps= parameter) and a recording (its frames carry their stamps).
  std::optional<double> fps;
  // V4L2 only.
  int width{640}, height{480};
  std::string pixel_format;  // grey | yuyv | mjpeg; empty: first the camera offers
  std::optional<int> exposure, gain;
  bool auto_controls{false};  // leave the camera's auto exposure / gain / white balance on
  // No frame for this long: the camera is reported stalled and its stream restarted.
  // 0: max(1 s, 10 frame periods) of the rate the camera gives.
  double stall_timeout_s{0};
};

struct TrackerOptions {
  std::vector<DeviceOptions> devices;
  std::string record;  // JSONL record of every published sample
  bool dds{true};
  int domain{-1};        // -1: VG_DOMAIN / VG_TEST_DOMAIN / 0
  double duration_s{0};  // 0: until the source ends or a signal
  double status_interval_s{1.0};
  bool quiet{false};  // no status line
  bool preview{false};
  std::string preview_dump;  // PNG of what the preview shows (last frame), no window
  bool overwrite{false};     // replace existing outputs (never an input of the run)
  std::string config_file;   // the --config file read, if any
  bool list_devices{false};
};

// A usage error: bad flag value, unknown mode, bad config key. One line, names the problem.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses argv (and the --config file it names). Returns nullopt when --help was printed
// (exit 0). Throws UsageError.
std::optional<TrackerOptions> parse_command_line(int argc, char** argv);

// Loads a config file into `options` (device sections replace the devices). Throws UsageError.
void load_config_file(const std::string& path, TrackerOptions& options);

std::string help_footer();

}  // namespace vg::app
