#include "vg/record/jsonl_codec.hpp"

#include <string>

#include "json_fields.hpp"
#include "observation_jsonl.hpp"

namespace vg::record {

using detail::Fields;
using detail::put_header;
using detail::type_name;
using nlohmann::json;

JsonlError::JsonlError(std::size_t line, std::string field, std::string reason, std::string source)
    : std::runtime_error((source.empty() ? std::string() : source + ": ") +
                         (line ? "line " + std::to_string(line) + ": " : std::string()) +
                         (field.empty() ? std::string() : "\"" + field + "\": ") + reason),
      line_(line),
      field_(std::move(field)),
      reason_(std::move(reason)) {}

namespace {

// --- encoding ---------------------------------------------------------------------------

json encode(const Pose6Sample& s) {
  json j;
  put_header(j, "pose6", s.header);
  j["state"] = to_string(s.state);
  if (s.position_m) j["position_m"] = *s.position_m;
  if (s.quaternion_wxyz) j["quaternion_wxyz"] = *s.quaternion_wxyz;
  if (s.euler_deg) j["euler_deg"] = *s.euler_deg;
  j["leds"] = s.leds;
  if (s.reproj_px) j["reproj_px"] = *s.reproj_px;
  return j;
}

json encode(const Pose4Sample& s) {
  json j;
  put_header(j, "pose4", s.header);
  j["state"] = to_string(s.state);
  if (s.position_m) j["position_m"] = *s.position_m;
  if (s.roll_deg) j["roll_deg"] = *s.roll_deg;
  j["leds"] = s.leds;
  return j;
}

json encode(const TriggerSample& s) {
  json j;
  put_header(j, "trigger", s.header);
  j["pressed"] = s.pressed;
  return j;
}

json encode(const CursorSample& s) {
  json j;
  put_header(j, "cursor", s.header);
  j["visible"] = s.visible;
  if (s.screen_px) j["screen_px"] = *s.screen_px;
  if (s.normalised) j["normalised"] = *s.normalised;
  return j;
}

json encode(const ScreenSample& s) {
  json j;
  put_header(j, "screen", s.header, s.header.capture_ns != 0);
  j["corners_px"] = s.corners_px;
  j["homography"] = s.homography;
  j["camera_size"] = {s.camera_width, s.camera_height};
  j["screen_size"] = {s.screen_width, s.screen_height};
  return j;
}

json encode(const Observation6Sample& s) { return detail::encode_observation6(s); }

json encode(const StatusSample& s) {
  json j;
  put_header(j, "status", s.header);
  j["state"] = to_string(s.state);
  j["frames_in"] = s.frames_in;
  j["frames_processed"] = s.frames_processed;
  j["capture_rate_hz"] = s.capture_rate_hz;
  j["algorithm_rate_hz"] = s.algorithm_rate_hz;
  j["processing_us"] = s.processing_us;
  j["latency_us"] = s.latency_us;
  j["message"] = s.message;
  return j;
}

Pose6Sample decode_pose6(Fields& f) {
  Pose6Sample s;
  s.header = f.header();
  s.state = f.state();
  s.position_m = f.opt_numbers<3>("position_m");
  s.quaternion_wxyz = f.opt_numbers<4>("quaternion_wxyz");
  s.euler_deg = f.opt_numbers<3>("euler_deg");
  s.leds = f.int_or("leds", 0);
  s.reproj_px = f.opt_number("reproj_px");
  return s;
}

Pose4Sample decode_pose4(Fields& f) {
  Pose4Sample s;
  s.header = f.header();
  s.state = f.state();
  s.position_m = f.opt_numbers<3>("position_m");
  s.roll_deg = f.opt_number("roll_deg");
  s.leds = f.int_or("leds", 0);
  return s;
}

TriggerSample decode_trigger(Fields& f) {
  TriggerSample s;
  s.header = f.header();
  s.pressed = f.boolean("pressed");
  return s;
}

CursorSample decode_cursor(Fields& f) {
  CursorSample s;
  s.header = f.header();
  s.visible = f.boolean("visible");
  s.screen_px = f.opt_numbers<2>("screen_px");
  s.normalised = f.opt_numbers<2>("normalised");
  return s;
}

std::array<int, 2> size_pair(Fields& f, const char* key, std::array<int, 2> fallback) {
  const json* v = f.find(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 2) f.fail(key, "expected [width, height]");
  return {f.small_int(key, (*v)[0]), f.small_int(key, (*v)[1])};
}

ScreenSample decode_screen(Fields& f) {
  ScreenSample s;
  s.header = f.header();
  const json& corners = f.need("corners_px");
  if (!corners.is_array() || corners.size() != 4) {
    f.fail("corners_px", "expected 4 corners [[u,v],[u,v],[u,v],[u,v]]");
  }
  for (std::size_t i = 0; i < 4; ++i) s.corners_px[i] = f.numbers<2>("corners_px", corners[i]);
  s.homography = f.numbers<9>("homography", f.need("homography"));
  const auto cam = size_pair(f, "camera_size", {0, 0});
  const auto scr = size_pair(f, "screen_size", {s.screen_width, s.screen_height});
  s.camera_width = cam[0];
  s.camera_height = cam[1];
  s.screen_width = scr[0];
  s.screen_height = scr[1];
  return s;
}

StatusSample decode_status(Fields& f) {
  StatusSample s;
  s.header = f.header();
  s.state = f.state();
  s.frames_in = f.uint64("frames_in");
  s.frames_processed = f.uint64("frames_processed");
  s.capture_rate_hz = f.number("capture_rate_hz");
  s.algorithm_rate_hz = f.number("algorithm_rate_hz");
  s.processing_us = f.number("processing_us");
  s.latency_us = f.number("latency_us");
  s.message = f.find("message") ? f.string("message") : std::string();
  return s;
}

}  // namespace

json to_json_object(const Sample& sample) {
  try {
    validate(sample);
  } catch (const InvalidSample& e) {
    throw JsonlError(0, e.field(),
                     std::string("cannot record ") + topic_of(sample) + " sample: " + e.reason());
  }
  return std::visit([](const auto& s) { return encode(s); }, sample);
}

std::string to_jsonl(const Sample& sample) { return to_json_object(sample).dump(); }

Sample from_json_object(const json& object, std::size_t line_number, UnknownKeys unknown) {
  if (!object.is_object()) {
    throw JsonlError(line_number, "",
                     std::string("expected a JSON object, got ") + type_name(object));
  }
  Fields f(object, line_number);
  const std::string topic = f.string("topic");
  Sample sample;
  if (topic == "pose6") {
    sample = decode_pose6(f);
  } else if (topic == "pose4") {
    sample = decode_pose4(f);
  } else if (topic == "trigger") {
    sample = decode_trigger(f);
  } else if (topic == "cursor") {
    sample = decode_cursor(f);
  } else if (topic == "screen") {
    sample = decode_screen(f);
  } else if (topic == "status") {
    sample = decode_status(f);
  } else if (topic == "observation6") {
    sample = detail::decode_observation6(f);
  } else {
    f.fail("topic", "unknown topic \"" + topic +
                        "\" (pose6, pose4, trigger, cursor, screen, status or observation6)");
  }
  if (unknown == UnknownKeys::Reject) f.reject_unknown();
  try {
    validate(sample);
  } catch (const InvalidSample& e) {
    throw JsonlError(line_number, e.field(), e.reason() + " in " + topic + " sample");
  }
  return sample;
}

Sample from_jsonl(std::string_view line, std::size_t line_number) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw JsonlError(line_number, "", std::string("not valid JSON: ") + e.what());
  }
  return from_json_object(j, line_number);
}

}  // namespace vg::record
