#include <set>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "vg/core/yaml_document.hpp"
#include "vg/pose4/device.hpp"

namespace vg::pose4 {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument("device file " + path + what);
}

YAML::Node read_yaml(const std::string& path) {
  try {
    return load_one_yaml_file(path);
  } catch (const YAML::BadFile&) {
    fail(path, " cannot be read");
  } catch (const YAML::Exception& e) {
    fail(path, ": not valid YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  } catch (const std::exception& e) {  // e.g. a directory: the stream fails as it reads
    fail(path, " cannot be read (" + std::string(e.what()) + ")");
  }
}

// One key of the map into `d`; YAML::Exception for a value of the wrong type.
void read_key(const std::string& path, const std::string& key, const YAML::Node& value,
              Device4& d) {
  if (key == "baseline_mm") {
    d.baseline_m = value.as<double>() / 1000.0;
  } else if (key == "marked") {
    const auto v = value.as<std::string>();
    if (v == "none")
      d.marked = MarkedLed::None;
    else if (v == "A")
      d.marked = MarkedLed::A;
    else if (v == "B")
      d.marked = MarkedLed::B;
    else
      fail(path, ": marked must be none, A or B");
  } else if (key == "cue") {
    const auto v = value.as<std::string>();
    if (v == "peak")
      d.cue = MarkCue::Peak;
    else if (v == "area")
      d.cue = MarkCue::Area;
    else
      fail(path, ": cue must be peak or area");
  } else if (key == "led_diameter_mm") {
    d.led_diameter_m = value.as<double>() / 1000.0;
  } else if (key != "name") {
    fail(path, ": unknown key '" + key + "' (baseline_mm, marked, cue, led_diameter_mm)");
  }
}

}  // namespace

Device4 load_device4(const std::string& path) {
  const YAML::Node root = read_yaml(path);
  if (!root.IsMap()) fail(path, ": must be a YAML map");
  Device4 d;
  std::set<std::string> seen;
  YAML::Mark at;
  try {
    for (const auto& kv : root) {
      at = kv.first.Mark();
      if (!kv.first.IsScalar()) throw YAML::Exception(at, "a key must be a plain name");
      const auto key = kv.first.Scalar();
      if (!seen.insert(key).second)
        fail(path, ": key '" + key + "' is given twice (line " + std::to_string(at.line + 1) + ")");
      at = kv.second.Mark();
      read_key(path, key, kv.second, d);
    }
  } catch (const YAML::Exception&) {
    fail(path, ": a value has the wrong type (line " + std::to_string(at.line + 1) + ")");
  }
  // A hand-held pair: beyond 10 m apart no hand holds it (and the pose is not a number).
  if (!(d.baseline_m > 0 && d.baseline_m <= 10.0))
    fail(path, ": baseline_mm must be positive (at most 10000)");
  if (!(d.led_diameter_m >= 0 && d.led_diameter_m <= 0.1))
    fail(path, ": led_diameter_mm must be 0 (unknown) to 100");
  return d;
}

}  // namespace vg::pose4
