#include "vg/record/validate.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace vg::record {
namespace {

Pose4Sample tracking_pose4() {
  Pose4Sample s;
  s.header = SampleHeader{"mouse4d", 1, 10, 20};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.0, 0.1, 1.0};
  s.roll_deg = 10.0;
  s.leds = 2;
  return s;
}

std::string field_of_failure(const Sample& s) {
  try {
    validate(s);
  } catch (const InvalidSample& e) {
    return e.field();
  }
  return "";
}

TEST(Validate, AcceptsAGoodSample) { EXPECT_NO_THROW(validate(Sample{tracking_pose4()})); }

TEST(Validate, RejectsInfinityNanAndAbsurdValues) {
  auto s = tracking_pose4();
  s.roll_deg = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_of_failure(s), "roll_deg");
  s = tracking_pose4();
  (*s.position_m)[2] = std::nan("");
  EXPECT_EQ(field_of_failure(s), "position_m");
  s = tracking_pose4();
  (*s.position_m)[0] = 1e4;
  EXPECT_EQ(field_of_failure(s), "position_m");
  s = tracking_pose4();
  s.leds = 1000;
  EXPECT_EQ(field_of_failure(s), "leds");
}

TEST(Validate, DeviceIdMustFitTheDdsKey) {
  auto s = tracking_pose4();
  s.header.device = std::string(kMaxDeviceIdLength, 'x');
  EXPECT_EQ(field_of_failure(s), "");
  s.header.device.push_back('x');
  EXPECT_EQ(field_of_failure(s), "device");
}

// A DDS peer's device id or status text that is not UTF-8 could not be written as a JSONL
// line (nlohmann::json refuses to dump it): it is refused as invalid, not thrown later.
TEST(Validate, TextMustBeUtf8) {
  auto s = tracking_pose4();
  for (const char* good : {"mouse", "m\xc3\xa4us", "\xe2\x82\xac", "\xf0\x9f\x96\xb1"}) {
    s.header.device = good;
    EXPECT_EQ(field_of_failure(s), "") << good;
  }
  for (const char* bad : {"mo\x9ase", "\xc3", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80",
                          "\xf4\x90\x80\x80", "\xf8\x88\x80\x80\x80", "a\xe2\x82"}) {
    s.header.device = bad;
    EXPECT_EQ(field_of_failure(s), "device") << bad;
  }
  StatusSample status;
  status.header.device = "mouse";
  status.message = "ok \xe2\x9c\x93";
  EXPECT_EQ(field_of_failure(status), "");
  status.message = "cut \xe2\x9c";
  EXPECT_EQ(field_of_failure(status), "message");
}

TEST(Validate, ScreenNeedsAHomographyAndAScreen) {
  ScreenSample s;
  s.header.device = "laser";
  EXPECT_EQ(field_of_failure(s), "homography");
  s.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(field_of_failure(s), "");  // camera size 0 x 0: not known
  s.screen_width = 0;
  EXPECT_EQ(field_of_failure(s), "screen_size");
}

TEST(Validate, ScreenCameraSizeCornersAndHomographyMustMakeSense) {
  ScreenSample s;
  s.header.device = "laser";
  s.homography = {1.7, 0.01, -17, 0.02, 1.6, -32, 1e-5, 2e-5, 1};
  s.corners_px = {{{10, 20}, {600, 22}, {610, 470}, {12, 460}}};
  s.camera_width = 640;
  s.camera_height = 480;
  EXPECT_EQ(field_of_failure(s), "");
  s.camera_height = 0;  // one side known, the other not
  EXPECT_EQ(field_of_failure(s), "camera_size");
  s.camera_height = 480;
  s.corners_px[2] = {1e5, 470};
  EXPECT_EQ(field_of_failure(s), "corners_px");
  s.corners_px[2] = {610, 470};
  s.homography = {1, 2, 3, 2, 4, 6, 0, 0, 1};  // rank 2: the image onto a line
  EXPECT_EQ(field_of_failure(s), "homography");
  s.homography = {1e-9, 0, 0, 0, 1e-9, 0, 0, 0, 1e-9};  // tiny but regular: a scale
  EXPECT_EQ(field_of_failure(s), "");
}

TEST(Validate, TextIsUtf8WithoutControlCharacters) {
  StatusSample st;
  st.header.device = "mouse6d";
  st.message =
      "camera lost: /dev/video0, r\xc3\xa9"
      "essai";  // UTF-8 is fine
  EXPECT_EQ(field_of_failure(st), "");
  for (const char* bad : {"\x1b[2J\x1b[Hwiped", "bell\a", "del\x7f",
                          "c1 \xc2\x9b"
                          "31m",
                          "lone \xc3", "overlong \xc0\xaf", "surrogate \xed\xa0\x80"}) {
    st.message = bad;
    EXPECT_EQ(field_of_failure(st), "message") << bad;
  }
  st.message = "\x1b[31m";
  try {
    validate(st);
  } catch (const InvalidSample& e) {
    EXPECT_EQ(e.reason(), "a control character (U+001B) in the text");
  }
  auto pose = tracking_pose4();
  pose.header.device = "mouse\x1b]0;owned\x07";
  EXPECT_EQ(field_of_failure(pose), "device");
  pose.header.device = "souris-\xc3\xa9";
  EXPECT_EQ(field_of_failure(pose), "");
}

TEST(Validate, NamesAndTopics) {
  EXPECT_STREQ(to_string(TrackingState::Initialising), "initialising");
  EXPECT_EQ(tracking_state_from_string("lost"), TrackingState::Lost);
  EXPECT_FALSE(tracking_state_from_string("Lost"));
  EXPECT_STREQ(topic_of(Sample{StatusSample{}}), "status");
  EXPECT_STREQ(topic_of(Sample{CursorSample{}}), "cursor");
}

}  // namespace
}  // namespace vg::record
