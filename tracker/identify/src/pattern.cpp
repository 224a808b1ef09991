#include "vg/identify/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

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

Pattern::Pattern(std::string name, std::vector<PatternLed> leds)
    : name_(std::move(name)), leds_(std::move(leds)) {
  std::set<std::string> names;
  std::vector<int> corners;
  for (int i = 0; i < static_cast<int>(leds_.size()); ++i) {
    const PatternLed& l = leds_[i];
    if (l.name.empty()) throw std::invalid_argument("pattern: an LED has no name");
    if (!names.insert(l.name).second)
      throw std::invalid_argument("pattern: LED name '" + l.name + "' is used twice");
    if (!std::isfinite(l.position_m.x) || !std::isfinite(l.position_m.y))
      throw std::invalid_argument("pattern: LED '" + l.name + "' has a non-finite position");
    if (l.role == LedRole::Corner) {
      corners.push_back(i);
    } else {
      interior_.push_back(i);
      if (l.role == LedRole::Trigger) {
        if (trigger_) throw std::invalid_argument("pattern: more than one trigger LED");
        trigger_ = i;
      }
    }
  }
  if (corners.size() != 4)
    throw std::invalid_argument("pattern: needs exactly 4 corner LEDs, has " +
                                std::to_string(corners.size()));
  cv::Point2d c(0, 0);
  for (int i : corners) c += leds_[i].position_m * 0.25;
  std::sort(corners.begin(), corners.end(), [&](int a, int b) {
    const cv::Point2d pa = leds_[a].position_m - c, pb = leds_[b].position_m - c;
    return std::atan2(pa.y, pa.x) < std::atan2(pb.y, pb.x);
  });
  double area2 = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d p0 = leds_[corners[k]].position_m;
    const cv::Point2d p1 = leds_[corners[(k + 1) % 4]].position_m;
    const cv::Point2d p2 = leds_[corners[(k + 2) % 4]].position_m;
    if (!(cross(p0, p1, p2) > 0))
      throw std::invalid_argument("pattern: the 4 corners do not form a convex quadrilateral");
    area2 += p0.x * p1.y - p1.x * p0.y;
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

Pattern parse_pattern(std::string_view text, std::string_view origin) {
  const std::string where(origin);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": not YAML/JSON: " + e.what());
  }
  if (!root.IsMap()) throw std::invalid_argument(where + ": expected a map with 'leds'");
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
      out.push_back({l["name"].as<std::string>(),
                     {l["x"].as<double>() * scale, l["y"].as<double>() * scale},
                     parse_role(l["role"].as<std::string>(), at)});
    }
    const std::string name = root["name"] ? root["name"].as<std::string>() : where;
    try {
      return Pattern(name, std::move(out));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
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
