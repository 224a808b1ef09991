#include "vg/synth/frame_truth.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace vg::synth {

const LedTruth* FrameTruth::led(const std::string& name) const {
  const auto it =
      std::find_if(leds.begin(), leds.end(), [&](const LedTruth& l) { return l.name == name; });
  return it == leds.end() ? nullptr : &*it;
}

namespace {
nlohmann::ordered_json point(const cv::Point2d& p) {
  return nlohmann::ordered_json::array({p.x, p.y});
}
}  // namespace

nlohmann::ordered_json to_json(const FrameTruth& t) {
  nlohmann::ordered_json j;
  j["frame"] = t.frame;
  j["stamp_ns"] = t.stamp_ns;
  j["device"] = t.device;
  if (t.pose) {
    j["trigger"] = t.trigger;
    j["pose"] = {{"position_m", {t.pose->t.x(), t.pose->t.y(), t.pose->t.z()}},
                 {"quaternion_wxyz", t.pose->quaternion_wxyz()},
                 {"euler_deg", t.pose->euler_deg()}};
  }
  if (!t.leds.empty()) {
    auto& leds = j["leds"] = nlohmann::ordered_json::array();
    for (const LedTruth& l : t.leds)
      leds.push_back({{"name", l.name},
                      {"uv", point(l.uv)},
                      {"diameter_px", l.diameter_px},
                      {"flux_dn", l.flux_dn},
                      {"depth_m", l.depth_m},
                      {"on", l.on},
                      {"in_front", l.in_front},
                      {"facing", l.facing},
                      {"in_frame", l.in_frame},
                      {"visible", l.visible}});
  }
  if (t.screen) {
    auto corners = nlohmann::ordered_json::array();
    for (const auto& c : t.screen->corners_px) corners.push_back(point(c));
    j["screen"] = {{"corners_px", corners}, {"size", {t.screen->width, t.screen->height}}};
  }
  if (t.cursor) {
    auto& c = j["cursor"] = {{"visible", t.cursor->visible}};
    if (t.cursor->laser_on) {
      c["screen_px"] = point(t.cursor->screen_px);
      c["camera_px"] = point(t.cursor->camera_px);
    }
  }
  if (!t.distractors.empty()) {
    auto& d = j["distractors"] = nlohmann::ordered_json::array();
    for (const auto& x : t.distractors)
      d.push_back({{"uv", point(x.uv)}, {"diameter_px", x.diameter_px}});
  }
  return j;
}

std::string to_jsonl(const FrameTruth& truth) { return to_json(truth).dump(); }

namespace {

const nlohmann::json& field(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(std::string("truth: missing field '") + key + "'");
  return j.at(key);
}

cv::Point2d read_point(const nlohmann::json& j, const char* key) {
  const auto& p = field(j, key);
  if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
    throw std::invalid_argument(std::string("truth: '") + key + "' must be [x, y]");
  return {p[0].get<double>(), p[1].get<double>()};
}

template <class T>
T read(const nlohmann::json& j, const char* key) {
  try {
    return field(j, key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(std::string("truth: field '") + key + "' has the wrong type");
  }
}

}  // namespace

FrameTruth truth_from_json(const nlohmann::json& j) {
  FrameTruth t;
  t.frame = read<std::int64_t>(j, "frame");
  t.stamp_ns = read<std::int64_t>(j, "stamp_ns");
  t.device = read<std::string>(j, "device");
  if (j.contains("pose")) {
    const auto& p = j.at("pose");
    const auto pos = read<std::array<double, 3>>(p, "position_m");
    const auto q = read<std::array<double, 4>>(p, "quaternion_wxyz");
    Pose pose;
    pose.t = {pos[0], pos[1], pos[2]};
    pose.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    t.pose = pose;
    t.trigger = read<bool>(j, "trigger");
  }
  if (j.contains("leds")) {
    for (const auto& l : j.at("leds")) {
      LedTruth led;
      led.name = read<std::string>(l, "name");
      led.uv = read_point(l, "uv");
      led.diameter_px = read<double>(l, "diameter_px");
      led.flux_dn = read<double>(l, "flux_dn");
      led.depth_m = read<double>(l, "depth_m");
      led.on = read<bool>(l, "on");
      led.in_front = read<bool>(l, "in_front");
      led.facing = read<bool>(l, "facing");
      led.in_frame = read<bool>(l, "in_frame");
      led.visible = read<bool>(l, "visible");
      t.leds.push_back(led);
    }
  }
  if (j.contains("screen")) {
    const auto& s = j.at("screen");
    const auto& corners = field(s, "corners_px");
    if (!corners.is_array() || corners.size() != 4)
      throw std::invalid_argument("truth: 'corners_px' must hold 4 points");
    ScreenTruth st;
    for (std::size_t i = 0; i < 4; ++i) {
      const nlohmann::json wrapped = {{"c", corners[i]}};
      st.corners_px[i] = read_point(wrapped, "c");
    }
    const auto size = read<std::array<int, 2>>(s, "size");
    st.width = size[0];
    st.height = size[1];
    t.screen = st;
  }
  if (j.contains("cursor")) {
    const auto& c = j.at("cursor");
    CursorTruth ct;
    ct.visible = read<bool>(c, "visible");
    ct.laser_on = c.contains("screen_px");
    if (ct.laser_on) {
      ct.screen_px = read_point(c, "screen_px");
      ct.camera_px = read_point(c, "camera_px");
    }
    t.cursor = ct;
  }
  if (j.contains("distractors"))
    for (const auto& d : j.at("distractors"))
      t.distractors.push_back({read_point(d, "uv"), read<double>(d, "diameter_px")});
  return t;
}

FrameTruth truth_from_jsonl(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("truth: not JSON: ") + e.what());
  }
  return truth_from_json(j);
}

std::vector<FrameTruth> read_truth_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<FrameTruth> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    try {
      out.push_back(truth_from_jsonl(line));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace vg::synth
