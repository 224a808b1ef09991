// observation6 samples: the JSONL round trip and the refusals of validate() and the codec.
#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/validate.hpp"

namespace vg::record {
namespace {

using ::testing::HasSubstr;

Observation6Sample tracking_observation() {
  Observation6Sample s;
  s.header = {"mouse6d", 12, 1'000'012, 2'000'012};
  s.camera = "cam-left";
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.01, -0.02, 0.3};
  s.quaternion_wxyz = std::array<double, 4>{std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
  const double model[5][2] = {
      {-0.04, -0.03}, {0.04, -0.03}, {0.04, 0.03}, {-0.04, 0.03}, {-0.025, -0.018}};
  for (int i = 0; i < 5; ++i)
    s.points.push_back({i + 1,
                        {model[i][0], model[i][1], 0.0},
                        {0.1 * i - 0.2, 0.05 * i + 0.01},
                        1.0 / 3.0 * 1e-4});
  return s;
}

Observation6Sample round_trip(const Observation6Sample& s) {
  const Sample back = from_jsonl(to_jsonl(s), 1);
  EXPECT_TRUE(std::holds_alternative<Observation6Sample>(back));
  return std::get<Observation6Sample>(back);
}

void expect_same_points(const std::vector<ObservedLed>& a, const std::vector<ObservedLed>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].led, b[i].led);
    EXPECT_EQ(a[i].model_m, b[i].model_m);  // shortest round-trip doubles: exact
    EXPECT_EQ(a[i].normalised, b[i].normalised);
    EXPECT_EQ(a[i].sigma, b[i].sigma);
  }
}

TEST(Observation6, TrackingRoundTripsExactly) {
  const Observation6Sample s = tracking_observation();
  const Observation6Sample b = round_trip(s);
  EXPECT_EQ(b.header.device, "mouse6d");
  EXPECT_EQ(b.header.frame, 12);
  EXPECT_EQ(b.header.capture_ns, 1'000'012);
  EXPECT_EQ(b.header.publish_ns, 2'000'012);
  EXPECT_EQ(b.camera, "cam-left");
  EXPECT_EQ(b.state, TrackingState::Tracking);
  EXPECT_EQ(b.position_m, s.position_m);
  EXPECT_EQ(b.quaternion_wxyz, s.quaternion_wxyz);
  expect_same_points(b.points, s.points);
}

TEST(Observation6, LostRoundTripsWithItsPointsAndNoPose) {
  Observation6Sample s = tracking_observation();
  s.state = TrackingState::Lost;
  s.position_m.reset();
  s.quaternion_wxyz.reset();
  s.points.resize(3);  // too few for a pose, still what the camera saw
  const Observation6Sample b = round_trip(s);
  EXPECT_EQ(b.state, TrackingState::Lost);
  EXPECT_FALSE(b.position_m);
  EXPECT_FALSE(b.quaternion_wxyz);
  expect_same_points(b.points, s.points);
}

TEST(Observation6, LineHasTheDocumentedKeys) {
  const auto j = nlohmann::json::parse(to_jsonl(tracking_observation()));
  EXPECT_EQ(j["topic"], "observation6");
  EXPECT_EQ(j["device"], "mouse6d");
  EXPECT_EQ(j["camera"], "cam-left");
  EXPECT_EQ(j["state"], "tracking");
  EXPECT_EQ(j["stamp_ns"], 1'000'012);
  ASSERT_EQ(j["points"].size(), 5u);
  EXPECT_EQ(j["points"][0]["led"], 1);
  EXPECT_EQ(j["points"][0]["model_m"].size(), 3u);
  EXPECT_EQ(j["points"][0]["normalised"].size(), 2u);
  EXPECT_TRUE(j["points"][0]["sigma"].is_number());
  EXPECT_EQ(j.size(), 10u);  // topic frame stamp_ns publish_ns device camera state pose x2 points
}

// The field validate() names for a broken sample.
std::string refused_field(const Observation6Sample& s) {
  try {
    validate(s);
  } catch (const InvalidSample& e) {
    return e.field() + ": " + e.reason();
  }
  return "accepted";
}

TEST(Observation6, ValidateRefusesBrokenSamples) {
  auto s = tracking_observation();
  s.camera.clear();
  EXPECT_EQ(refused_field(s), "camera: empty camera id");
  s.camera = std::string(65, 'c');
  EXPECT_THAT(refused_field(s), HasSubstr("camera: camera id longer than 64"));
  s.camera = "cam\x1b[2J";
  EXPECT_THAT(refused_field(s), HasSubstr("camera: a control character (U+001B)"));
  s.camera = "cam\xff";
  EXPECT_EQ(refused_field(s), "camera: not UTF-8 text");

  s = tracking_observation();
  s.points.resize(17, s.points.back());
  EXPECT_EQ(refused_field(s), "points: 17 points, at most 16");
  s = tracking_observation();
  s.points[2].led = s.points[1].led;
  EXPECT_EQ(refused_field(s), "points: LED 2 twice");
  s = tracking_observation();
  s.points[0].led = 64;
  EXPECT_EQ(refused_field(s), "points: LED index not in 0..63");
  s = tracking_observation();
  s.points[0].sigma = 0;
  EXPECT_EQ(refused_field(s), "points: sigma not in (0, 1] (normalised units)");
  s.points[0].sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused_field(s), "points: sigma not in (0, 1] (normalised units)");
  s = tracking_observation();
  s.points[3].normalised[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refused_field(s), "points: not a finite number");
  s = tracking_observation();
  s.points[3].model_m[0] = 11.0;
  EXPECT_THAT(refused_field(s), HasSubstr("points: absurd value 11.0"));
}

TEST(Observation6, ValidateHoldsTheStateAndPoseContract) {
  auto s = tracking_observation();
  s.position_m.reset();
  EXPECT_EQ(refused_field(s), "position_m: missing while tracking");
  s = tracking_observation();
  s.quaternion_wxyz = std::array<double, 4>{1, 1, 0, 0};
  EXPECT_THAT(refused_field(s), HasSubstr("quaternion_wxyz: not a unit quaternion"));
  s = tracking_observation();
  s.points.resize(3);
  EXPECT_EQ(refused_field(s), "points: a single-view pose from 3 points (at least 4)");
  s = tracking_observation();
  s.state = TrackingState::Lost;
  EXPECT_EQ(refused_field(s), "position_m: a pose field on a sample that is not tracking");
}

std::string decode_error(const std::string& line) {
  try {
    (void)from_jsonl(line, 7);
  } catch (const JsonlError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Observation6, DecoderNamesTheLineAndTheKey) {
  const std::string head =
      R"({"topic":"observation6","device":"m","camera":"c","frame":1,"state":"lost",)";
  EXPECT_EQ(decode_error(head + R"("points":[]})"), "accepted");
  EXPECT_EQ(decode_error(head + "\"points\":{}}"),
            "line 7: \"points\": expected an array, got an object");
  EXPECT_EQ(decode_error(head + R"("points":[1]})"),
            "line 7: \"points\": expected an object per LED, got an integer");
  EXPECT_EQ(decode_error(head + R"("points":[{"led":0,"model_m":[0,0,0],"normalised":[0,0]}]})"),
            "line 7: \"points\": an LED without \"sigma\"");
  EXPECT_EQ(
      decode_error(head +
                   R"("points":[{"led":0,"model_m":[0,0,0],"normalised":[0,0],"sigma":1,"x":2}]})"),
      "line 7: \"points\": an LED with a key other than led, model_m, normalised, sigma");
  EXPECT_EQ(
      decode_error(head + R"("points":[{"led":0,"model_m":[0,0],"normalised":[0,0],"sigma":1}]})"),
      "line 7: \"points\": expected an array of 3 numbers, got an array of 2");
  std::string many = head + "\"points\":[";
  for (int i = 0; i < 17; ++i) many += std::string(i ? "," : "") + "{}";
  EXPECT_EQ(decode_error(many + "]}"), "line 7: \"points\": 17 points, at most 16");
  EXPECT_EQ(
      decode_error(R"({"topic":"observation6","device":"m","frame":1,"state":"lost","points":[]})"),
      "line 7: \"camera\": missing");
  EXPECT_EQ(decode_error(head + R"("points":[],"pose":1})"), "line 7: \"pose\": unknown key");
  EXPECT_EQ(decode_error(head +
                         R"("points":[{"led":3,"model_m":[0,0,0],"normalised":[0,0],"sigma":2}]})"),
            "line 7: \"points\": sigma not in (0, 1] (normalised units) in observation6 sample");
}

TEST(Observation6, EncoderRefusesWhatValidateRefuses) {
  auto s = tracking_observation();
  s.points[0].sigma = -1;
  try {
    (void)to_jsonl(s);
    FAIL() << "a negative sigma was recorded";
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.field(), "points");
    EXPECT_THAT(e.what(), HasSubstr("cannot record observation6 sample"));
  }
}

}  // namespace
}  // namespace vg::record
