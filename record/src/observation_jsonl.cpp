#include "observation_jsonl.hpp"

#include <string>

namespace vg::record::detail {

json encode_observation6(const Observation6Sample& s) {
  json j;
  put_header(j, "observation6", s.header);
  j["camera"] = s.camera;
  j["state"] = to_string(s.state);
  if (s.position_m) j["position_m"] = *s.position_m;
  if (s.quaternion_wxyz) j["quaternion_wxyz"] = *s.quaternion_wxyz;
  json points = json::array();
  for (const ObservedLed& p : s.points)
    points.push_back(
        {{"led", p.led}, {"model_m", p.model_m}, {"normalised", p.normalised}, {"sigma", p.sigma}});
  j["points"] = std::move(points);
  return j;
}

namespace {

ObservedLed decode_point(const Fields& f, const json& v) {
  if (!v.is_object())
    f.fail("points", std::string("expected an object per LED, got ") + type_name(v));
  ObservedLed p;
  std::size_t known = 0;
  const auto key = [&](const char* name) -> const json& {
    const auto it = v.find(name);
    if (it == v.end() || it->is_null())
      f.fail("points", std::string("an LED without \"") + name + "\"");
    ++known;
    return *it;
  };
  p.led = f.small_int("points", key("led"));
  p.model_m = f.numbers<3>("points", key("model_m"));
  p.normalised = f.numbers<2>("points", key("normalised"));
  p.sigma = f.number("points", key("sigma"));
  if (v.size() != known)
    f.fail("points", "an LED with a key other than led, model_m, normalised, sigma");
  return p;
}

}  // namespace

Observation6Sample decode_observation6(Fields& f) {
  Observation6Sample s;
  s.header = f.header();
  s.camera = f.string("camera");
  s.state = f.state();
  s.position_m = f.opt_numbers<3>("position_m");
  s.quaternion_wxyz = f.opt_numbers<4>("quaternion_wxyz");
  const json& points = f.need("points");
  if (!points.is_array())
    f.fail("points", std::string("expected an array, got ") + type_name(points));
  // Bounded before anything is allocated for them: validate() gives the reason.
  if (points.size() > kMaxObservedLeds)
    f.fail("points",
           std::to_string(points.size()) + " points, at most " + std::to_string(kMaxObservedLeds));
  s.points.reserve(points.size());
  for (const json& p : points) s.points.push_back(decode_point(f, p));
  return s;
}

}  // namespace vg::record::detail
