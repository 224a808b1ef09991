// The ROS 2 conversion: quaternion order, stamps on CLOCK_REALTIME, lost poses and hidden
// cursors not converted, the 4-DOF roll as a rotation about z.
#include "vg/ros2/convert.hpp"

#include <time.h>

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace vg::ros2 {
namespace {

record::Pose6Sample tracking_pose6() {
  record::Pose6Sample s;
  s.header = {"mouse6d", 42, 5'000'000'123, 5'000'100'000};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.05, -0.01, 0.32};
  s.quaternion_wxyz = std::array<double, 4>{0.1, 0.2, 0.3, 0.4};
  s.euler_deg = std::array<double, 3>{1, 2, 3};
  s.leds = 5;
  return s;
}

TEST(Ros2Convert, Pose6QuaternionReorderedToXyzwAndStampOnRealtime) {
  const ClockOffset offset{1'766'000'000'000'000'000LL};  // realtime - monotonic
  auto m = to_pose_stamped(tracking_pose6(), "cam", offset);
  ASSERT_TRUE(m.has_value());
  const auto& msg = m->get();
  EXPECT_STREQ(msg.header.frame_id, "cam");
  // 5.000000123 s monotonic + 1766000000 s = 1766000005 s, 123 ns.
  EXPECT_EQ(msg.header.stamp.sec, 1'766'000'005);
  EXPECT_EQ(msg.header.stamp.nanosec, 123u);
  EXPECT_EQ(msg.pose.position.x, 0.05);
  EXPECT_EQ(msg.pose.position.y, -0.01);
  EXPECT_EQ(msg.pose.position.z, 0.32);
  EXPECT_EQ(msg.pose.orientation.x, 0.2);
  EXPECT_EQ(msg.pose.orientation.y, 0.3);
  EXPECT_EQ(msg.pose.orientation.z, 0.4);
  EXPECT_EQ(msg.pose.orientation.w, 0.1);
}

TEST(Ros2Convert, LostPosesAndHiddenCursorsAreNotConverted) {
  auto lost = tracking_pose6();
  lost.state = TrackingState::Lost;
  lost.position_m.reset();
  lost.quaternion_wxyz.reset();
  EXPECT_FALSE(to_pose_stamped(lost, "cam", {}).has_value());
  auto init = tracking_pose6();
  init.state = TrackingState::Initialising;
  EXPECT_FALSE(to_pose_stamped(init, "cam", {}).has_value());
  record::Pose4Sample p4;
  p4.header.device = "mouse4d";
  p4.state = TrackingState::Lost;
  EXPECT_FALSE(to_pose_stamped(p4, "cam", {}).has_value());
  record::CursorSample c;
  c.header.device = "laser";
  c.visible = false;
  EXPECT_FALSE(to_point_stamped(c, "screen", {}).has_value());
}

TEST(Ros2Convert, Pose4RollIsARotationAboutZ) {
  record::Pose4Sample s;
  s.header = {"mouse4d", 1, 1'000'000'000, 0};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.1, 0.2, 1.0};
  s.roll_deg = 90.0;
  auto m = to_pose_stamped(s, "cam", {});
  ASSERT_TRUE(m.has_value());
  const auto& q = m->get().pose.orientation;
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(m->get().pose.position.z, 1.0);
  EXPECT_EQ(m->get().header.stamp.sec, 1);
}

TEST(Ros2Convert, CursorInScreenPixelsAndTriggerAsBool) {
  record::CursorSample c;
  c.header = {"laser", 3, 2'500'000'000, 0};
  c.visible = true;
  c.screen_px = std::array<double, 2>{512.25, 384.5};
  c.normalised = std::array<double, 2>{0.5, 0.5};
  auto m = to_point_stamped(c, "vg_screen", {});
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->get().point.x, 512.25);
  EXPECT_EQ(m->get().point.y, 384.5);
  EXPECT_EQ(m->get().point.z, 0.0);
  EXPECT_EQ(m->get().header.stamp.sec, 2);
  EXPECT_EQ(m->get().header.stamp.nanosec, 500'000'000u);
  EXPECT_STREQ(m->get().header.frame_id, "vg_screen");
  record::TriggerSample t;
  t.pressed = true;
  EXPECT_TRUE(to_bool(t).data);
  t.pressed = false;
  EXPECT_FALSE(to_bool(t).data);
}

TEST(Ros2Convert, RosTimeSplitsSecondsAndNanoseconds) {
  EXPECT_EQ(ros_time(0).sec, 0);
  EXPECT_EQ(ros_time(1'999'999'999).sec, 1);
  EXPECT_EQ(ros_time(1'999'999'999).nanosec, 999'999'999u);
  EXPECT_EQ(ros_time(-1).sec, -1);  // before the epoch: floor, nanosec stays positive
  EXPECT_EQ(ros_time(-1).nanosec, 999'999'999u);
}

TEST(Ros2Convert, ClockOffsetMapsMonotonicToRealtime) {
  const ClockOffset off = ClockOffset::now();
  timespec m{}, r{};
  clock_gettime(CLOCK_MONOTONIC, &m);
  clock_gettime(CLOCK_REALTIME, &r);
  const long long mono = m.tv_sec * 1'000'000'000LL + m.tv_nsec;
  const long long real = r.tv_sec * 1'000'000'000LL + r.tv_nsec;
  EXPECT_LT(std::llabs(mono + off.realtime_minus_monotonic_ns - real), 50'000'000LL);
}

}  // namespace
}  // namespace vg::ros2
