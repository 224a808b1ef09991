#include "mouse4d_pipeline.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

namespace vg::app {
namespace {

device::Mouse4dProcessing processing_for(const DeviceOptions& d) {
  device::Mouse4dProcessing p = device::default_mouse4d_processing();
  if (d.threshold >= 0) p.detect.threshold = d.threshold;
  if (!d.device_file.empty()) p.device = load_device4(d.device_file);
  p.filter = d.filter == FilterKind::OneEuro ? "oneeuro" : "none";
  return p;
}

}  // namespace

pose4::Device4 load_device4(const std::string& path) {
  pose4::Device4 d;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("device file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw InputError("device file " + path + ": not valid YAML (" + e.msg + ")");
  }
  if (!root.IsMap()) throw InputError("device file " + path + ": must be a YAML map");
  try {
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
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
    throw InputError("device file " + path + ": a value has the wrong type");
  }
  if (!(d.baseline_m > 0) || !std::isfinite(d.baseline_m))
    throw InputError("device file " + path + ": baseline_mm must be positive");
  return d;
}

Mouse4dPipeline::Mouse4dPipeline(const DeviceOptions& device)
    : options_(device), processor_(camera_source(device), processing_for(device)) {}

publish::SampleBatch Mouse4dPipeline::process(const Frame& frame, device::Overlay& overlay) {
  device::Mouse4dResult r = processor_.process(frame);
  overlay = std::move(r.overlay);
  record::Pose4Sample s;
  s.header = header_of(options_, r.frame, r.capture_ns);
  s.leds = r.raw.quality.plausible_leds;
  if (r.pose) {
    s.state = record::TrackingState::Tracking;
    s.position_m = std::array<double, 3>{r.pose->position_m[0], r.pose->position_m[1],
                                         r.pose->position_m[2]};
    s.roll_deg = r.pose->roll_rad * 180.0 / std::numbers::pi;
  } else {
    s.state = record::TrackingState::Lost;
  }
  return {s};
}

}  // namespace vg::app
