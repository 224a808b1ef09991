#include "vg/input/input_queue.hpp"

#include <atomic>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "samples_for_tests.hpp"

namespace vg::input {
namespace {

using testing::cursor;
using testing::pose6;
using testing::trigger;

TEST(InputQueue, KeepsOnlyTheNewestPosePerDevice) {
  InputQueue q;
  for (int f = 0; f < 10; ++f) q.push(pose6("a", f, 0.01 * f));
  q.push(pose6("b", 3, 0.5));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(header_of(out[0]).device, "b");  // frame 3 before frame 9
  EXPECT_EQ(header_of(out[1]).frame, 9);
  EXPECT_DOUBLE_EQ((*std::get<record::Pose6Sample>(out[1]).position_m)[0], 0.09);
  EXPECT_EQ(q.counters().coalesced, 9u);
  EXPECT_TRUE(q.drain().empty());
}

TEST(InputQueue, KeepsEveryTriggerEdgeInOrder) {
  InputQueue q;
  q.push(trigger("a", 5, true));
  q.push(pose6("a", 5, 0.1));
  q.push(trigger("a", 6, false));
  q.push(trigger("a", 7, true));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 4u);
  // At equal frames the pose comes first, so the press acts at that pose.
  EXPECT_TRUE(std::holds_alternative<record::Pose6Sample>(out[0]));
  EXPECT_TRUE(std::get<record::TriggerSample>(out[1]).pressed);
  EXPECT_FALSE(std::get<record::TriggerSample>(out[2]).pressed);
  EXPECT_TRUE(std::get<record::TriggerSample>(out[3]).pressed);
}

TEST(InputQueue, AnEdgeKeepsTheCursorOfItsFrameThatANewerCursorWouldReplace) {
  InputQueue q;
  auto gone = cursor("laser", 138, 0, 0);
  gone.visible = false;
  gone.screen_px.reset();
  gone.normalised.reset();
  q.push(gone);
  q.push(cursor("laser", 139, 800, 640));  // the spot is back: a blink click on this frame
  q.push(cursor("mouse", 5, 10, 10));
  q.push(trigger("laser", 139, true));
  q.push(cursor("laser", 140, 805, 642));  // arrives before the render thread drains
  q.push(cursor("mouse", 6, 12, 10));      // the other device's cursor was not taken along
  q.push(trigger("laser", 140, false));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(header_of(out[0]).device, "mouse");
  EXPECT_EQ(header_of(out[0]).frame, 6);
  // The press comes right after the cursor it acts at, the release after its own.
  const auto& c139 = std::get<record::CursorSample>(out[1]);
  EXPECT_EQ(c139.header.frame, 139);
  EXPECT_DOUBLE_EQ((*c139.screen_px)[0], 800);
  EXPECT_TRUE(std::get<record::TriggerSample>(out[2]).pressed);
  EXPECT_EQ(std::get<record::CursorSample>(out[3]).header.frame, 140);
  EXPECT_FALSE(std::get<record::TriggerSample>(out[4]).pressed);
  EXPECT_EQ(q.counters().coalesced, 2u);  // laser frame 138, mouse frame 5
}

TEST(InputQueue, AnEdgeLeavesANewerPoseInItsSlot) {
  InputQueue q;
  q.push(pose6("a", 9, 0.1));
  q.push(trigger("a", 8, true));  // a late edge: the pose of frame 9 is not its own
  q.push(pose6("a", 10, 0.2));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<record::TriggerSample>(out[0]));
  EXPECT_EQ(header_of(out[1]).frame, 10);
}

TEST(InputQueue, OneReadOfTheReadersIsHandedOverInFrameOrder) {
  InputQueue q;
  // The DDS readers are read topic after topic: the trigger reader before the cursor reader.
  q.push_read(std::vector<record::Sample>{trigger("laser", 7, true), cursor("laser", 7, 400, 640)});
  q.push_read(cursor("laser", 8, 402, 641));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(std::get<record::CursorSample>(out[0]).header.frame, 7);
  EXPECT_TRUE(std::holds_alternative<record::TriggerSample>(out[1]));
  EXPECT_EQ(std::get<record::CursorSample>(out[2]).header.frame, 8);
  EXPECT_EQ(q.counters().received, 3u);
}

TEST(InputQueue, EdgeQueueIsBoundedAndCountsOverflow) {
  InputQueue q(SampleFilter{}, 4);
  for (int f = 0; f < 10; ++f) q.push(trigger("a", f, f % 2 == 0));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(header_of(out.front()).frame, 6);  // the oldest were dropped
  EXPECT_EQ(q.counters().edges_overflowed, 6u);
}

TEST(InputQueue, GoneDevicesWaitUntilTakenOrUntilTheyComeBack) {
  InputQueue q;
  q.push(pose6("a", 1, 0.1));
  q.push(pose6("b", 1, 0.2));
  q.mark_gone("b");
  EXPECT_EQ(q.drain().size(), 2u);  // the last samples still arrive
  EXPECT_EQ(q.take_gone(), std::vector<std::string>{"b"});
  EXPECT_TRUE(q.take_gone().empty());

  q.mark_gone("a");
  q.push(trigger("a", 2, true));  // an edge is not the stream: still gone
  EXPECT_EQ(q.take_gone(), std::vector<std::string>{"a"});
  q.mark_gone("a");
  q.push(pose6("a", 3, 0.1));  // a new tracker for "a": back before the render thread looked
  EXPECT_TRUE(q.take_gone().empty());
  EXPECT_EQ(q.counters().devices_gone, 3u);
}

TEST(InputQueue, DropsAndCountsInvalidSamples) {
  InputQueue q(SampleFilter(Limits{.max_position_m = 5.0}));
  auto nan_pose = pose6("a", 1, std::numeric_limits<double>::quiet_NaN());
  q.push(nan_pose);
  q.push(pose6("a", 2, 50.0));  // 50 m from the camera
  q.push(pose6("a", 3, 0.1));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(header_of(out[0]).frame, 3);
  const auto c = q.counters();
  EXPECT_EQ(c.received, 3u);
  EXPECT_EQ(c.dropped, 2u);
  EXPECT_EQ(c.accepted, 1u);
  EXPECT_NE(c.last_drop_reason.find("position_m"), std::string::npos) << c.last_drop_reason;
}

TEST(InputQueue, SamplesARecordReaderValidatedPassTheLimitsOnly) {
  InputQueue q(SampleFilter(Limits{.max_position_m = 5.0}));
  q.push_read(pose6("a", 1, 50.0));  // valid, but 50 m from the camera
  q.push_read(pose6("a", 2, 0.1));
  const auto out = q.drain();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(header_of(out[0]).frame, 2);
  const auto c = q.counters();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.dropped, 1u);
  EXPECT_NE(c.last_drop_reason.find("position_m"), std::string::npos) << c.last_drop_reason;
}

TEST(InputQueue, ListenerAndRenderThreadsHandOverWithoutLosingEdges) {
  InputQueue q(SampleFilter{}, 4096);
  constexpr int kSamples = 2000;
  std::atomic<bool> done{false};
  std::thread listener([&] {
    for (int f = 0; f < kSamples; ++f) {
      q.push(pose6("a", f, 0.0001 * f));
      q.push(trigger("a", f, f % 2 == 0));
    }
    done = true;
  });
  int edges = 0;
  std::int64_t last_pose_frame = -1;
  const auto consume = [&](const std::vector<record::Sample>& batch) {
    for (const auto& s : batch) {
      if (std::holds_alternative<record::TriggerSample>(s)) {
        ++edges;
      } else {
        EXPECT_GT(header_of(s).frame, last_pose_frame);  // poses only move forward
        last_pose_frame = header_of(s).frame;
      }
    }
  };
  while (!done) consume(q.drain());
  listener.join();
  consume(q.drain());
  EXPECT_EQ(edges, kSamples);
  EXPECT_EQ(last_pose_frame, kSamples - 1);
  EXPECT_EQ(q.counters().edges_overflowed, 0u);
}

}  // namespace
}  // namespace vg::input
