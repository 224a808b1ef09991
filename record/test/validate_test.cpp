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

TEST(Validate, ScreenNeedsAHomographyAndAScreen) {
  ScreenSample s;
  s.header.device = "laser";
  EXPECT_EQ(field_of_failure(s), "homography");
  s.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(field_of_failure(s), "");
  s.screen_width = 0;
  EXPECT_EQ(field_of_failure(s), "screen_size");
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
