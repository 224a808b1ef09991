#include "vg/dds/convert.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

namespace vg::dds {
namespace {

using record::TrackingState;

record::Pose6Sample tracking_pose6() {
  record::Pose6Sample s;
  s.header = {"mouse6d", 42, 123456789, 123999999};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.05, -0.01, 0.32};
  s.quaternion_wxyz = std::array<double, 4>{0.5, 0.5, 0.5, 0.5};
  s.euler_deg = std::array<double, 3>{90, 0, 90};
  s.leds = 5;
  s.reproj_px = 0.25;
  return s;
}

TEST(Convert, Pose6BothWays) {
  const auto s = tracking_pose6();
  const vg_msg_Pose6 w = to_wire(s);
  EXPECT_STREQ(w.device_id, "mouse6d");
  EXPECT_EQ(w.frame, 42);
  EXPECT_EQ(w.capture_ns, 123456789);
  EXPECT_EQ(w.publish_ns, 123999999);
  EXPECT_EQ(w.state, vg_msg_TRACKING);
  EXPECT_EQ(w.position_m[2], 0.32);
  EXPECT_EQ(w.quaternion_wxyz[3], 0.5);
  EXPECT_EQ(w.euler_deg[0], 90);
  EXPECT_EQ(w.leds_seen, 5);
  EXPECT_EQ(w.reproj_px, 0.25);
  const auto b = from_wire(w);
  EXPECT_EQ(b.header.device, s.header.device);
  EXPECT_EQ(b.header.frame, 42);
  EXPECT_EQ(b.position_m, s.position_m);
  EXPECT_EQ(b.quaternion_wxyz, s.quaternion_wxyz);
  EXPECT_EQ(b.euler_deg, s.euler_deg);
  EXPECT_EQ(b.reproj_px, s.reproj_px);
}

TEST(Convert, LostPoseIsZerosAndLostOnTheWireAndEmptyBack) {
  record::Pose6Sample s;
  s.header = {"mouse6d", 7, 1, 2};
  s.state = TrackingState::Lost;
  s.leds = 2;
  const vg_msg_Pose6 w = to_wire(s);
  EXPECT_EQ(w.state, vg_msg_LOST);
  for (double v : w.position_m) EXPECT_EQ(v, 0.0);
  for (double v : w.quaternion_wxyz) EXPECT_EQ(v, 0.0);
  for (double v : w.euler_deg) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(w.reproj_px, 0.0);
  const auto b = from_wire(w);
  EXPECT_EQ(b.state, TrackingState::Lost);
  EXPECT_FALSE(b.position_m);
  EXPECT_FALSE(b.quaternion_wxyz);
  EXPECT_FALSE(b.euler_deg);
  EXPECT_FALSE(b.reproj_px);
  EXPECT_EQ(b.leds, 2);

  record::Pose4Sample p4;
  p4.header = {"mouse4d", 3, 0, 0};
  p4.state = TrackingState::Initialising;
  const auto w4 = to_wire(p4);
  EXPECT_EQ(w4.state, vg_msg_INITIALISING);
  EXPECT_FALSE(from_wire(w4).roll_deg);
}

TEST(Convert, NonFiniteValuesAreRejectedBothWays) {
  auto s = tracking_pose6();
  (*s.euler_deg)[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(to_wire(s), record::InvalidSample);
  s = tracking_pose6();
  s.reproj_px = std::nan("");
  EXPECT_THROW(to_wire(s), record::InvalidSample);

  vg_msg_Pose6 w = to_wire(tracking_pose6());
  w.position_m[0] = std::nan("");  // e.g. from a foreign writer
  EXPECT_THROW(from_wire(w), record::InvalidSample);
}

TEST(Convert, DeviceIdMustFitTheKey) {
  auto s = tracking_pose6();
  s.header.device = std::string(65, 'd');
  EXPECT_THROW(to_wire(s), record::InvalidSample);
  s.header.device = std::string(64, 'd');
  EXPECT_EQ(std::strlen(to_wire(s).device_id), 64u);
}

// A tracker always knows its camera's size; a peer's screen sample without one is refused.
TEST(Convert, AScreenSampleFromTheWireNeedsACameraSize) {
  record::ScreenSample sc;
  sc.header = {"laser", 9, 90, 91};
  sc.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  sc.camera_width = 640;
  sc.camera_height = 480;
  vg_msg_Screen w = to_wire(sc);
  EXPECT_NO_THROW(from_wire(w));
  w.camera_width = 0;
  w.camera_height = 0;
  try {
    from_wire(w);
    ADD_FAILURE() << "a 0 x 0 camera was accepted";
  } catch (const record::InvalidSample& e) {
    EXPECT_EQ(e.field(), "camera_size");
  }
}

// A foreign writer's device id or status text that is not UTF-8 is refused on arrival: a sample
// from_wire accepts can always be written as a JSONL line (vg-echo, the scenario recorder).
TEST(Convert, TextThatIsNotUtf8IsRejectedOnArrival) {
  vg_msg_Pose6 w = to_wire(tracking_pose6());
  std::strcpy(w.device_id, "mo\x9ase6d");
  EXPECT_THROW(from_wire(w), record::InvalidSample);
  record::StatusSample status;
  status.header.device = "mouse6d";
  vg_msg_Status ws = to_wire(status);
  std::strcpy(ws.message, "cut \xe2\x9c");
  EXPECT_THROW(from_wire(ws), record::InvalidSample);
  std::strcpy(ws.message, "ok \xe2\x9c\x93");
  EXPECT_EQ(from_wire(ws).message, "ok \xe2\x9c\x93");
}

TEST(Convert, OtherTopicsBothWays) {
  record::CursorSample c{
      {"laser", 5, 50, 60}, true, std::array<double, 2>{512, 384}, std::array<double, 2>{0.5, 0.5}};
  const auto cb = from_wire(to_wire(c));
  EXPECT_EQ(cb.screen_px, c.screen_px);
  EXPECT_EQ(cb.normalised, c.normalised);
  record::CursorSample hidden{{"laser", 6, 0, 0}, false, std::nullopt, std::nullopt};
  const auto hw = to_wire(hidden);
  EXPECT_EQ(hw.screen_px[0], 0.0);
  EXPECT_FALSE(from_wire(hw).screen_px);

  record::ScreenSample sc;
  sc.header = {"laser", 9, 90, 91};
  sc.corners_px = {{{1, 2}, {3, 4}, {5, 6}, {7, 8}}};
  sc.homography = {1, 2, 3, 4, 5, 6, 7, 8, 10};
  sc.camera_width = 640;
  sc.camera_height = 480;
  const auto sw = to_wire(sc);
  EXPECT_EQ(sw.corners_px[5], 6);
  const auto scb = from_wire(sw);
  EXPECT_EQ(scb.corners_px, sc.corners_px);
  EXPECT_EQ(scb.homography, sc.homography);
  EXPECT_EQ(scb.camera_width, 640);
  EXPECT_EQ(scb.screen_width, 1024);
  EXPECT_EQ(scb.header.capture_ns, 90);

  record::TriggerSample t{{"mouse6d", 40, 400, 401}, true};
  EXPECT_TRUE(from_wire(to_wire(t)).pressed);
  EXPECT_EQ(from_wire(to_wire(t)).header.publish_ns, 401);

  record::StatusSample st;
  st.header = {"mouse6d", 10, 0, 999};
  st.state = TrackingState::Tracking;
  st.frames_in = 11;
  st.frames_processed = 10;
  st.algorithm_rate_hz = 500;
  st.message = "running";
  const auto stb = from_wire(to_wire(st));
  EXPECT_EQ(stb.header.publish_ns, 999);
  EXPECT_EQ(stb.header.frame, 10);
  EXPECT_EQ(stb.frames_in, 11u);
  EXPECT_EQ(stb.algorithm_rate_hz, 500);
  EXPECT_EQ(stb.message, "running");
}

}  // namespace
}  // namespace vg::dds
