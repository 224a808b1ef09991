#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/drain.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/dds/sample_subscriber.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;
using record::TrackingState;

std::vector<record::Sample> receive(SampleSubscriber& sub, std::size_t count) {
  std::vector<record::Sample> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    sub.wait(100ms);
    for (auto& s : sub.take_all()) got.push_back(std::move(s));
  }
  return got;
}

TEST(SampleBus, RecordSamplesTravelOnTheirTopics) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Pose4, TopicKind::Trigger, TopicKind::Screen});
  SamplePublisher pub(p);
  ASSERT_TRUE(pub.wait_for_readers(TopicKind::Pose4, 1, 5s));
  ASSERT_TRUE(pub.wait_for_readers(TopicKind::Trigger, 1, 5s));

  record::Pose4Sample lost;
  lost.header = {"mouse4d", 1, 11, 0};
  lost.state = TrackingState::Lost;
  record::TriggerSample pressed{{"mouse6d", 2, 22, 0}, true};
  const Nanos before = monotonic_now_ns();
  pub.publish(lost);
  pub.publish(pressed);

  const auto got = receive(sub, 2);
  ASSERT_EQ(got.size(), 2u);
  const auto& p4 = std::get<record::Pose4Sample>(got[0]);
  EXPECT_EQ(p4.state, TrackingState::Lost);
  EXPECT_FALSE(p4.position_m);
  EXPECT_EQ(p4.header.capture_ns, 11);
  EXPECT_GE(p4.header.publish_ns, before);  // stamped by the publisher
  EXPECT_TRUE(std::get<record::TriggerSample>(got[1]).pressed);
}

// A tracker writes a frame's cursor before its trigger edge. However the two readers' samples
// fall into take_all() calls, every edge comes after a cursor of its frame or a newer one, so a
// consumer that applies them in order clicks where the cursor is on the edge's frame.
TEST(SampleBus, AnEdgeIsTakenAfterTheCursorOfItsFrame) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Trigger, TopicKind::Cursor});
  SamplePublisher pub(p);
  ASSERT_TRUE(pub.wait_for_readers(TopicKind::Trigger, 1, 5s));
  ASSERT_TRUE(pub.wait_for_readers(TopicKind::Cursor, 1, 5s));
  constexpr int kFrames = 400;
  std::thread tracker([&] {
    for (int f = 0; f < kFrames; ++f) {
      record::CursorSample c;
      c.header = {"laser", f, 1000 + f, 0};
      c.visible = true;
      c.screen_px = std::array<double, 2>{1.0 * f, 2.0};
      c.normalised = std::array<double, 2>{0.001 * f, 0.002};
      pub.publish(c);
      pub.publish(record::TriggerSample{{"laser", f, 1000 + f, 0}, f % 2 == 0});
      std::this_thread::sleep_for(1ms);  // within the trigger reader's history between takes
    }
  });
  int edges = 0;
  std::int64_t last_cursor = -1;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (edges < kFrames && std::chrono::steady_clock::now() < deadline) {
    sub.wait(5ms);
    for (const auto& s : sub.take_all()) {
      if (const auto* t = std::get_if<record::TriggerSample>(&s)) {
        EXPECT_GE(last_cursor, t->header.frame) << "the edge of frame " << t->header.frame;
        ++edges;
      } else {
        last_cursor = std::get<record::CursorSample>(s).header.frame;
      }
    }
  }
  tracker.join();
  EXPECT_EQ(edges, kFrames);  // reliable: every edge arrives
}

TEST(SampleBus, DrainHandsOverSamplesAndGoneDevicesUntilItsDuration) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Trigger});
  std::atomic<bool> stop{false};
  std::vector<bool> pressed;
  std::vector<std::string> gone;
  {
    SamplePublisher pub(p);
    ASSERT_TRUE(pub.wait_for_readers(TopicKind::Trigger, 1, 5s));
    pub.publish(record::TriggerSample{{"mouse6d", 1, 11, 0}, true});
    pub.publish(record::TriggerSample{{"mouse6d", 2, 22, 0}, false});
    const auto start = std::chrono::steady_clock::now();
    drain_until(
        sub, stop, 0.5,
        [&](const record::Sample& s) {
          pressed.push_back(std::get<record::TriggerSample>(s).pressed);
        },
        [&](const SampleSubscriber::DeviceGone& g) { gone.push_back(g.device); });
    EXPECT_GE(std::chrono::steady_clock::now() - start, 500ms);
  }
  EXPECT_EQ(pressed, (std::vector<bool>{true, false}));
  // The publisher has left: its device is reported gone.
  drain_until(
      sub, stop, 2.0, [&](const record::Sample&) { ADD_FAILURE() << "no sample expected"; },
      [&](const SampleSubscriber::DeviceGone& g) {
        gone.push_back(g.device);
        stop.store(true);  // the tool's Ctrl-C: ends the loop at once
      });
  EXPECT_EQ(gone, std::vector<std::string>{"mouse6d"});
}

TEST(SampleBus, InvalidSamplesAreRefusedBeforeSending) {
  Participant p(test::test_domain());
  SamplePublisher pub(p);
  record::Pose4Sample bad;
  bad.header = {"mouse4d", 1, 0, 0};
  bad.state = TrackingState::Tracking;
  bad.position_m = std::array<double, 3>{0, NAN, 1};
  bad.roll_deg = 0;
  EXPECT_THROW(pub.publish(bad), record::InvalidSample);
  EXPECT_EQ(pub.publication_matched(TopicKind::Cursor).current_count, 0u);
}

TEST(SampleBus, WakeEndsASubscriberWait) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Cursor});
  sub.wake();
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(sub.wait(10s));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
}

record::Pose4Sample pose4(const std::string& device, std::int64_t frame) {
  record::Pose4Sample s;
  s.header = {device, frame, monotonic_now_ns(), 0};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0, 0, 1};
  s.roll_deg = 5;
  s.leds = 2;
  return s;
}

TEST(SampleBus, AClosedWriterReportsItsDevicesGoneAndNoOthers) {
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Pose4, TopicKind::Trigger});
  std::vector<SampleSubscriber::DeviceGone> gone;
  SamplePublisher stays(p);
  std::size_t got = 0;
  {
    SamplePublisher leaves(p);  // a second tracker: its own writers
    ASSERT_TRUE(stays.wait_for_readers(TopicKind::Pose4, 1, 5s));
    ASSERT_TRUE(leaves.wait_for_readers(TopicKind::Pose4, 1, 5s));
    stays.publish(pose4("stays", 1));
    leaves.publish(pose4("leaves", 1));
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (got < 2 && std::chrono::steady_clock::now() < deadline) {
      sub.wait(50ms);
      got += sub.take_all(gone).size();
    }
    ASSERT_EQ(got, 2u);
    EXPECT_TRUE(gone.empty());
  }  // `leaves` deletes its writer: its instance is disposed
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (gone.empty() && std::chrono::steady_clock::now() < deadline) {
    sub.wait(50ms);
    EXPECT_TRUE(sub.take_all(gone).empty());
  }
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].device, "leaves");
  EXPECT_EQ(gone[0].topic, TopicKind::Pose4);
  // The device that stays is still alive: a new sample, no notice.
  stays.publish(pose4("stays", 2));
  const auto again = receive(sub, 1);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(std::get<record::Pose4Sample>(again[0]).header.device, "stays");
  sub.take_all(gone);
  EXPECT_EQ(gone.size(), 1u);
}

}  // namespace
}  // namespace vg::dds
