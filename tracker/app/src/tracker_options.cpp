#include "tracker_options.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <sstream>

#include "cli11.hpp"

namespace vg::app {
namespace {

std::pair<int, int> parse_size(const std::string& text, const std::string& what) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w <= 0 || h <= 0 || !in.eof())
    throw UsageError(what + " must be WIDTHxHEIGHT (e.g. 1024x768), got '" + text + "'");
  return {w, h};
}

FilterKind parse_filter(const std::string& text) {
  if (text == "none") return FilterKind::None;
  if (text == "oneeuro") return FilterKind::OneEuro;
  throw UsageError("unknown filter '" + text + "' (none, oneeuro)");
}

Mode parse_mode_or_throw(const std::string& text) {
  auto m = parse_mode(text);
  if (!m) throw UsageError("unknown mode '" + text + "' (mouse4d, mouse6d, laser)");
  return *m;
}

const std::set<std::string> kDeviceKeys = {
    "mode",   "source",       "camera",    "fov",          "device",       "screen",
    "filter", "device_id",    "threshold", "record_video", "width",        "height",
    "fps",    "pixel_format", "exposure",  "gain",         "auto_controls", "autocal", "roi"};
const std::set<std::string> kGlobalKeys = {"domain",          "dds",   "record",  "duration",
                                           "status_interval", "quiet", "preview", "preview_dump",
                                           "devices"};

template <class T>
T as(const YAML::Node& node, const std::string& key, const std::string& where) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw UsageError(where + ": '" + key + "' has a wrong type (line " +
                     std::to_string(node.Mark().line + 1) + ")");
  }
}

void load_device(const YAML::Node& node, DeviceOptions& d, const std::string& where,
                 bool allow_globals) {
  if (!node.IsMap()) throw UsageError(where + ": a device section must be a map");
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (!kDeviceKeys.count(key)) {
      if (allow_globals && kGlobalKeys.count(key)) continue;
      throw UsageError(where + ": unknown key '" + key + "' (line " +
                       std::to_string(kv.first.Mark().line + 1) + ")");
    }
    if (key == "mode")
      d.mode = parse_mode_or_throw(as<std::string>(v, key, where));
    else if (key == "source")
      d.source = as<std::string>(v, key, where);
    else if (key == "camera")
      d.camera_file = as<std::string>(v, key, where);
    else if (key == "fov")
      d.fov_deg = as<double>(v, key, where);
    else if (key == "device")
      d.device_file = as<std::string>(v, key, where);
    else if (key == "screen") {
      auto [w, h] = parse_size(as<std::string>(v, key, where), where + ": screen");
      d.screen_width = w;
      d.screen_height = h;
    } else if (key == "filter")
      d.filter = parse_filter(as<std::string>(v, key, where));
    else if (key == "device_id")
      d.device_id = as<std::string>(v, key, where);
    else if (key == "threshold")
      d.threshold = as<int>(v, key, where);
    else if (key == "record_video")
      d.record_video = as<std::string>(v, key, where);
    else if (key == "width")
      d.width = as<int>(v, key, where);
    else if (key == "height")
      d.height = as<int>(v, key, where);
    else if (key == "fps")
      d.fps = as<double>(v, key, where);
    else if (key == "pixel_format")
      d.pixel_format = as<std::string>(v, key, where);
    else if (key == "exposure")
      d.exposure = as<int>(v, key, where);
    else if (key == "gain")
      d.gain = as<int>(v, key, where);
    else if (key == "auto_controls")
      d.auto_controls = as<bool>(v, key, where);
    else if (key == "autocal")
      d.autocal = as<bool>(v, key, where);
    else if (key == "roi")
      d.roi = as<bool>(v, key, where);
  }
}

void validate(const TrackerOptions& o) {
  if (o.devices.empty()) throw UsageError("no device to track (give --mode or a config file)");
  std::set<std::string> ids;
  for (const auto& d : o.devices) {
    if (!(d.fov_deg > 0 && d.fov_deg < 180))
      throw UsageError("--fov must be in (0, 180) degrees, got " + std::to_string(d.fov_deg));
    if (d.threshold > 255) throw UsageError("--threshold must be 0..255");
    if (d.width <= 0 || d.height <= 0 || !(d.fps > 0))
      throw UsageError("--width, --height and --fps must be positive");
    if (!d.pixel_format.empty() && d.pixel_format != "grey" && d.pixel_format != "yuyv" &&
        d.pixel_format != "mjpeg")
      throw UsageError("unknown pixel format '" + d.pixel_format + "' (grey, yuyv, mjpeg)");
    if (!ids.insert(d.device_id).second)
      throw UsageError("two devices share the device id '" + d.device_id + "'");
  }
  if (o.domain > 232) throw UsageError("--domain must be 0..232");
  if (o.duration_s < 0) throw UsageError("--duration must not be negative");
  if (!(o.status_interval_s > 0)) throw UsageError("--status-interval must be positive");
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

void load_config_file(const std::string& path, TrackerOptions& o) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw UsageError("config file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw UsageError("config file " + path + ": not valid YAML (line " +
                     std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
  const std::string where = "config file " + path;
  if (!root.IsMap()) throw UsageError(where + ": must be a YAML map");
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "domain")
      o.domain = as<int>(v, key, where);
    else if (key == "dds")
      o.dds = as<bool>(v, key, where);
    else if (key == "record")
      o.record = as<std::string>(v, key, where);
    else if (key == "duration")
      o.duration_s = as<double>(v, key, where);
    else if (key == "status_interval")
      o.status_interval_s = as<double>(v, key, where);
    else if (key == "quiet")
      o.quiet = as<bool>(v, key, where);
    else if (key == "preview")
      o.preview = as<bool>(v, key, where);
    else if (key == "preview_dump")
      o.preview_dump = as<std::string>(v, key, where);
    else if (key != "devices" && !kDeviceKeys.count(key))
      throw UsageError(where + ": unknown key '" + key + "' (line " +
                       std::to_string(kv.first.Mark().line + 1) + ")");
  }
  bool top_level_device = false;
  for (const auto& key : kDeviceKeys) top_level_device = top_level_device || root[key];
  if (root["devices"]) {
    if (top_level_device)
      throw UsageError(where + ": device keys at the top level and a 'devices' list: use one");
    const YAML::Node list = root["devices"];
    if (!list.IsSequence() || list.size() == 0)
      throw UsageError(where + ": 'devices' must be a non-empty list of device sections");
    o.devices.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      DeviceOptions d;
      load_device(list[i], d, where + ": devices[" + std::to_string(i) + "]", false);
      o.devices.push_back(d);
    }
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
  vg-tracker --config config/two-devices.yaml    several devices, one graph each
  vg-tracker --list-devices

SRC = v4l2:/dev/videoN | path/to/video | 'dir/%05d.png' | synthetic:NAME[?frames=N&fps=F]
A file or image-sequence source is processed frame by frame and the tracker exits at its end;
a live source (V4L2, paced synthetic) drops to the newest frame. DDS uses CYCLONEDDS_URI
(the project ships config/cyclonedds-loopback.xml).

Exit codes: 0 done (end of source, --duration, SIGINT/SIGTERM), 1 failed while running,
2 bad command line or config, 3 unusable input (camera file, device file, source),
4 output not writable, 5 DDS domain cannot be created.)";
}

std::optional<TrackerOptions> parse_command_line(int argc, char** argv) {
  CLI::App app{"vg-tracker: one camera as VR input devices (4-DOF mouse, 6-DOF mouse, laser)"};
  app.footer(help_footer());
  app.get_formatter()->column_width(34);
  TrackerOptions o;
  DeviceOptions d;
  std::string mode, screen, filter, config;
  std::vector<std::pair<CLI::Option*, std::function<void(DeviceOptions&)>>> per_device;
  auto device_opt = [&](CLI::Option* opt, std::function<void(DeviceOptions&)> apply) {
    per_device.emplace_back(opt, std::move(apply));
    return opt;
  };
  device_opt(app.add_option("--mode", mode, "mouse4d | mouse6d | laser"),
             [&](DeviceOptions& x) { x.mode = parse_mode_or_throw(mode); });
  device_opt(app.add_option("--source", d.source, "SRC (default: built-in synthetic camera)"),
             [&](DeviceOptions& x) { x.source = d.source; });
  auto* camera =
      device_opt(app.add_option("--camera", d.camera_file, "camera file (OpenCV or ROS YAML)"),
                 [&](DeviceOptions& x) { x.camera_file = d.camera_file; });
  auto* fov = device_opt(app.add_option("--fov", d.fov_deg, "horizontal FOV, degrees (default 37)"),
                         [&](DeviceOptions& x) { x.fov_deg = d.fov_deg; });
  camera->excludes(fov);
  device_opt(app.add_option("--device", d.device_file, "device file: LED geometry (YAML)"),
             [&](DeviceOptions& x) { x.device_file = d.device_file; });
  device_opt(app.add_option("--screen", screen, "laser: screen size WxH (default 1024x768)"),
             [&](DeviceOptions& x) {
               auto [w, h] = parse_size(screen, "--screen");
               x.screen_width = w;
               x.screen_height = h;
             });
  device_opt(app.add_option("--filter", filter, "none | oneeuro"),
             [&](DeviceOptions& x) { x.filter = parse_filter(filter); });
  device_opt(app.add_option("--device-id", d.device_id, "DDS key of the device (default: mode)"),
             [&](DeviceOptions& x) { x.device_id = d.device_id; });
  auto* autocal = device_opt(
      app.add_flag("--autocal", d.autocal, "mouse6d: auto-calibrate the focal length (thesis 5.1)"),
      [&](DeviceOptions& x) { x.autocal = d.autocal; });
  autocal->excludes(camera);
  device_opt(app.add_flag("--roi", d.roi,
                          "mouse6d: ROI tracking (search windows around the last LEDs, the whole "
                          "frame when they fail)"),
             [&](DeviceOptions& x) { x.roi = d.roi; });
  device_opt(app.add_option("--threshold", d.threshold, "detector threshold 0..255"),
             [&](DeviceOptions& x) { x.threshold = d.threshold; });
  device_opt(app.add_option("--record-video", d.record_video,
                            "save raw frames to DIR (replay: --source 'DIR/%06d.png')"),
             [&](DeviceOptions& x) { x.record_video = d.record_video; });
  device_opt(app.add_option("--width", d.width, "V4L2 frame width (default 640)"),
             [&](DeviceOptions& x) { x.width = d.width; });
  device_opt(app.add_option("--height", d.height, "V4L2 frame height (default 480)"),
             [&](DeviceOptions& x) { x.height = d.height; });
  device_opt(app.add_option("--fps", d.fps, "V4L2 frame rate (default 60)"),
             [&](DeviceOptions& x) { x.fps = d.fps; });
  device_opt(app.add_option("--pixel-format", d.pixel_format, "V4L2: grey | yuyv | mjpeg"),
             [&](DeviceOptions& x) { x.pixel_format = d.pixel_format; });
  int exposure = 0, gain = 0;
  device_opt(app.add_option("--exposure", exposure, "V4L2 manual exposure (100 us units)"),
             [&](DeviceOptions& x) { x.exposure = exposure; });
  device_opt(app.add_option("--gain", gain, "V4L2 manual gain"),
             [&](DeviceOptions& x) { x.gain = gain; });
  device_opt(app.add_flag("--auto-controls", d.auto_controls,
                          "V4L2: leave auto exposure/gain/white balance on"),
             [&](DeviceOptions& x) { x.auto_controls = d.auto_controls; });

  TrackerOptions cli;
  bool no_dds = false;
  auto* record = app.add_option("--record", cli.record, "JSONL record of every published sample");
  auto* nodds = app.add_flag("--no-dds", no_dds, "do not publish on DDS");
  auto* domain = app.add_option("--domain", cli.domain, "DDS domain id (default VG_DOMAIN or 0)");
  auto* duration = app.add_option("--duration", cli.duration_s, "stop after this many seconds");
  auto* interval =
      app.add_option("--status-interval", cli.status_interval_s, "seconds between status lines");
  auto* quiet = app.add_flag("--quiet", cli.quiet, "no status line on stderr");
  auto* preview =
      app.add_flag("--preview", cli.preview, "show the image with targets and pose (X display)");
  auto* dump =
      app.add_option("--preview-dump", cli.preview_dump, "save the last preview image to FILE.png");
  app.add_option("--config", config,
                 "YAML config file mirroring these flags, with device sections");
  app.add_flag("--list-devices", cli.list_devices, "list V4L2 cameras and exit");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  if (cli.list_devices) {
    o.list_devices = true;
    return o;
  }
  if (!config.empty()) load_config_file(config, o);
  if (record->count()) o.record = cli.record;
  if (nodds->count()) o.dds = !no_dds;
  if (domain->count()) o.domain = cli.domain;
  if (duration->count()) o.duration_s = cli.duration_s;
  if (interval->count()) o.status_interval_s = cli.status_interval_s;
  if (quiet->count()) o.quiet = cli.quiet;
  if (preview->count()) o.preview = cli.preview;
  if (dump->count()) o.preview_dump = cli.preview_dump;

  bool any_device_flag = false;
  for (auto& [opt, apply] : per_device) any_device_flag = any_device_flag || opt->count() > 0;
  if (o.devices.empty()) {
    if (!any_device_flag && config.empty())
      throw UsageError("--mode is required (mouse4d, mouse6d or laser); see --help");
    if (mode.empty()) throw UsageError("--mode is required (mouse4d, mouse6d or laser)");
    o.devices.push_back(DeviceOptions{});
  } else if (any_device_flag && o.devices.size() > 1) {
    throw UsageError(
        "device flags (--mode, --source, ...) with a config file of several "
        "devices: set them in the file's device sections");
  }
  if (any_device_flag)
    for (auto& [opt, apply] : per_device)
      if (opt->count()) apply(o.devices.front());
  assign_device_ids(o);
  validate(o);
  return o;
}

}  // namespace vg::app
