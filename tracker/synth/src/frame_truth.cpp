#include "vg/synth/frame_truth.hpp"

#include <algorithm>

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

}  // namespace vg::synth
