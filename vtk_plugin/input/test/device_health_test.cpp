#include "vg/input/device_health.hpp"

#include <gtest/gtest.h>

namespace vg::input {
namespace {

using namespace std::chrono_literals;
using Clock = DeviceHealth::Clock;

TEST(DeviceHealth, LostByStateAndResumedByTracking) {
  DeviceHealth h(500ms);
  const auto t0 = Clock::time_point{} + 10s;
  EXPECT_EQ(h.state(t0), DeviceState::NeverSeen);
  h.on_sample(record::TrackingState::Tracking, t0);
  EXPECT_EQ(h.state(t0 + 100ms), DeviceState::Tracking);
  h.on_sample(record::TrackingState::Lost, t0 + 200ms);
  h.on_sample(record::TrackingState::Lost, t0 + 300ms);
  EXPECT_EQ(h.state(t0 + 300ms), DeviceState::Lost);
  h.on_sample(record::TrackingState::Tracking, t0 + 400ms);
  EXPECT_EQ(h.state(t0 + 400ms), DeviceState::Tracking);
  EXPECT_EQ(h.lost_episodes(t0 + 400ms), 1u);
}

TEST(DeviceHealth, SilenceCountsAsLost) {
  DeviceHealth h(500ms);
  const auto t0 = Clock::time_point{} + 10s;
  h.on_sample(record::TrackingState::Tracking, t0);
  EXPECT_EQ(h.state(t0 + 400ms), DeviceState::Tracking);
  EXPECT_EQ(h.state(t0 + 600ms), DeviceState::Lost);
  EXPECT_EQ(h.lost_episodes(t0 + 600ms), 1u);
  h.on_sample(record::TrackingState::Tracking, t0 + 700ms);
  EXPECT_EQ(h.state(t0 + 700ms), DeviceState::Tracking);
  EXPECT_EQ(h.lost_episodes(t0 + 700ms), 1u);
}

TEST(DeviceHealth, TrackerGoneIsLostUntilTheNextSample) {
  DeviceHealth h(500ms);
  const auto t0 = Clock::time_point{} + 10s;
  h.on_tracker_gone();  // never seen: nothing to lose
  EXPECT_EQ(h.state(t0), DeviceState::NeverSeen);
  h.on_sample(record::TrackingState::Tracking, t0);
  h.on_tracker_gone();
  EXPECT_EQ(h.state(t0 + 1ms), DeviceState::Lost);
  h.on_sample(record::TrackingState::Tracking, t0 + 2ms);
  EXPECT_EQ(h.state(t0 + 2ms), DeviceState::Tracking);
}

}  // namespace
}  // namespace vg::input
