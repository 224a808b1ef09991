// In-process: a writer and a reader on the same domain.
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;

vg_msg_Trigger trigger(const char* device, std::int64_t frame, bool pressed) {
  vg_msg_Trigger t{};
  std::strncpy(t.device_id, device, sizeof(t.device_id) - 1);
  t.frame = frame;
  t.capture_ns = 1000 * frame;
  t.publish_ns = 2000 * frame;
  t.pressed = pressed;
  return t;
}

vg_msg_Pose6 pose6(const char* device, std::int64_t frame) {
  record::Pose6Sample s;
  s.header = {device, frame, 10 * frame, 20 * frame};
  s.state = record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.01 * static_cast<double>(frame), -0.02, 0.3};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  s.reproj_px = 0.1;
  return to_wire(s);
}

TEST(TypedRoundTrip, TriggerSamplesArriveInOrderWithTheirContent) {
  Participant p(test::test_domain());
  Reader<vg_msg_Trigger> reader(p);
  Writer<vg_msg_Trigger> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 1; i <= 5; ++i) writer.write(trigger("mouse6d", i, i % 2 == 1));

  std::vector<vg_msg_Trigger> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < 5 && std::chrono::steady_clock::now() < deadline) {
    reader.wait_for_data(100ms);
    for (const auto& t : reader.take_all()) got.push_back(t);
  }
  ASSERT_EQ(got.size(), 5u);  // reliable, keep last 8: nothing lost
  for (int i = 0; i < 5; ++i) {
    EXPECT_STREQ(got[i].device_id, "mouse6d");
    EXPECT_EQ(got[i].frame, i + 1);
    EXPECT_EQ(got[i].capture_ns, 1000 * (i + 1));
    EXPECT_EQ(got[i].publish_ns, 2000 * (i + 1));
    EXPECT_EQ(got[i].pressed, i % 2 == 0);
  }
  EXPECT_TRUE(reader.take_all().empty());
}

TEST(TypedRoundTrip, KeepLastOneHoldsOnlyTheNewestPerDevice) {
  Participant p(test::test_domain());
  Reader<vg_msg_Pose6> reader(p);
  Writer<vg_msg_Pose6> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 0; i < 20; ++i) writer.write(pose6("a", i));
  for (int i = 100; i < 110; ++i) writer.write(pose6("b", i));
  std::this_thread::sleep_for(50ms);  // in-process delivery is synchronous; be generous

  const auto all = reader.take_all();
  ASSERT_EQ(all.size(), 2u);  // one per key
  for (const auto& s : all) {
    if (std::strcmp(s.device_id, "a") == 0)
      EXPECT_EQ(s.frame, 19);
    else
      EXPECT_EQ(s.frame, 109);
  }
}

TEST(TypedRoundTrip, TakeLatestReturnsTheNewestOverallOrPerKey) {
  Participant p(test::test_domain());
  Reader<vg_msg_Trigger> reader(p);  // keep last 8: several samples held per key
  Writer<vg_msg_Trigger> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 1; i <= 6; ++i) writer.write(trigger("left", i, true));
  for (int i = 11; i <= 13; ++i) writer.write(trigger("right", i, false));
  ASSERT_TRUE(reader.wait_for_data(2s));

  const auto right = reader.take_latest("right");
  ASSERT_TRUE(right.has_value());
  EXPECT_EQ(right->frame, 13);
  EXPECT_FALSE(reader.take_latest("right").has_value());   // taken: nothing older kept
  EXPECT_FALSE(reader.take_latest("nobody").has_value());  // unknown key

  const auto newest = reader.take_latest();
  ASSERT_TRUE(newest.has_value());
  EXPECT_STREQ(newest->device_id, "left");
  EXPECT_EQ(newest->frame, 6);
  EXPECT_TRUE(reader.take_all().empty());  // take_latest consumed the older ones
}

TEST(TypedRoundTrip, WaitForDataTimesOutWhenNothingComes) {
  Participant p(test::test_domain());
  Reader<vg_msg_Cursor> reader(p);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(reader.wait_for_data(100ms));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 90ms);
}

TEST(TypedRoundTrip, ReadersAndWritersAreMovable) {
  Participant p(test::test_domain());
  Reader<vg_msg_Trigger> r1(p);
  Reader<vg_msg_Trigger> reader = std::move(r1);
  Writer<vg_msg_Trigger> w1(p);
  Writer<vg_msg_Trigger> writer(std::move(w1));
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  writer.write(trigger("m", 1, true));
  ASSERT_TRUE(reader.wait_for_data(2s));
  EXPECT_EQ(reader.take_all().size(), 1u);
}

TEST(TypedRoundTrip, DataAvailableCallbackRunsOnArrivalAndCanTake) {
  // Declared before the reader: the callback may run until the reader is deleted.
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::int64_t> frames;
  Participant p(test::test_domain());
  Reader<vg_msg_Trigger> reader(p);
  reader.on_data_available([&] {
    const auto got = reader.take_all();
    std::lock_guard l(m);
    for (const auto& t : got) frames.push_back(t.frame);
    cv.notify_all();
  });
  EXPECT_THROW(reader.on_data_available([] {}), std::logic_error);
  Writer<vg_msg_Trigger> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int i = 1; i <= 3; ++i) writer.write(trigger("m", i, true));
  std::unique_lock l(m);
  ASSERT_TRUE(cv.wait_for(l, 5s, [&] { return frames.size() == 3; }));
  EXPECT_EQ(frames, (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(TypedRoundTrip, AVisitorThatThrowsLeavesTheReaderUsable) {
  Participant p(test::test_domain());
  Topic<vg_msg_Trigger> topic(p);
  UntypedReader reader(p.handle(), topic.handle(), topic.name(), profile_for(TopicKind::Trigger),
                       {});
  Writer<vg_msg_Trigger> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  for (int round = 0; round < 50; ++round) {
    writer.write(trigger("m", round, true));
    ASSERT_TRUE(reader.wait_for_data(2s));
    // The loan guard returns the loan while the exception unwinds.
    EXPECT_THROW(reader.take([](const void*, const dds_sample_info_t&) {
      throw std::runtime_error("visitor failed");
    }),
                 std::runtime_error);
  }
  writer.write(trigger("m", 99, false));
  ASSERT_TRUE(reader.wait_for_data(2s));
  std::vector<std::int64_t> frames;
  reader.take([&](const void* s, const dds_sample_info_t&) {
    frames.push_back(static_cast<const vg_msg_Trigger*>(s)->frame);
  });
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.back(), 99);
}

TEST(TypedRoundTrip, StatusesReportTheMatch) {
  Participant p(test::test_domain());
  Reader<vg_msg_Status> reader(p);
  Writer<vg_msg_Status> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  EXPECT_EQ(writer.publication_matched().current_count, 1u);
  EXPECT_EQ(reader.subscription_matched().current_count, 1u);
  EXPECT_EQ(writer.offered_incompatible_qos().total_count, 0u);
  EXPECT_EQ(reader.requested_incompatible_qos().total_count, 0u);
}

}  // namespace
}  // namespace vg::dds
