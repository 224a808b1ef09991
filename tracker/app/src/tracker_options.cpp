#include "tracker_options.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "vg/cli/cli11.hpp"
#include "vg/core/yaml_document.hpp"
#include "vg/record/validate.hpp"

namespace vg::app {
namespace {

std::pair<int, int> parse_size(const std::string& text, const std::string& what) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  // Beyond 65536 px a side the published coordinates leave what the record accepts.
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w <= 0 || h <= 0 || w > 65536 ||
      h > 65536 || !in.eof())
    throw UsageError(what + " must be WIDTHxHEIGHT (e.g. 1024x768, at most 65536 a side), got '" +
                     text + "'");
  return {w, h};
}

filter::PoseFilterKind parse_filter(const std::string& text) {
  try {
    return filter::parse_pose_filter_kind(text);
  } catch (const std::invalid_argument&) {
    throw UsageError("unknown filter '" + text + "' (none, oneeuro)");
  }
}

StampClock parse_clock_or_throw(const std::string& text) {
  auto c = parse_stamp_clock(text);
  if (!c) throw UsageError("unknown clock '" + text + "' (monotonic, realtime)");
  return *c;
}

Mode parse_mode_or_throw(const std::string& text) {
  auto m = parse_mode(text);
  if (!m) throw UsageError("unknown mode '" + text + "' (mouse4d, mouse6d, laser)");
  return *m;
}

const std::set<std::string> kDeviceKeys = {"mode",         "source",         "camera",
                                           "fov",          "device",         "screen",
                                           "filter",       "device_id",      "threshold",
                                           "record_video", "width",          "height",
                                           "fps",          "pixel_format",   "exposure",
                                           "gain",         "auto_controls",  "autocal",
                                           "roi",          "stall_timeout",  "publish_observations",
                                           "camera_id",    "self_calibrate", "adaptive_threshold",
                                           "max_blobs",    "clock"};
const std::set<std::string> kClickKeys = {"dwell", "dwell_radius", "blink", "blink_min",
                                          "blink_radius"};  // laser
const std::set<std::string> kGlobalKeys = {"domain",          "dds",    "record",  "duration",
                                           "status_interval", "quiet",  "preview", "preview_dump",
                                           "overwrite",       "devices"};

std::string line_of(const YAML::Node& node) {
  return " (line " + std::to_string(node.Mark().line + 1) + ")";
}

template <class T>
T as(const YAML::Node& node, const std::string& key, const std::string& where) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw UsageError(where + ": '" + key + "' has a wrong type" + line_of(node));
  }
}

// A number of the file that must satisfy `ok`; `range` says what it must be.
template <class T, class Ok>
T checked(const YAML::Node& node, const std::string& key, const std::string& where, Ok ok,
          const char* range) {
  const T v = as<T>(node, key, where);
  if (!ok(v))
    throw UsageError(where + ": '" + key + "' must be " + range + ", got " + node.Scalar() +
                     line_of(node));
  return v;
}

// The name of a map entry; each name at most once in a map (YAML allows repeats, and a
// repeated key would silently win or lose).
std::string key_of(const YAML::Node& key, const std::string& where, std::set<std::string>& seen) {
  if (!key.IsScalar()) throw UsageError(where + ": a key must be a plain name" + line_of(key));
  std::string name = key.Scalar();
  if (!seen.insert(name).second)
    throw UsageError(where + ": key '" + name + "' is given twice" + line_of(key));
  return name;
}

// Runs `parse` on a value, naming the file, key and line when it throws UsageError.
template <class Parse>
auto parsed(const YAML::Node& node, const std::string& key, const std::string& where, Parse parse) {
  const auto text = as<std::string>(node, key, where);
  try {
    return parse(text);
  } catch (const UsageError& e) {
    throw UsageError(where + ": '" + key + "': " + e.what() + line_of(node));
  }
}

bool valid_fov(double v) { return v > 0 && v < 180; }
bool valid_threshold(int v) { return v >= 0 && v <= 255; }
// The detector's cap: at least the 16 LEDs a pattern may have; at most 1024 (the 4-DOF pair
// search's cost grows with its square).
constexpr int kMinBlobs = 16, kMaxBlobs = 1024;
bool valid_max_blobs(int v) { return v >= kMinBlobs && v <= kMaxBlobs; }
bool valid_frame_side(int v) { return v > 0 && v <= 16384; }
bool valid_fps(double v) { return v > 0 && v <= 1000; }
bool valid_domain(int v) { return v >= 0 && v <= 232; }
bool valid_duration(double v) { return std::isfinite(v) && v >= 0 && v <= 1e8; }
// Status lines at most 20 a second: a person reads them, and each is a DDS sample and a record
// line; 1e-9 printed 30,000 lines in half a second. --quiet turns them off.
constexpr double kMinStatusIntervalS = 0.05;
bool valid_interval(double v) { return std::isfinite(v) && v >= kMinStatusIntervalS && v <= 1e6; }
bool valid_stall_timeout(double v) { return v == 0 || (v >= 0.01 && v <= 3600); }

void load_device(const YAML::Node& node, DeviceOptions& d, const std::string& where,
                 bool allow_globals) {
  if (!node.IsMap()) throw UsageError(where + ": a device section must be a map" + line_of(node));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const auto key = key_of(kv.first, where, seen);
    const YAML::Node& v = kv.second;
    if (!kDeviceKeys.count(key) && !kClickKeys.count(key)) {
      if (allow_globals && kGlobalKeys.count(key)) continue;
      throw UsageError(where + ": unknown key '" + key + "'" + line_of(kv.first));
    }
    if (key == "mode") {
      d.mode = parsed(v, key, where, parse_mode_or_throw);
      d.mode_given = true;
    } else if (key == "source")
      d.source = as<std::string>(v, key, where);
    else if (key == "camera")
      d.camera_file = as<std::string>(v, key, where);
    else if (key == "fov")
      d.fov_deg = checked<double>(v, key, where, valid_fov, "in (0, 180) degrees");
    else if (key == "device")
      d.device_file = as<std::string>(v, key, where);
    else if (key == "screen") {
      auto [w, h] =
          parsed(v, key, where, [](const std::string& t) { return parse_size(t, "screen"); });
      d.screen_width = w;
      d.screen_height = h;
    } else if (key == "filter")
      d.filter = parsed(v, key, where, parse_filter);
    else if (key == "device_id")
      d.device_id = as<std::string>(v, key, where);
    else if (key == "threshold")
      d.threshold = checked<int>(v, key, where, valid_threshold, "0..255");
    else if (key == "adaptive_threshold")
      d.adaptive_threshold = as<bool>(v, key, where);
    else if (key == "max_blobs")
      d.max_blobs = checked<int>(v, key, where, valid_max_blobs, "16..1024");
    else if (key == "record_video")
      d.record_video = as<std::string>(v, key, where);
    else if (key == "width")
      d.width = checked<int>(v, key, where, valid_frame_side, "1..16384");
    else if (key == "height")
      d.height = checked<int>(v, key, where, valid_frame_side, "1..16384");
    else if (key == "fps")
      d.fps = checked<double>(v, key, where, valid_fps, "in (0, 1000]");
    else if (key == "pixel_format")
      d.pixel_format = as<std::string>(v, key, where);
    else if (key == "exposure")
      d.exposure = checked<int>(
          v, key, where, [](int x) { return x > 0; }, "positive");
    else if (key == "gain")
      d.gain = checked<int>(
          v, key, where, [](int x) { return x >= 0; }, "0 or more");
    else if (key == "auto_controls")
      d.auto_controls = as<bool>(v, key, where);
    else if (key == "autocal")
      d.autocal = as<bool>(v, key, where);
    else if (key == "roi")
      d.roi = as<bool>(v, key, where);
    else if (key == "publish_observations")
      d.publish_observations = as<bool>(v, key, where);
    else if (key == "camera_id")
      d.camera_id = as<std::string>(v, key, where);
    else if (key == "clock")
      d.clock = parsed(v, key, where, parse_clock_or_throw);
    else if (key == "self_calibrate")
      d.self_calibrate = as<std::string>(v, key, where);
    else if (key == "stall_timeout")
      d.stall_timeout_s = checked<double>(v, key, where, valid_stall_timeout,
                                          "0 (from the frame rate) or 0.01 to 3600 seconds");
    else  // the laser's clicks: ranges checked with the flags' (validate)
      (key == "dwell"          ? d.dwell_s
       : key == "dwell_radius" ? d.dwell_radius_px
       : key == "blink"        ? d.blink_s
       : key == "blink_min"    ? d.blink_min_s
                               : d.blink_radius_px) = as<double>(v, key, where);
  }
}

// The DDS key carries at most kMaxDeviceIdLength characters (string<64> in the IDL) and the
// record refuses control characters: such an id would publish and record nothing. The camera
// id of vg/observation6 is a key of the same kind.
void check_key_text(const std::string& id, const char* flag, const char* key, const char* what_id) {
  const std::string what = std::string(flag) + " (config key " + key + ") ";
  if (id.size() > record::kMaxDeviceIdLength)
    throw UsageError(what + "has " + std::to_string(id.size()) + " characters, at most " +
                     std::to_string(record::kMaxDeviceIdLength) + " are allowed (the DDS key)");
  for (std::size_t i = 0; i < id.size(); ++i) {
    const auto c = static_cast<unsigned char>(id[i]);
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", c);
      throw UsageError(what + "has the control character " + code + " at position " +
                       std::to_string(i + 1) + " (not allowed in a " + what_id + ")");
    }
  }
}

void check_device_id(const std::string& id) {
  check_key_text(id, "--device-id", "device_id", "device id");
}

// The laser's clicks: device::LaserClickConfig's ranges (laser_clicks.hpp), and its blink
// defaults (0.5 s, at least 0.1 s) where only one of the two is given.
void check_clicks(const DeviceOptions& d) {
  const auto in = [](double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  };
  const auto need = [&d](bool ok, std::string flag, double v, const char* range) {
    if (ok) return;
    std::string key = flag.substr(2);
    for (char& c : key) c = c == '-' ? '_' : c;
    std::ostringstream os;
    os << flag << " (config key " << key << ") must be " << range << ", got " << v << " (device '"
       << d.device_id << "')";
    throw UsageError(os.str());
  };
  if (d.dwell_s)
    need(*d.dwell_s == 0 || in(*d.dwell_s, 0.1, 60), "--dwell", *d.dwell_s,
         "0 (off) or 0.1..60 seconds");
  if (d.dwell_radius_px)
    need(in(*d.dwell_radius_px, 0.5, 1e4), "--dwell-radius", *d.dwell_radius_px,
         "0.5..10000 screen px");
  const double blink = d.blink_s.value_or(0.5), shortest = d.blink_min_s.value_or(0.1);
  need(blink == 0 || in(blink, 0, 10), "--blink", blink, "0 (off) or up to 10 seconds");
  need(in(shortest, 0, 10) && shortest > 0 && (blink == 0 || shortest < blink), "--blink-min",
       shortest, "above 0 and below --blink (default 0.5 s)");
  if (d.blink_radius_px)
    need(in(*d.blink_radius_px, 0.5, 1e4), "--blink-radius", *d.blink_radius_px,
         "0.5..10000 screen px");
}

// --publish-observations: mouse6d with a calibrated camera model (not --autocal), and
// --camera-id only with it.
template <class Unused>
void check_observations(const DeviceOptions& d, const Unused& unused) {
  if (d.publish_observations && d.mode != Mode::Mouse6d)
    throw unused("--publish-observations", "publish_observations", "mouse6d");
  if (!d.camera_id.empty() && !d.publish_observations)
    throw unused("--camera-id", "camera_id", "--publish-observations");
  if (d.publish_observations && d.autocal)
    throw UsageError(
        "--publish-observations (config key publish_observations) needs a known "
        "camera model (--camera or --fov), not --autocal (device '" +
        d.device_id + "')");
  check_key_text(d.camera_id, "--camera-id", "camera_id", "camera id");
}

// --self-calibrate: mouse6d without a lens given (no camera file, not --autocal) and without
// --publish-observations (their points need the lens the run is still estimating).
template <class Unused>
void check_self_calibration(const DeviceOptions& d, const Unused& unused) {
  if (d.self_calibrate.empty()) return;
  if (d.mode != Mode::Mouse6d) throw unused("--self-calibrate", "self_calibrate", "mouse6d");
  const auto refuse = [&](const std::string& other) {
    return UsageError(
        "--self-calibrate (config key self_calibrate) estimates the lens: it does not "
        "go with " +
        other + " (device '" + d.device_id + "')");
  };
  if (!d.camera_file.empty()) throw refuse("--camera " + d.camera_file);
  if (d.autocal) throw refuse("--autocal");
  if (d.publish_observations) throw refuse("--publish-observations");
}

// --adaptive-threshold and --max-blobs: the LED modes' detector (the laser follows its screen's
// background and keeps its own cap).
template <class Unused>
void check_detector(const DeviceOptions& d, const Unused& unused) {
  if (d.adaptive_threshold && d.mode == Mode::Laser)
    throw unused("--adaptive-threshold", "adaptive_threshold", "mouse4d and mouse6d");
  if (!d.max_blobs) return;
  if (d.mode == Mode::Laser) throw unused("--max-blobs", "max_blobs", "mouse4d and mouse6d");
  if (!valid_max_blobs(*d.max_blobs))
    throw UsageError("--max-blobs (config key max_blobs) must be 16..1024, got " +
                     std::to_string(*d.max_blobs) + " (device '" + d.device_id + "')");
}

void validate(const TrackerOptions& o) {
  if (o.devices.empty()) throw UsageError("no device to track (give --mode or a config file)");
  std::set<std::string> ids;
  for (const auto& d : o.devices) {
    if (!d.mode_given)
      throw UsageError("config file " + o.config_file +
                       ": no 'mode' (mouse4d, mouse6d or laser), and no --mode");
    if (!(d.fov_deg > 0 && d.fov_deg < 180))
      throw UsageError("--fov must be in (0, 180) degrees, got " + std::to_string(d.fov_deg));
    if (d.threshold != -1 && !valid_threshold(d.threshold))
      throw UsageError("--threshold must be 0..255, got " + std::to_string(d.threshold));
    if (!valid_frame_side(d.width) || !valid_frame_side(d.height))
      throw UsageError("--width and --height must be 1..16384, got " + std::to_string(d.width) +
                       "x" + std::to_string(d.height));
    if (d.fps && !valid_fps(*d.fps))
      throw UsageError("--fps must be in (0, 1000], got " + std::to_string(*d.fps));
    if ((d.exposure && *d.exposure <= 0) || (d.gain && *d.gain < 0))
      throw UsageError("--exposure must be positive and --gain 0 or more");
    if (!d.pixel_format.empty() && d.pixel_format != "grey" && d.pixel_format != "yuyv" &&
        d.pixel_format != "mjpeg")
      throw UsageError("unknown pixel format '" + d.pixel_format + "' (grey, yuyv, mjpeg)");
    if (!valid_stall_timeout(d.stall_timeout_s))
      throw UsageError("--stall-timeout must be 0 (from the frame rate) or 0.01 to 3600 seconds");
    // An option the device's mode does not use is refused, not ignored: it would do nothing.
    const auto unused = [&](const char* flag, const char* key, const char* for_modes) {
      return UsageError(std::string(flag) + " (config key " + key + ") does nothing in " +
                        to_string(d.mode) + " (device '" + d.device_id + "'): it is for " +
                        for_modes);
    };
    if (d.roi && d.mode == Mode::Mouse4d) throw unused("--roi", "roi", "mouse6d and laser");
    check_detector(d, unused);
    if (d.autocal && d.mode != Mode::Mouse6d) throw unused("--autocal", "autocal", "mouse6d");
    check_observations(d, unused);
    check_self_calibration(d, unused);
    if (d.filter && *d.filter != filter::PoseFilterKind::None && d.mode == Mode::Laser)
      throw unused("--filter", "filter", "mouse4d and mouse6d");
    if (!d.device_file.empty() && d.mode == Mode::Laser)
      throw unused("--device", "device", "mouse4d and mouse6d");
    check_device_id(d.device_id);
    if ((d.dwell_s || d.dwell_radius_px || d.blink_s || d.blink_min_s || d.blink_radius_px) &&
        d.mode != Mode::Laser)
      throw unused("--dwell/--blink", "dwell/blink", "laser");
    check_clicks(d);
    if (!ids.insert(d.device_id).second)
      throw UsageError("two devices share the device id '" + d.device_id + "'");
  }
  if (o.domain != -1 && !valid_domain(o.domain))
    throw UsageError("--domain must be 0..232, got " + std::to_string(o.domain));
  if (!valid_duration(o.duration_s))
    throw UsageError("--duration must be 0 (until the source ends) to 1e8 seconds");
  if (!valid_interval(o.status_interval_s))
    throw UsageError(
        "--status-interval must be 0.05 to 1e6 seconds (--quiet: no status line), got " +
        std::to_string(o.status_interval_s));
}

void assign_device_ids(TrackerOptions& o) {
  std::map<Mode, int> count;
  for (const auto& d : o.devices) ++count[d.mode];
  std::map<Mode, int> seen;
  for (auto& d : o.devices) {
    if (!d.device_id.empty()) continue;
    d.device_id = to_string(d.mode);
    if (count[d.mode] > 1) d.device_id += "-" + std::to_string(++seen[d.mode]);
  }
}

}  // namespace

std::string to_string(Mode mode) {
  switch (mode) {
    case Mode::Mouse4d:
      return "mouse4d";
    case Mode::Mouse6d:
      return "mouse6d";
    case Mode::Laser:
      return "laser";
  }
  return "?";
}

std::optional<Mode> parse_mode(const std::string& text) {
  if (text == "mouse4d") return Mode::Mouse4d;
  if (text == "mouse6d") return Mode::Mouse6d;
  if (text == "laser") return Mode::Laser;
  return std::nullopt;
}

namespace {

YAML::Node read_config_yaml(const std::string& path) {
  try {
    return load_one_yaml_file(path);
  } catch (const YAML::BadFile&) {
    throw UsageError("config file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw UsageError("config file " + path + ": not valid YAML (line " +
                     std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  } catch (const std::exception& e) {  // e.g. a directory: the stream fails as it reads
    throw UsageError("config file " + path + " cannot be read (" + e.what() + ")");
  }
}

// The top-level keys that are not a device's; an unknown key is refused.
void load_globals(const YAML::Node& root, const std::string& where, TrackerOptions& o) {
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const auto key = key_of(kv.first, where, seen);
    const YAML::Node& v = kv.second;
    if (key == "domain")
      o.domain = checked<int>(v, key, where, valid_domain, "0..232");
    else if (key == "dds")
      o.dds = as<bool>(v, key, where);
    else if (key == "record")
      o.record = as<std::string>(v, key, where);
    else if (key == "duration")
      o.duration_s = checked<double>(v, key, where, valid_duration, "0 to 1e8 seconds");
    else if (key == "status_interval")
      o.status_interval_s = checked<double>(v, key, where, valid_interval, "0.05 to 1e6 seconds");
    else if (key == "quiet")
      o.quiet = as<bool>(v, key, where);
    else if (key == "preview")
      o.preview = as<bool>(v, key, where);
    else if (key == "preview_dump")
      o.preview_dump = as<std::string>(v, key, where);
    else if (key == "overwrite")
      o.overwrite = as<bool>(v, key, where);
    else if (key != "devices" && !kDeviceKeys.count(key) && !kClickKeys.count(key))
      throw UsageError(where + ": unknown key '" + key + "'" + line_of(kv.first));
  }
}

// The 'devices' list: one section per device, explicit device ids distinct.
std::vector<DeviceOptions> load_device_list(const YAML::Node& list, const std::string& where) {
  if (!list.IsSequence() || list.size() == 0)
    throw UsageError(where + ": 'devices' must be a non-empty list of device sections");
  std::vector<DeviceOptions> devices;
  std::map<std::string, std::size_t> ids;  // explicit device ids -> their section
  for (std::size_t i = 0; i < list.size(); ++i) {
    DeviceOptions d;
    const std::string at = where + ": devices[" + std::to_string(i) + "]";
    load_device(list[i], d, at, false);
    if (!d.mode_given)
      throw UsageError(at + ": no 'mode' (mouse4d, mouse6d or laser)" + line_of(list[i]));
    if (!d.device_id.empty() && !ids.emplace(d.device_id, i).second)
      throw UsageError(at + ": device_id '" + d.device_id + "' is also devices[" +
                       std::to_string(ids[d.device_id]) + "]'s" + line_of(list[i]["device_id"]));
    devices.push_back(d);
  }
  return devices;
}

}  // namespace

void load_config_file(const std::string& path, TrackerOptions& o) {
  const YAML::Node root = read_config_yaml(path);
  const std::string where = "config file " + path;
  if (!root.IsMap()) throw UsageError(where + ": must be a YAML map");
  load_globals(root, where, o);
  bool top_level_device = false;
  for (const auto& key : kDeviceKeys) top_level_device = top_level_device || root[key];
  for (const auto& key : kClickKeys) top_level_device = top_level_device || root[key];
  if (root["devices"]) {
    if (top_level_device)
      throw UsageError(where + ": device keys at the top level and a 'devices' list: use one");
    o.devices = load_device_list(root["devices"], where);
  } else if (top_level_device) {
    DeviceOptions d;
    load_device(root, d, where, true);
    o.devices = {d};
  }
}

std::string help_footer() {
  return R"(Examples:
  vg-tracker --mode mouse6d                      built-in synthetic camera, publish on DDS
  vg-tracker --mode mouse6d --source v4l2:/dev/video0 --camera camera.yaml --preview
  vg-tracker --mode mouse4d --source 'shots/%05d.png' --fov 37 --record out.jsonl --no-dds
  vg-tracker --mode laser --source v4l2:/dev/video1 --screen 1280x1024
  vg-tracker --config config/demo.yaml           the demo: three devices, one graph each
  vg-tracker --list-devices

SRC = v4l2:/dev/videoN | path/to/video | 'dir/%05d.png' | synthetic:NAME[?KEY=VALUE&...]
  synthetic keys: frames=N fps=F loop=1 seed=S noise=0|1 read_noise=DN ambient=DN blur=K
                  rig=RIG.yaml camera=ID (one live camera of a rig, docs/synth.md)
A file or image-sequence source is processed frame by frame and the tracker exits at its end;
a live source (V4L2, paced synthetic) drops to the newest frame. DDS uses CYCLONEDDS_URI
(the project ships config/cyclonedds-loopback.xml).

Exit codes: 0 done (end of source, --duration, SIGINT/SIGTERM), 1 failed while running,
2 bad command line or config, 3 unusable input (camera file, device file, source),
4 output not writable (or --self-calibrate could not fit the lens), 5 DDS domain cannot be
created.)";
}

namespace {

// The device flags of the command line (--mode, --source, ...): what each was given, and how
// it sets a device's options. Applied to the one device (given by flags or a config file of
// one device) after the config file.
class DeviceFlags {
 public:
  void add_to(CLI::App& app) {
    add_device_flags(app);
    add_v4l2_flags(app);
  }
  const std::string& mode() const { return mode_; }
  bool any_given() const {
    for (const auto& [opt, apply] : flags_)
      if (opt->count() > 0) return true;
    return false;
  }
  void apply(DeviceOptions& x) const {
    for (const auto& [opt, apply] : flags_)
      if (opt->count()) apply(x);
  }

 private:
  using Apply = std::function<void(DeviceOptions&)>;
  CLI::Option* flag(CLI::Option* opt, Apply apply) {
    flags_.emplace_back(opt, std::move(apply));
    return opt;
  }

  void add_device_flags(CLI::App& app) {
    flag(app.add_option("--mode", mode_,
                        "mouse4d | mouse6d | laser (required, unless --config gives it)"),
         [this](DeviceOptions& x) {
           x.mode = parse_mode_or_throw(mode_);
           x.mode_given = true;
         });
    flag(app.add_option("--source", d_.source, "SRC (default: built-in synthetic camera)"),
         [this](DeviceOptions& x) { x.source = d_.source; });
    auto* camera =
        flag(app.add_option("--camera", d_.camera_file, "camera file (OpenCV or ROS YAML)"),
             [this](DeviceOptions& x) { x.camera_file = d_.camera_file; });
    auto* fov = flag(app.add_option("--fov", d_.fov_deg, "horizontal FOV, degrees (default 37)"),
                     [this](DeviceOptions& x) { x.fov_deg = d_.fov_deg; });
    camera->excludes(fov);
    flag(app.add_option("--device", d_.device_file,
                        "mouse4d, mouse6d: device file, LED geometry (YAML)"),
         [this](DeviceOptions& x) { x.device_file = d_.device_file; });
    flag(app.add_option("--screen", screen_, "laser: screen size WxH (default 1024x768)"),
         [this](DeviceOptions& x) {
           auto [w, h] = parse_size(screen_, "--screen");
           x.screen_width = w;
           x.screen_height = h;
         });
    flag(app.add_option("--filter", filter_,
                        "oneeuro | none (default oneeuro; mouse4d and mouse6d; none: the raw pose, "
                        "for measurement)"),
         [this](DeviceOptions& x) { x.filter = parse_filter(filter_); });
    flag(app.add_option("--device-id", d_.device_id, "DDS key of the device (default: mode)"),
         [this](DeviceOptions& x) { x.device_id = d_.device_id; });
    auto* autocal = flag(app.add_flag("--autocal", d_.autocal,
                                      "mouse6d only: auto-calibrate the focal length (thesis 5.1)"),
                         [this](DeviceOptions& x) { x.autocal = d_.autocal; });
    autocal->excludes(camera);
    flag(app.add_option("--self-calibrate", d_.self_calibrate,
                        "mouse6d only: estimate the lens (focal lengths, principal point, k1, "
                        "k2) from the LED pattern moved through the field of view, write this "
                        "camera file, then track with it"),
         [this](DeviceOptions& x) { x.self_calibrate = d_.self_calibrate; });
    flag(app.add_flag("--roi", d_.roi,
                      "mouse6d and laser only: ROI tracking (search windows around the last LEDs "
                      "or spot, the whole frame when they fail)"),
         [this](DeviceOptions& x) { x.roi = d_.roi; });
    flag(app.add_flag("--publish-observations", d_.publish_observations,
                      "mouse6d only: also publish what the camera saw (vg/observation6: the "
                      "identified LEDs' undistorted points and the single-view pose)"),
         [this](DeviceOptions& x) { x.publish_observations = d_.publish_observations; });
    flag(app.add_option("--camera-id", d_.camera_id,
                        "with --publish-observations: the camera's id (default cam0)"),
         [this](DeviceOptions& x) { x.camera_id = d_.camera_id; });
    flag(app.add_option("--clock", clock_,
                        "the clock of the published capture stamps: monotonic (default) or "
                        "realtime (machines kept in step by PTP or chrony, docs/fusion.md)"),
         [this](DeviceOptions& x) { x.clock = parse_clock_or_throw(clock_); });
    flag(app.add_option("--threshold", d_.threshold,
                        "detector threshold 0..255 (default: the mode's own)")
             ->check(CLI::Range(0, 255)),
         [this](DeviceOptions& x) { x.threshold = d_.threshold; });
    flag(app.add_flag("--adaptive-threshold", d_.adaptive_threshold,
                      "mouse4d and mouse6d: raise the threshold per frame to the background's "
                      "median + 8 robust sigmas when higher (a camera's high gain or exposure; "
                      "default off)"),
         [this](DeviceOptions& x) { x.adaptive_threshold = d_.adaptive_threshold; });
    flag(app.add_option("--max-blobs", max_blobs_,
                        "mouse4d and mouse6d: at most N blobs per frame, the largest kept "
                        "(16..1024, default 64)"),
         [this](DeviceOptions& x) { x.max_blobs = max_blobs_; });
    const auto click = [this, &app](const char* name, const char* help,
                                    std::optional<double> DeviceOptions::*field) {
      flag(app.add_option(name, clicks_[name], help),
           [this, name, field](DeviceOptions& x) { x.*field = clicks_.at(name); });
    };
    click("--dwell", "laser: dwell click after S seconds within --dwell-radius (default 1; 0 off)",
          &DeviceOptions::dwell_s);
    click("--dwell-radius", "laser: dwell radius, screen px (default 12)",
          &DeviceOptions::dwell_radius_px);
    click("--blink",
          "laser: blink click when the spot is back within S seconds (default 0.5; 0 off)",
          &DeviceOptions::blink_s);
    click("--blink-min", "laser: shortest blink, seconds (default 0.1; shorter: a missed frame)",
          &DeviceOptions::blink_min_s);
    click("--blink-radius", "laser: blink radius, screen px (default 40)",
          &DeviceOptions::blink_radius_px);
    flag(app.add_option("--record-video", d_.record_video,
                        "save raw frames to DIR (replay: --source 'DIR/%06d.png')"),
         [this](DeviceOptions& x) { x.record_video = d_.record_video; });
  }

  void add_v4l2_flags(CLI::App& app) {
    flag(app.add_option("--width", d_.width, "V4L2 frame width (default 640)"),
         [this](DeviceOptions& x) { x.width = d_.width; });
    flag(app.add_option("--height", d_.height, "V4L2 frame height (default 480)"),
         [this](DeviceOptions& x) { x.height = d_.height; });
    flag(app.add_option("--fps", fps_,
                        "frame rate: V4L2's (default 60); a video's or an image sequence's "
                        "stamps (default the video's own rate, 30 for images)"),
         [this](DeviceOptions& x) { x.fps = fps_; });
    flag(app.add_option("--pixel-format", d_.pixel_format, "V4L2: grey | yuyv | mjpeg"),
         [this](DeviceOptions& x) { x.pixel_format = d_.pixel_format; });
    flag(app.add_option("--exposure", exposure_, "V4L2 manual exposure (100 us units)"),
         [this](DeviceOptions& x) { x.exposure = exposure_; });
    flag(app.add_option("--gain", gain_, "V4L2 manual gain"),
         [this](DeviceOptions& x) { x.gain = gain_; });
    flag(app.add_flag("--auto-controls", d_.auto_controls,
                      "V4L2: leave auto exposure/gain/white balance on"),
         [this](DeviceOptions& x) { x.auto_controls = d_.auto_controls; });
    flag(app.add_option("--stall-timeout", d_.stall_timeout_s,
                        "V4L2: seconds without a frame before the camera is reported stalled "
                        "and restarted (default 0: max(1 s, 10 frame periods))"),
         [this](DeviceOptions& x) { x.stall_timeout_s = d_.stall_timeout_s; });
  }

  DeviceOptions d_;  // the values given (each flag copies its own)
  double fps_{60};
  std::string mode_, screen_, filter_, clock_;
  int exposure_{0}, gain_{0}, max_blobs_{0};
  std::map<std::string, double> clicks_;  // --dwell ... --blink-radius
  std::vector<std::pair<CLI::Option*, Apply>> flags_;
};

// The flags of the whole tracker (--record, --no-dds, ...): each given one overrides the
// config file's value.
class GlobalFlags {
 public:
  void add_to(CLI::App& app) {
    record_ = app.add_option("--record", cli_.record, "JSONL record of every published sample");
    no_dds_ = app.add_flag("--no-dds", no_dds_value_, "do not publish on DDS");
    domain_ = app.add_option("--domain", cli_.domain,
                             "DDS domain id (default VG_DOMAIN, VG_TEST_DOMAIN or 0)")
                  ->check(CLI::Range(0, 232));
    duration_ =
        app.add_option("--duration", cli_.duration_s,
                       "stop after this many seconds (default 0: at the end of the source)");
    interval_ = app.add_option("--status-interval", cli_.status_interval_s,
                               "seconds between status lines (default 1)");
    quiet_ = app.add_flag("--quiet", cli_.quiet, "no status line on stderr");
    preview_ =
        app.add_flag("--preview", cli_.preview, "show the image with targets and pose (X display)");
    dump_ = app.add_option(
        "--preview-dump", cli_.preview_dump,
        "save the last preview image to FILE.png (several devices: FILE-<device>.png)");
    overwrite_ = app.add_flag("--overwrite", cli_.overwrite,
                              "replace existing outputs (--record, --record-video, "
                              "--preview-dump); an input of the run is never replaced");
    app.add_option("--config", config_,
                   "YAML config file mirroring these flags, with device sections");
    app.add_flag("--list-devices", cli_.list_devices, "list V4L2 cameras and exit");
  }
  const std::string& config() const { return config_; }
  bool list_devices() const { return cli_.list_devices; }
  void apply(TrackerOptions& o) const {
    if (record_->count()) o.record = cli_.record;
    if (no_dds_->count()) o.dds = !no_dds_value_;
    if (domain_->count()) o.domain = cli_.domain;
    if (duration_->count()) o.duration_s = cli_.duration_s;
    if (interval_->count()) o.status_interval_s = cli_.status_interval_s;
    if (quiet_->count()) o.quiet = cli_.quiet;
    if (preview_->count()) o.preview = cli_.preview;
    if (dump_->count()) o.preview_dump = cli_.preview_dump;
    if (overwrite_->count()) o.overwrite = cli_.overwrite;
    o.config_file = config_;
  }

 private:
  TrackerOptions cli_;
  bool no_dds_value_{false};
  std::string config_;
  CLI::Option *record_{}, *no_dds_{}, *domain_{}, *duration_{}, *interval_{}, *quiet_{},
      *preview_{}, *dump_{}, *overwrite_{};
};

// The device flags go to the one device: the command line's own, or the config file's only
// one (a file of several devices takes no device flags).
void apply_device_flags(const DeviceFlags& flags, bool have_config, TrackerOptions& o) {
  const bool any_device_flag = flags.any_given();
  if (o.devices.empty()) {
    if (!any_device_flag && !have_config)
      throw UsageError("--mode is required (mouse4d, mouse6d or laser); see --help");
    if (flags.mode().empty()) throw UsageError("--mode is required (mouse4d, mouse6d or laser)");
    o.devices.push_back(DeviceOptions{});
  } else if (any_device_flag && o.devices.size() > 1) {
    throw UsageError(
        "device flags (--mode, --source, ...) with a config file of several "
        "devices: set them in the file's device sections");
  }
  if (any_device_flag) flags.apply(o.devices.front());
}

}  // namespace

std::optional<TrackerOptions> parse_command_line(int argc, char** argv) {
  CLI::App app{"vg-tracker: one camera as VR input devices (4-DOF mouse, 6-DOF mouse, laser)"};
  app.footer(help_footer());
  app.get_formatter()->column_width(34);
  DeviceFlags device_flags;
  GlobalFlags global_flags;
  device_flags.add_to(app);
  global_flags.add_to(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  TrackerOptions o;
  if (global_flags.list_devices()) {
    o.list_devices = true;
    return o;
  }
  if (!global_flags.config().empty()) load_config_file(global_flags.config(), o);
  global_flags.apply(o);
  apply_device_flags(device_flags, !global_flags.config().empty(), o);
  assign_device_ids(o);
  validate(o);
  return o;
}

}  // namespace vg::app
