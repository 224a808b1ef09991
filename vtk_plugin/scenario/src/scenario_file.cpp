#include "scenario_file.hpp"

#include <cmath>
#include <sstream>
#include <system_error>

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/scene/json_file.hpp"

namespace vg::scenario {

namespace {

using scene::JsonFile;
using scene::JsonValue;

constexpr std::int64_t kFrameNs = 16'666'667;  // 60 Hz when an entry gives no stamp

// What the timeline has used of the scenario's limits so far.
struct Budget {
  std::size_t samples{0};
  double wait_s{0};
};

std::string text_of(double x) {
  std::ostringstream o;
  o.precision(15);
  o << x;
  return o.str();
}

// A whole number in [low, high].
double whole_number(const JsonValue& v, double low, double high, const std::string& what) {
  const double x = v.number();
  if (x != std::floor(x) || x < low || x > high) {
    v.fail(what + " is a whole number in [" + text_of(low) + ", " + text_of(high) + "], got " +
           text_of(x));
  }
  return x;
}

void count_sample(const JsonValue& at, Budget& budget) {
  if (++budget.samples > limits::kSamples) {
    at.fail("a scenario has at most " + std::to_string(limits::kSamples) +
            " samples (repeats and recorded samples included)");
  }
}

std::string where(const JsonValue& v) {
  return v.file().name() + ":" + std::to_string(v.file().position(v.pointer()).first);
}

// "dropped": {"min": N, "max": M}, whole numbers of samples.
void parse_dropped(const JsonValue& body, Check& c) {
  body.allow_only({"min", "max"});
  c.kind = Check::Kind::Dropped;
  constexpr double kMaxCount = 9007199254740992.0;  // 2^53: every whole double below is exact
  if (body.has("min")) {
    c.min = static_cast<std::uint64_t>(whole_number(body["min"], 0, kMaxCount, "min"));
  }
  if (body.has("max")) {
    c.max = static_cast<std::uint64_t>(whole_number(body["max"], 0, kMaxCount, "max"));
  }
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
    parse_dropped(body, c);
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

void add_samples(const JsonValue& v, std::int64_t& frame, std::vector<Step>& steps,
                 Budget& budget) {
  const auto repeat =
      v.has("repeat")
          ? static_cast<std::int64_t>(whole_number(v["repeat"], 1, limits::kRepeat, "repeat"))
          : std::int64_t{1};
  const auto position_step = v.numbers_or<3>("position_step_m", {0, 0, 0});
  const auto screen_step = v.numbers_or<2>("screen_step_px", {0, 0});
  // frame * kFrameNs is the stamp and stays within int64.
  constexpr double kMaxFrame = 500'000'000'000.0;
  const auto first_frame =
      v.has("frame") ? static_cast<std::int64_t>(whole_number(v["frame"], 0, kMaxFrame, "frame"))
                     : std::int64_t{0};
  nlohmann::json object = v.json();
  for (std::int64_t i = 0; i < repeat; ++i) {
    count_sample(v, budget);
    const std::int64_t f = (v.has("frame") && i == 0) ? first_frame : frame + 1;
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

// A wait of wait_s seconds: [0, kWaitS], and all waits together at most kTotalWaitS.
WaitStep parse_wait(const JsonValue& v, Budget& budget) {
  const double seconds = v.number();
  if (seconds < 0 || seconds > limits::kWaitS) {
    v.fail("wait_s is in [0, " + text_of(limits::kWaitS) + "] seconds, got " + text_of(seconds));
  }
  budget.wait_s += seconds;
  if (budget.wait_s > limits::kTotalWaitS) {
    v.fail("the scenario's waits add up to more than " + text_of(limits::kTotalWaitS) + " s");
  }
  return WaitStep{seconds};
}

// A recorded JSONL session: a regular file of at most kRecordBytes, read one sample at a time
// so that the sample limit stops it.
void add_record(const JsonValue& v, const JsonFile& file, std::vector<Step>& steps,
                Budget& budget) {
  const auto jsonl = file.directory() / v.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(jsonl, ec)) {
    v.fail("the record is not a regular file: " + jsonl.string());
  }
  const std::uintmax_t bytes = std::filesystem::file_size(jsonl, ec);
  if (ec || bytes > limits::kRecordBytes) {
    v.fail("the record " + jsonl.string() + " is " + std::to_string(bytes) + " bytes, more than " +
           std::to_string(limits::kRecordBytes >> 20) + " MiB");
  }
  try {
    record::JsonlReader reader(jsonl);
    while (auto sample = reader.next()) {
      count_sample(v, budget);
      steps.push_back(SampleStep{std::move(*sample)});
    }
  } catch (const scene::JsonFileError&) {
    throw;
  } catch (const std::exception& ex) {
    v.fail(ex.what());
  }
}

void add_tracker(const JsonValue& v, std::vector<Step>& steps) {
  const std::string what = v.string();
  if (what == "disconnect") {
    steps.push_back(DisconnectStep{});
  } else if (what == "reconnect") {
    steps.push_back(ReconnectStep{});
  } else {
    v.fail("\"tracker\" is \"disconnect\" or \"reconnect\"");
  }
}

void add_entry(const JsonValue& e, const JsonFile& file, std::int64_t& frame, Budget& budget,
               std::vector<Step>& steps) {
  e.require_object();
  if (e.has("topic")) {
    add_samples(e, frame, steps, budget);
  } else if (e.has("wait_s")) {
    e.allow_only({"wait_s"});
    steps.push_back(parse_wait(e["wait_s"], budget));
  } else if (e.has("check")) {
    e.allow_only({"check"});
    steps.push_back(CheckStep{parse_check(e["check"], file)});
  } else if (e.has("tracker")) {
    e.allow_only({"tracker"});
    add_tracker(e["tracker"], steps);
  } else if (e.has("inject")) {
    e.allow_only({"inject", "device"});
    if (e["inject"].string() != "nan_pose6")
      e["inject"].fail("the only injection is \"nan_pose6\"");
    count_sample(e, budget);
    steps.push_back(InjectNanStep{e["device"].string(), ++frame});
  } else if (e.has("record")) {
    e.allow_only({"record"});
    add_record(e["record"], file, steps, budget);
  } else {
    e.fail(
        "a timeline entry is a record line (with \"topic\"), {\"wait_s\"}, {\"check\"}, "
        "{\"inject\"}, {\"tracker\"} or {\"record\"}");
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
  Budget budget;
  const JsonValue timeline = root["timeline"];
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    add_entry(timeline.at(i), file, frame, budget, s.steps);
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
