#include "mouse4d_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <set>

namespace vg::app {

device::Mouse4dProcessing mouse4d_processing(const DeviceOptions& d) {
  device::Mouse4dProcessing p = device::default_mouse4d_processing();
  if (d.threshold >= 0) p.detect.threshold = d.threshold;
  if (!d.device_file.empty()) p.device = load_device4(d.device_file);
  p.filter = d.filter;
  return p;
}

pose4::Device4 load_device4(const std::string& path) {
  pose4::Device4 d;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("device file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw InputError("device file " + path + ": not valid YAML (" + e.msg + ")");
  } catch (const std::exception& e) {  // e.g. a directory: the stream fails as it reads
    throw InputError("device file " + path + " cannot be read (" + e.what() + ")");
  }
  if (!root.IsMap()) throw InputError("device file " + path + ": must be a YAML map");
  std::set<std::string> seen;
  YAML::Mark at;
  try {
    for (const auto& kv : root) {
      at = kv.first.Mark();
      if (!kv.first.IsScalar()) throw YAML::Exception(at, "a key must be a plain name");
      const auto key = kv.first.Scalar();
      if (!seen.insert(key).second)
        throw InputError("device file " + path + ": key '" + key + "' is given twice (line " +
                         std::to_string(at.line + 1) + ")");
      at = kv.second.Mark();
      if (key == "baseline_mm") {
        d.baseline_m = kv.second.as<double>() / 1000.0;
      } else if (key == "marked") {
        const auto v = kv.second.as<std::string>();
        if (v == "none")
          d.marked = pose4::MarkedLed::None;
        else if (v == "A")
          d.marked = pose4::MarkedLed::A;
        else if (v == "B")
          d.marked = pose4::MarkedLed::B;
        else
          throw InputError("device file " + path + ": marked must be none, A or B");
      } else if (key == "cue") {
        const auto v = kv.second.as<std::string>();
        if (v == "peak")
          d.cue = pose4::MarkCue::Peak;
        else if (v == "area")
          d.cue = pose4::MarkCue::Area;
        else
          throw InputError("device file " + path + ": cue must be peak or area");
      } else if (key == "led_diameter_mm") {
        d.led_diameter_m = kv.second.as<double>() / 1000.0;
      } else if (key != "name") {
        throw InputError("device file " + path + ": unknown key '" + key +
                         "' (baseline_mm, marked, cue, led_diameter_mm)");
      }
    }
  } catch (const YAML::Exception&) {
    throw InputError("device file " + path + ": a value has the wrong type (line " +
                     std::to_string(at.line + 1) + ")");
  }
  // A hand-held pair: beyond 10 m apart no hand holds it (and the pose is not a number).
  if (!(d.baseline_m > 0 && d.baseline_m <= 10.0))
    throw InputError("device file " + path + ": baseline_mm must be positive (at most 10000)");
  if (!(d.led_diameter_m >= 0 && d.led_diameter_m <= 0.1))
    throw InputError("device file " + path + ": led_diameter_mm must be 0 (unknown) to 100");
  return d;
}

publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse4dResult& r) {
  record::Pose4Sample s;
  s.header = header_of(device, r.frame, r.capture_ns);
  s.leds = r.raw.quality.plausible_leds;
  if (r.pose) {
    s.state = TrackingState::Tracking;
    s.position_m =
        std::array<double, 3>{r.pose->position_m[0], r.pose->position_m[1], r.pose->position_m[2]};
    s.roll_deg = r.pose->roll_rad * 180.0 / std::numbers::pi;
  } else {
    s.state = TrackingState::Lost;
  }
  return {s};
}

}  // namespace vg::app
