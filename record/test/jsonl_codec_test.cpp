#include "vg/record/jsonl_codec.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace vg::record {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

SampleHeader header(const char* device, std::int64_t frame) {
  return SampleHeader{device, frame, 1'000'000 + frame, 2'000'000 + frame};
}

Pose6Sample tracking_pose6() {
  Pose6Sample s;
  s.header = header("mouse6d", 12);
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.01, -0.02, 0.3};
  s.quaternion_wxyz = std::array<double, 4>{std::sqrt(0.5), std::sqrt(0.5), 0.0, 0.0};
  s.euler_deg = std::array<double, 3>{90.0, 0.0, 0.0};
  s.leds = 5;
  s.reproj_px = 0.08;
  return s;
}

template <class T>
T round_trip(const T& s) {
  const Sample back = from_jsonl(to_jsonl(s), 1);
  EXPECT_TRUE(std::holds_alternative<T>(back));
  return std::get<T>(back);
}

TEST(JsonlCodec, Pose6TrackingRoundTripsExactly) {
  const Pose6Sample s = tracking_pose6();
  const Pose6Sample b = round_trip(s);
  EXPECT_EQ(b.header.device, "mouse6d");
  EXPECT_EQ(b.header.frame, 12);
  EXPECT_EQ(b.header.capture_ns, s.header.capture_ns);
  EXPECT_EQ(b.header.publish_ns, s.header.publish_ns);
  EXPECT_EQ(b.state, TrackingState::Tracking);
  EXPECT_EQ(b.position_m, s.position_m);  // shortest round-trip doubles: exact
  EXPECT_EQ(b.quaternion_wxyz, s.quaternion_wxyz);
  EXPECT_EQ(b.euler_deg, s.euler_deg);
  EXPECT_EQ(b.leds, 5);
  EXPECT_EQ(b.reproj_px, s.reproj_px);
}

TEST(JsonlCodec, Pose6LineHasTheDesignKeys) {
  const auto j = nlohmann::json::parse(to_jsonl(tracking_pose6()));
  EXPECT_EQ(j["topic"], "pose6");
  EXPECT_EQ(j["frame"], 12);
  EXPECT_EQ(j["stamp_ns"], 1'000'012);
  EXPECT_EQ(j["publish_ns"], 2'000'012);
  EXPECT_EQ(j["device"], "mouse6d");
  EXPECT_EQ(j["state"], "tracking");
  EXPECT_EQ(j["position_m"].size(), 3u);
  EXPECT_EQ(j["quaternion_wxyz"].size(), 4u);
  EXPECT_EQ(j["euler_deg"].size(), 3u);
  EXPECT_EQ(j["leds"], 5);
  EXPECT_DOUBLE_EQ(j["reproj_px"].get<double>(), 0.08);
  EXPECT_EQ(to_jsonl(tracking_pose6()).find('\n'), std::string::npos);
}

TEST(JsonlCodec, LostPoseOmitsPoseFieldsAndReadsBackEmpty) {
  Pose6Sample s;
  s.header = header("mouse6d", 3);
  s.state = TrackingState::Lost;
  const std::string line = to_jsonl(s);
  EXPECT_EQ(line.find("position_m"), std::string::npos);
  EXPECT_EQ(line.find("quaternion"), std::string::npos);
  const Pose6Sample b = round_trip(s);
  EXPECT_EQ(b.state, TrackingState::Lost);
  EXPECT_FALSE(b.position_m);
  EXPECT_FALSE(b.quaternion_wxyz);
  EXPECT_FALSE(b.euler_deg);
  EXPECT_FALSE(b.reproj_px);
}

TEST(JsonlCodec, LostPoseWithNullFieldsIsAccepted) {
  const Sample s =
      from_jsonl(R"({"topic":"pose4","frame":2,"stamp_ns":5,"device":"mouse4d","state":"lost",)"
                 R"("position_m":null,"roll_deg":null})");
  const auto& p = std::get<Pose4Sample>(s);
  EXPECT_EQ(p.state, TrackingState::Lost);
  EXPECT_FALSE(p.position_m);
  EXPECT_FALSE(p.roll_deg);
}

TEST(JsonlCodec, DesignExampleLinesParse) {
  const char* lines[] = {
      R"({"topic":"pose4","frame":12,"stamp_ns":100,"device":"mouse4d","state":"tracking","position_m":[0.1,0.2,1.0],"roll_deg":12.5})",
      R"({"topic":"trigger","frame":40,"stamp_ns":100,"device":"mouse6d","pressed":true})",
      R"({"topic":"cursor","frame":12,"stamp_ns":100,"device":"laser","visible":true,"screen_px":[512.5,384.5]})",
      R"({"topic":"screen","frame":9,"device":"laser","corners_px":[[10,20],[600,22],[610,470],[12,460]],"homography":[1,0,0,0,1,0,0,0,1]})",
  };
  const Sample a = from_jsonl(lines[0]);
  EXPECT_DOUBLE_EQ(*std::get<Pose4Sample>(a).roll_deg, 12.5);
  EXPECT_TRUE(std::get<TriggerSample>(from_jsonl(lines[1])).pressed);
  EXPECT_DOUBLE_EQ((*std::get<CursorSample>(from_jsonl(lines[2])).screen_px)[0], 512.5);
  const auto screen = std::get<ScreenSample>(from_jsonl(lines[3]));
  EXPECT_DOUBLE_EQ(screen.corners_px[2][0], 610);
  EXPECT_EQ(screen.screen_width, 1024);  // the XGA default when screen_size is absent
  EXPECT_EQ(screen.header.capture_ns, 0);
}

TEST(JsonlCodec, EveryTopicRoundTrips) {
  TriggerSample t{header("mouse6d", 40), true};
  EXPECT_TRUE(round_trip(t).pressed);

  CursorSample c{header("laser", 7), true, std::array<double, 2>{100.25, 700.75},
                 std::array<double, 2>{100.25 / 1024, 700.75 / 768}};
  EXPECT_EQ(round_trip(c).screen_px, c.screen_px);
  EXPECT_EQ(round_trip(c).normalised, c.normalised);
  CursorSample hidden{header("laser", 8), false, std::nullopt, std::nullopt};
  EXPECT_FALSE(round_trip(hidden).screen_px);

  ScreenSample sc;
  sc.header = header("laser", 9);
  sc.corners_px = {{{10, 20}, {600, 22}, {610, 470}, {12, 460}}};
  sc.homography = {1.5, 0.1, -3, 0.01, 1.6, -4, 1e-5, 2e-5, 1};
  sc.camera_width = 640;
  sc.camera_height = 480;
  sc.screen_width = 1280;
  sc.screen_height = 800;
  const ScreenSample scb = round_trip(sc);
  EXPECT_EQ(scb.corners_px, sc.corners_px);
  EXPECT_EQ(scb.homography, sc.homography);
  EXPECT_EQ(scb.camera_width, 640);
  EXPECT_EQ(scb.screen_height, 800);
  EXPECT_EQ(scb.header.capture_ns, sc.header.capture_ns);

  StatusSample st;
  st.header = header("mouse6d", 100);
  st.state = TrackingState::Tracking;
  st.frames_in = 101;
  st.frames_processed = 100;
  st.capture_rate_hz = 60;
  st.algorithm_rate_hz = 900.5;
  st.processing_us = 1100;
  st.latency_us = 3000;
  st.message = "ok";
  const StatusSample stb = round_trip(st);
  EXPECT_EQ(stb.frames_in, 101u);
  EXPECT_EQ(stb.algorithm_rate_hz, 900.5);
  EXPECT_EQ(stb.message, "ok");

  Pose4Sample p4;
  p4.header = header("mouse4d", 1);
  p4.state = TrackingState::Tracking;
  p4.position_m = std::array<double, 3>{0, 0, 1};
  p4.roll_deg = -179.5;
  p4.leds = 2;
  EXPECT_EQ(round_trip(p4).roll_deg, -179.5);
  EXPECT_EQ(round_trip(p4).leds, 2);
}

TEST(JsonlCodec, CaptureNsIsAnAliasOfStampNs) {
  const auto s = std::get<TriggerSample>(
      from_jsonl(R"({"topic":"trigger","frame":1,"capture_ns":77,"device":"d","pressed":false})"));
  EXPECT_EQ(s.header.capture_ns, 77);
  EXPECT_THROW(
      from_jsonl(
          R"({"topic":"trigger","frame":1,"capture_ns":77,"stamp_ns":78,"device":"d","pressed":false})"),
      JsonlError);
}

void expect_error(const std::string& line, const std::string& field, const std::string& text) {
  try {
    from_jsonl(line, 17);
    ADD_FAILURE() << "accepted: " << line;
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.line(), 17u) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_THAT(e.what(), AllOf(HasSubstr("line 17"), HasSubstr(text))) << line;
  }
}

TEST(JsonlCodec, MalformedLinesNameLineFieldAndProblem) {
  expect_error("{\"topic\":\"pose6\",", "", "not valid JSON");
  expect_error("[1,2]", "", "expected a JSON object");
  expect_error(R"({"frame":1})", "topic", "missing");
  expect_error(R"({"topic":"pose7","frame":1,"device":"d"})", "topic", "unknown topic \"pose7\"");
  expect_error(R"({"topic":"trigger","frame":"12","device":"d","pressed":true})", "frame",
               "expected an integer, got a string");
  expect_error(R"({"topic":"trigger","frame":1.5,"device":"d","pressed":true})", "frame",
               "expected an integer");
  expect_error(R"({"topic":"trigger","frame":1,"device":"d","pressed":1})", "pressed",
               "expected true or false");
  expect_error(R"({"topic":"trigger","frame":1,"device":"d","pressed":true,"presed":true})",
               "presed", "unknown key");
  expect_error(R"({"topic":"pose4","frame":1,"device":"d","state":"dancing"})", "state",
               "unknown state");
  expect_error(
      R"({"topic":"pose4","frame":1,"device":"d","state":"tracking","position_m":[0,0],"roll_deg":1})",
      "position_m", "expected an array of 3 numbers, got an array of 2");
  expect_error(R"({"topic":"pose4","frame":1,"device":"d","state":"tracking","roll_deg":1})",
               "position_m", "missing while tracking");
  expect_error(R"({"topic":"pose4","frame":1,"device":"d","state":"lost","position_m":[0,0,1]})",
               "position_m", "not tracking");
  expect_error(
      R"({"topic":"pose4","frame":1,"device":"d","state":"tracking","position_m":[0,0,1e9],"roll_deg":1})",
      "position_m", "absurd value");
  expect_error(
      R"({"topic":"pose6","frame":1,"device":"d","state":"tracking","position_m":[0,0,1],"quaternion_wxyz":[1,1,0,0],"euler_deg":[0,0,0]})",
      "quaternion_wxyz", "unit quaternion");
  expect_error(R"({"topic":"trigger","frame":-1,"device":"d","pressed":true})", "frame",
               "negative");
  expect_error(R"({"topic":"trigger","frame":1,"device":"","pressed":true})", "device", "empty");
}

TEST(JsonlCodec, NanAndInfinityAreRejected) {
  // JSON has no NaN literal; an overflowing number is the way an inf reaches us.
  EXPECT_THROW(from_jsonl(R"({"topic":"pose4","frame":1,"device":"d","state":"tracking",)"
                          R"("position_m":[NaN,0,1],"roll_deg":1})"),
               JsonlError);
  EXPECT_THROW(from_jsonl(R"({"topic":"pose4","frame":1,"device":"d","state":"tracking",)"
                          R"("position_m":[1e999,0,1],"roll_deg":1})"),
               JsonlError);
  Pose6Sample s = tracking_pose6();
  (*s.position_m)[1] = std::numeric_limits<double>::quiet_NaN();
  try {
    to_jsonl(s);
    ADD_FAILURE() << "NaN encoded";
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.field(), "position_m");
    EXPECT_THAT(e.what(), HasSubstr("not a finite number"));
  }
}

// A good status line with one key replaced by a raw JSON value (or removed when empty).
std::string status_line(const std::string& key = {}, const std::string& value = {}) {
  auto j = nlohmann::json::parse(
      R"({"topic":"status","frame":100,"stamp_ns":5000,"device":"mouse6d","state":"tracking",)"
      R"("frames_in":101,"frames_processed":100,"capture_rate_hz":60.0,)"
      R"("algorithm_rate_hz":250.5,"processing_us":3992.0,"latency_us":9000.0,"message":"ok"})");
  if (!key.empty()) {
    if (value.empty()) {
      j.erase(key);
    } else {
      j[key] = nlohmann::json::parse(value);
    }
  }
  return j.dump();
}

TEST(JsonlCodec, StatusLineReadsBackAsAStatusSample) {
  const auto s = std::get<StatusSample>(from_jsonl(status_line(), 4));
  EXPECT_EQ(s.header.device, "mouse6d");
  EXPECT_EQ(s.header.frame, 100);
  EXPECT_EQ(s.header.capture_ns, 5000);
  EXPECT_EQ(s.state, TrackingState::Tracking);
  EXPECT_EQ(s.frames_in, 101u);
  EXPECT_EQ(s.frames_processed, 100u);
  EXPECT_EQ(s.algorithm_rate_hz, 250.5);
  EXPECT_EQ(s.latency_us, 9000.0);
  EXPECT_EQ(s.message, "ok");
  // The message is optional on input (empty), always written on output.
  EXPECT_EQ(std::get<StatusSample>(from_jsonl(status_line("message"))).message, "");
  EXPECT_EQ(nlohmann::json::parse(to_jsonl(s)), nlohmann::json::parse(status_line()));
}

TEST(JsonlCodec, BadStatusLinesNameLineFieldAndProblem) {
  // Wrong types.
  expect_error(status_line("frames_in", R"("101")"), "frames_in",
               "expected an integer, got a string");
  expect_error(status_line("frames_processed", "1.5"), "frames_processed",
               "expected an integer, got a real number");
  expect_error(status_line("latency_us", "true"), "latency_us", "expected a number, got a boolean");
  expect_error(status_line("capture_rate_hz", "[60]"), "capture_rate_hz",
               "expected a number, got an array");
  expect_error(status_line("message", "7"), "message", "expected a string, got an integer");
  expect_error(status_line("state", R"("running")"), "state", "unknown state \"running\"");
  // Missing.
  expect_error(status_line("algorithm_rate_hz"), "algorithm_rate_hz", "missing");
  expect_error(status_line("frames_in"), "frames_in", "missing");
  // Out of range.
  expect_error(status_line("frames_in", "-1"), "frames_in", "negative");
  expect_error(status_line("processing_us", "-3.5"), "processing_us", "negative");
  expect_error(status_line("capture_rate_hz", "1e13"), "capture_rate_hz", "absurd value");
  expect_error(status_line("frame", "-2"), "frame", "negative frame index");
  expect_error(status_line("message", "\"" + std::string(300, 'x') + "\""), "message",
               "longer than 256 characters");
  expect_error(status_line("latency", "1"), "latency", "unknown key");
  // NaN and inf: no JSON literal for them, an overflowing number is how an inf arrives.
  std::string nan_line = status_line();
  nan_line.replace(nan_line.find("9000.0"), 6, "NaN");
  expect_error(nan_line, "", "not valid JSON");
  std::string inf_line = status_line();
  inf_line.replace(inf_line.find("9000.0"), 6, "1e999");
  expect_error(inf_line, "", "not valid JSON");
}

TEST(JsonlCodec, StatusWithNaNOrNegativeFiguresIsNotRecorded) {
  StatusSample s = std::get<StatusSample>(from_jsonl(status_line()));
  s.algorithm_rate_hz = std::numeric_limits<double>::quiet_NaN();
  try {
    to_jsonl(s);
    ADD_FAILURE() << "NaN status encoded";
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.field(), "algorithm_rate_hz");
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("cannot record status sample"), HasSubstr("not a finite number")));
  }
  s.algorithm_rate_hz = std::numeric_limits<double>::infinity();
  EXPECT_THROW(to_jsonl(s), JsonlError);
  s.algorithm_rate_hz = 1;
  s.latency_us = -1;
  EXPECT_THROW(to_jsonl(s), JsonlError);
}

TEST(JsonlCodec, EmbeddedObjectsMayCarryForeignKeys) {
  auto j = nlohmann::json::parse(
      R"({"topic":"trigger","frame":1,"device":"d","pressed":true,"at_ms":250})");
  EXPECT_THROW(from_json_object(j), JsonlError);
  const Sample s = from_json_object(j, 3, UnknownKeys::Ignore);
  EXPECT_TRUE(std::get<TriggerSample>(s).pressed);
}

}  // namespace
}  // namespace vg::record
