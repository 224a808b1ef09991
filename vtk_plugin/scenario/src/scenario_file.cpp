#include "scenario_file.hpp"

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/scene/json_file.hpp"

namespace vg::scenario {

namespace {

using scene::JsonFile;
using scene::JsonValue;

constexpr std::int64_t kFrameNs = 16'666'667;  // 60 Hz when an entry gives no stamp

std::string where(const JsonValue& v) {
  return v.file().name() + ":" + std::to_string(v.file().position(v.pointer()).first);
}

Check parse_check(const JsonValue& v, const JsonFile& file) {
  v.require_object();
  if (v.json().size() != 1) v.fail("a check is an object with exactly one key (its kind)");
  const std::string kind = v.json().begin().key();
  const JsonValue body = v[kind];
  Check c;
  c.where = where(v);
  using K = Check::Kind;
  if (kind == "object_at") {
    body.allow_only({"object", "position_m", "tolerance_m", "rotation_deg", "tolerance_deg"});
    c.kind = K::ObjectAt;
    c.object = body["object"].string();
    c.position_m = body["position_m"].numbers<3>();
    c.tolerance_m = body.positive_or("tolerance_m", c.tolerance_m);
    if (body.has("rotation_deg")) c.rotation_deg = body["rotation_deg"].numbers<3>();
    c.tolerance_deg = body.positive_or("tolerance_deg", c.tolerance_deg);
  } else if (kind == "selected" || kind == "hovered" || kind == "grabbed") {
    c.kind = kind == "selected" ? K::Selected : kind == "hovered" ? K::Hovered : K::Grabbed;
    c.object = body.json().is_null() ? std::string() : body.string();
  } else if (kind == "camera_moved") {
    body.allow_only({"min_m"});
    c.kind = K::CameraMoved;
    c.distance_m = body["min_m"].positive();
  } else if (kind == "camera_still") {
    body.allow_only({"max_m"});
    c.kind = K::CameraStill;
    c.distance_m = body["max_m"].number();
  } else if (kind == "role_state") {
    body.allow_only({"role", "state"});
    c.kind = K::RoleState;
    c.role = body["role"].string();
    c.state = body["state"].string();
  } else if (kind == "dropped") {
    body.allow_only({"min", "max"});
    c.kind = K::Dropped;
    c.min = static_cast<std::uint64_t>(body.number_or("min", 0));
    c.max = body.has("max") ? static_cast<std::uint64_t>(body["max"].number()) : c.max;
  } else if (kind == "calibration_image") {
    c.kind = K::CalibrationImage;
    c.shown = body.boolean();
  } else if (kind == "status_contains") {
    c.kind = K::StatusContains;
    c.text = body.string();
  } else if (kind == "screenshot") {
    body.allow_only({"reference", "max_mean_error", "max_bad_fraction"});
    c.kind = K::Screenshot;
    c.reference = file.directory() / body["reference"].string();
    c.max_mean_error = body.positive_or("max_mean_error", c.max_mean_error);
    c.max_bad_fraction = body.number_or("max_bad_fraction", c.max_bad_fraction);
  } else {
    v.fail("unknown check \"" + kind +
           "\" (object_at, selected, hovered, grabbed, camera_moved, camera_still, role_state, "
           "dropped, calibration_image, status_contains, screenshot)");
  }
  return c;
}

// Keys the scenario adds to a record line: how often to repeat it and how it changes.
constexpr const char* kRepeatKeys[] = {"repeat", "position_step_m", "screen_step_px"};

record::Sample decode(const JsonValue& v, nlohmann::json object) {
  for (const char* k : kRepeatKeys) object.erase(k);
  try {
    return record::from_json_object(object, 0, record::UnknownKeys::Reject);
  } catch (const record::JsonlError& e) {
    const JsonValue at = e.field().empty() || !v.has(e.field()) ? v : v[e.field()];
    at.fail("bad sample: " + std::string(e.what()));
  }
}

void add_samples(const JsonValue& v, std::int64_t& frame, std::vector<Step>& steps) {
  const int repeat = v.has("repeat") ? static_cast<int>(v["repeat"].positive()) : 1;
  const auto position_step = v.numbers_or<3>("position_step_m", {0, 0, 0});
  const auto screen_step = v.numbers_or<2>("screen_step_px", {0, 0});
  nlohmann::json object = v.json();
  for (int i = 0; i < repeat; ++i) {
    const std::int64_t f =
        (object.contains("frame") && i == 0) ? object["frame"].get<std::int64_t>() : frame + 1;
    object["frame"] = f;
    if (!v.has("stamp_ns") || i > 0) object["stamp_ns"] = f * kFrameNs;
    if (i > 0) {
      if (object.contains("position_m") && object["position_m"].is_array()) {
        for (std::size_t k = 0; k < 3; ++k)
          object["position_m"][k] = object["position_m"][k].get<double>() + position_step[k];
      }
      if (object.contains("screen_px") && object["screen_px"].is_array()) {
        for (std::size_t k = 0; k < 2; ++k)
          object["screen_px"][k] = object["screen_px"][k].get<double>() + screen_step[k];
      }
    }
    frame = f;
    steps.push_back(SampleStep{decode(v, object)});
  }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  const JsonFile file = JsonFile::load(path);
  const JsonValue root(file);
  root.allow_only({"name", "description", "scene", "window", "timeline", "checks"});
  Scenario s;
  s.file = path;
  s.name = root.string_or("name", path.stem().string());
  s.scene = file.directory() / root["scene"].string();
  if (root.has("window")) {
    const auto w = root["window"].numbers<2>();
    if (w[0] < 64 || w[1] < 64 || w[0] > 2048 || w[1] > 2048) {
      root["window"].fail("window size is 64..2048 pixels");
    }
    s.window_width = static_cast<int>(w[0]);
    s.window_height = static_cast<int>(w[1]);
  }
  std::int64_t frame = -1;
  const JsonValue timeline = root["timeline"];
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const JsonValue e = timeline.at(i);
    e.require_object();
    if (e.has("topic")) {
      add_samples(e, frame, s.steps);
    } else if (e.has("wait_s")) {
      e.allow_only({"wait_s"});
      s.steps.push_back(WaitStep{e["wait_s"].number()});
    } else if (e.has("check")) {
      e.allow_only({"check"});
      s.steps.push_back(CheckStep{parse_check(e["check"], file)});
    } else if (e.has("tracker")) {
      e.allow_only({"tracker"});
      const std::string what = e["tracker"].string();
      if (what == "disconnect") {
        s.steps.push_back(DisconnectStep{});
      } else if (what == "reconnect") {
        s.steps.push_back(ReconnectStep{});
      } else {
        e["tracker"].fail("\"tracker\" is \"disconnect\" or \"reconnect\"");
      }
    } else if (e.has("inject")) {
      e.allow_only({"inject", "device"});
      if (e["inject"].string() != "nan_pose6")
        e["inject"].fail("the only injection is \"nan_pose6\"");
      s.steps.push_back(InjectNanStep{e["device"].string(), ++frame});
    } else if (e.has("record")) {
      e.allow_only({"record"});
      const auto jsonl = file.directory() / e["record"].string();
      try {
        for (auto& sample : record::JsonlReader::read_all(jsonl)) {
          s.steps.push_back(SampleStep{std::move(sample)});
        }
      } catch (const std::exception& ex) {
        e["record"].fail(ex.what());
      }
    } else {
      e.fail(
          "a timeline entry is a record line (with \"topic\"), {\"wait_s\"}, {\"check\"}, "
          "{\"inject\"}, {\"tracker\"} or {\"record\"}");
    }
  }
  if (root.has("checks")) {
    const JsonValue checks = root["checks"];
    for (std::size_t i = 0; i < checks.size(); ++i) {
      s.steps.push_back(CheckStep{parse_check(checks.at(i), file)});
    }
  }
  return s;
}

}  // namespace vg::scenario
