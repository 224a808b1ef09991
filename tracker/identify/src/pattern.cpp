#include "vg/identify/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "vg/core/yaml_document.hpp"

namespace vg::identify {
namespace {

double cross(cv::Point2d o, cv::Point2d a, cv::Point2d b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

LedRole parse_role(const std::string& s, const std::string& where) {
  if (s == "corner") return LedRole::Corner;
  if (s == "identification" || s == "id") return LedRole::Identification;
  if (s == "trigger") return LedRole::Trigger;
  throw std::invalid_argument(where + ": unknown role '" + s +
                              "' (expected corner, identification or trigger)");
}

}  // namespace

std::string_view to_string(LedRole role) {
  switch (role) {
    case LedRole::Corner:
      return "corner";
    case LedRole::Identification:
      return "identification";
    case LedRole::Trigger:
      return "trigger";
  }
  return "unknown";
}

Pattern::Pattern(std::string name, std::vector<PatternLed> leds, std::string_view origin)
    : name_(std::move(name)), leds_(std::move(leds)) {
  const std::string where(origin);
  const auto fail = [&](const std::string& problem) {
    throw std::invalid_argument(where + ": " + problem);
  };
  std::set<std::string> names;
  std::vector<int> corners;
  for (int i = 0; i < static_cast<int>(leds_.size()); ++i) {
    const PatternLed& l = leds_[i];
    if (l.name.empty()) fail("an LED has no name");
    if (!names.insert(l.name).second) fail("LED name '" + l.name + "' is used twice");
    if (!std::isfinite(l.position_m.x) || !std::isfinite(l.position_m.y))
      fail("LED '" + l.name + "' has a non-finite position");
    if (!(std::abs(l.position_m.x) <= kMaxLedOffsetM && std::abs(l.position_m.y) <= kMaxLedOffsetM))
      fail("LED '" + l.name + "' is more than 10 m from the device origin");
    if (l.role == LedRole::Corner) {
      corners.push_back(i);
    } else {
      interior_.push_back(i);
      if (l.role == LedRole::Trigger) {
        if (trigger_) fail("more than one trigger LED");
        trigger_ = i;
      }
    }
  }
  for (std::size_t i = 0; i < leds_.size(); ++i)
    for (std::size_t j = i + 1; j < leds_.size(); ++j)
      if (cv::norm(leds_[i].position_m - leds_[j].position_m) < kMinLedSeparationM)
        fail("LEDs '" + leds_[i].name + "' and '" + leds_[j].name +
             "' are less than 0.5 mm apart (one blob in the image)");
  if (corners.size() != 4)
    fail("needs exactly 4 corner LEDs, has " + std::to_string(corners.size()));
  cv::Point2d c(0, 0);
  for (int i : corners) c += leds_[i].position_m * 0.25;
  std::sort(corners.begin(), corners.end(), [&](int a, int b) {
    const cv::Point2d pa = leds_[a].position_m - c, pb = leds_[b].position_m - c;
    return std::atan2(pa.y, pa.x) < std::atan2(pb.y, pb.x);
  });
  const auto corner = [&](int k) -> const PatternLed& { return leds_[corners[(k + 4) % 4]]; };
  double area2 = 0;
  for (int k = 0; k < 4; ++k) {
    if (!(cross(corner(k - 1).position_m, corner(k).position_m, corner(k + 1).position_m) > 0))
      fail("the 4 corners do not form a convex quadrilateral");
    area2 += corner(k).position_m.x * corner(k + 1).position_m.y -
             corner(k + 1).position_m.x * corner(k).position_m.y;
  }
  // Nearly collinear corners leave the homography (thesis 5.2) without a well-defined solution.
  for (int k = 0; k < 4; ++k) {
    const PatternLed &prev = corner(k - 1), &here = corner(k), &next = corner(k + 1);
    const double distance = cross(prev.position_m, here.position_m, next.position_m) /
                            cv::norm(next.position_m - prev.position_m);
    if (distance < kMinLedSeparationM)
      fail("corner '" + here.name + "' is less than 0.5 mm from the line through '" + prev.name +
           "' and '" + next.name + "' (the corners are nearly collinear)");
  }
  std::copy(corners.begin(), corners.end(), corners_.begin());
  size_m_ = std::sqrt(area2 / 2);
}

std::optional<int> Pattern::index_of(std::string_view led_name) const {
  for (int i = 0; i < static_cast<int>(leds_.size()); ++i)
    if (leds_[i].name == led_name) return i;
  return std::nullopt;
}

Pattern default_pattern() {
  constexpr double mm = 1e-3;
  return Pattern("default-6dof", {{"L1", {-25 * mm, -18 * mm}, LedRole::Identification},
                                  {"L2", {-40 * mm, -30 * mm}, LedRole::Corner},
                                  {"L3", {40 * mm, -30 * mm}, LedRole::Corner},
                                  {"L4", {40 * mm, 30 * mm}, LedRole::Corner},
                                  {"L5", {-40 * mm, 30 * mm}, LedRole::Corner},
                                  {"Lt", {18 * mm, 0 * mm}, LedRole::Trigger}});
}

namespace {

// Every key of `map` is one of `known` (an LED's z, say, would otherwise be dropped and the LED
// flattened onto the plane); the message names the key, its line and the keys allowed.
void check_keys(const YAML::Node& map, std::initializer_list<const char*> known,
                const std::string& at) {
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(not a name)";
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      std::string names;
      for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
      throw std::invalid_argument(at + ": unknown key '" + key + "' (line " +
                                  std::to_string(kv.first.Mark().line + 1) + "; the keys are " +
                                  names + ")");
    }
  }
}

}  // namespace

Pattern parse_pattern(std::string_view text, std::string_view origin) {
  const std::string where(origin);
  YAML::Node root;
  try {
    root = load_one_yaml_document(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": not YAML/JSON: " + e.what());
  }
  if (!root.IsMap()) throw std::invalid_argument(where + ": expected a map with 'leds'");
  check_keys(root, {"name", "units", "leds"}, where);
  try {
    const std::string units = root["units"] ? root["units"].as<std::string>() : "mm";
    double scale = 0;
    if (units == "mm")
      scale = 1e-3;
    else if (units == "m")
      scale = 1.0;
    else
      throw std::invalid_argument(where + ": units must be mm or m, not '" + units + "'");
    const YAML::Node leds = root["leds"];
    if (!leds || !leds.IsSequence()) throw std::invalid_argument(where + ": 'leds' must be a list");
    std::vector<PatternLed> out;
    for (std::size_t i = 0; i < leds.size(); ++i) {
      const YAML::Node l = leds[i];
      const std::string at = where + ": leds[" + std::to_string(i) + "]";
      if (!l.IsMap() || !l["name"] || !l["x"] || !l["y"] || !l["role"])
        throw std::invalid_argument(at + " needs name, x, y and role");
      check_keys(l, {"name", "x", "y", "role"}, at);
      out.push_back({l["name"].as<std::string>(),
                     {l["x"].as<double>() * scale, l["y"].as<double>() * scale},
                     parse_role(l["role"].as<std::string>(), at)});
    }
    const std::string name = root["name"] ? root["name"].as<std::string>() : where;
    return Pattern(name, std::move(out), where);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
}

Pattern load_pattern(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot read device file " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_pattern(ss.str(), file.string());
}

}  // namespace vg::identify
