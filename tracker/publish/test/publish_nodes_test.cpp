#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vg/dds/sample_subscriber.hpp"
#include "vg/graph/queue_buffer.hpp"
#include "vg/publish/dds_writer_node.hpp"
#include "vg/publish/inline_dds_writer.hpp"
#include "vg/publish/jsonl_recorder_node.hpp"
#include "vg/record/jsonl_reader.hpp"

namespace vg::publish {
namespace {

using namespace std::chrono_literals;
using record::Sample;
using record::TrackingState;

dds_domainid_t test_domain() { return dds::domain_from_env(VG_TEST_DOMAIN_DEFAULT); }

record::TriggerSample trigger(std::int64_t frame, bool pressed) {
  return {{"mouse6d", frame, 1000 * frame, 0}, pressed};
}

record::Pose6Sample pose(std::int64_t frame, double x) {
  record::Pose6Sample s;
  s.header = {"mouse6d", frame, 1000 * frame, 0};
  s.state = TrackingState::Tracking;
  s.position_m = std::array<double, 3>{x, 0, 0.3};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  return s;
}

std::vector<Sample> receive(dds::SampleSubscriber& sub, std::size_t count) {
  std::vector<Sample> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    sub.wait(50ms);
    for (auto& s : sub.take_all()) got.push_back(std::move(s));
  }
  return got;
}

// The inline writer publishes inside push(), on the producer's thread: the sample is on the wire
// when push() returns, with no node thread of its own.
TEST(InlineDdsWriter, PublishesOnTheProducersThreadAndRefusesNaN) {
  dds::Participant p(test_domain());
  dds::SampleSubscriber sub(p, {dds::TopicKind::Trigger, dds::TopicKind::Pose6});
  InlineDdsBatchWriter writer("dds", p, {dds::TopicKind::Trigger, dds::TopicKind::Pose6});
  EXPECT_THROW(writer.connect_reader(), std::logic_error);
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while ((writer.matched(dds::TopicKind::Trigger).current_count == 0 ||
          writer.matched(dds::TopicKind::Pose6).current_count == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  writer.add_producer();
  EXPECT_TRUE(writer.push(SampleBatch{Sample{trigger(1, true)}, Sample{pose(1, 0.1)}}));
  EXPECT_EQ(writer.counters().published(), 2u);  // already out, before any other thread ran
  EXPECT_TRUE(writer.push(SampleBatch{Sample{pose(2, NAN)}}));
  EXPECT_EQ(writer.counters().rejected(), 1u);
  EXPECT_THAT(writer.counters().last_rejection(), ::testing::HasSubstr("position_m"));
  writer.close_producer();
  EXPECT_TRUE(writer.closed());
  EXPECT_FALSE(writer.push(SampleBatch{Sample{trigger(3, false)}}));  // closed: refused
  EXPECT_EQ(writer.counters().published(), 2u);
  const auto got = receive(sub, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(sub.take_all().empty());  // neither the NaN pose nor the late trigger was sent
}

TEST(DdsWriterNode, PublishesWhatTheGraphFeedsItAndRefusesNaN) {
  dds::Participant p(test_domain());
  dds::SampleSubscriber sub(p, {dds::TopicKind::Trigger, dds::TopicKind::Pose6});
  graph::QueueBuffer<Sample> in("samples");
  DdsWriterNode node("dds", p, {dds::TopicKind::Trigger, dds::TopicKind::Pose6});
  graph::connect(in, node.input);
  in.add_producer();
  node.start();
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while ((node.matched(dds::TopicKind::Trigger).current_count == 0 ||
          node.matched(dds::TopicKind::Pose6).current_count == 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  in.push(Sample{trigger(1, true)});
  in.push(Sample{pose(2, NAN)});  // never on the wire
  in.push(Sample{trigger(3, false)});
  in.close_producer();
  node.join();

  EXPECT_EQ(node.state(), graph::NodeState::Finished) << node.error_message();
  EXPECT_EQ(node.counters().published(), 2u);
  EXPECT_EQ(node.counters().rejected(), 1u);
  EXPECT_THAT(node.counters().last_rejection(), ::testing::HasSubstr("position_m"));
  const auto got = receive(sub, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(std::get<record::TriggerSample>(got[0]).header.frame, 1);
  EXPECT_EQ(std::get<record::TriggerSample>(got[1]).header.frame, 3);
  EXPECT_GT(std::get<record::TriggerSample>(got[1]).header.publish_ns, 0);
  EXPECT_TRUE(sub.take_all().empty());  // the NaN pose was not sent
}

TEST(DdsWriterNode, BatchesArePublishedInOrder) {
  dds::Participant p(test_domain());
  dds::SampleSubscriber sub(p, {dds::TopicKind::Trigger});
  graph::QueueBuffer<SampleBatch> in("batches");
  DdsBatchWriterNode node("dds", p, {dds::TopicKind::Trigger});
  graph::connect(in, node.input);
  in.add_producer();
  node.start();
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (node.matched(dds::TopicKind::Trigger).current_count == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  in.push(SampleBatch{trigger(1, true), trigger(1, false), trigger(2, true)});
  in.close_producer();
  node.join();
  EXPECT_EQ(node.counters().published(), 3u);
  const auto got = receive(sub, 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_FALSE(std::get<record::TriggerSample>(got[1]).pressed);
  EXPECT_EQ(std::get<record::TriggerSample>(got[2]).header.frame, 2);
}

class JsonlRecorder : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("vg_publish_test_" + std::to_string(::getpid()) + ".jsonl");
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(JsonlRecorder, RecordsOneLinePerSampleAndSkipsInvalidOnes) {
  graph::QueueBuffer<Sample> in("samples");
  JsonlRecorderNode node("jsonl", path_);
  graph::connect(in, node.input);
  in.add_producer();
  node.start();
  record::Pose6Sample lost;
  lost.header = {"mouse6d", 4, 4000, 0};
  lost.state = TrackingState::Lost;
  in.push(Sample{pose(1, 0.01)});
  in.push(Sample{pose(2, INFINITY)});
  in.push(Sample{trigger(3, true)});
  in.push(Sample{lost});
  in.close_producer();
  node.join();
  EXPECT_EQ(node.state(), graph::NodeState::Finished) << node.error_message();
  EXPECT_EQ(node.counters().published(), 3u);
  EXPECT_EQ(node.counters().rejected(), 1u);

  const auto samples = record::JsonlReader::read_all(path_);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ((*std::get<record::Pose6Sample>(samples[0]).position_m)[0], 0.01);
  EXPECT_TRUE(std::get<record::TriggerSample>(samples[1]).pressed);
  EXPECT_EQ(std::get<record::Pose6Sample>(samples[2]).state, TrackingState::Lost);
  EXPECT_FALSE(std::get<record::Pose6Sample>(samples[2]).position_m);
}

record::StatusSample status(std::uint64_t frames) {
  record::StatusSample s;
  s.header = {"mouse6d", static_cast<std::int64_t>(frames), 5000, 0};
  s.state = TrackingState::Tracking;
  s.frames_in = frames;
  s.frames_processed = frames;
  s.capture_rate_hz = 60;
  s.algorithm_rate_hz = 250;
  s.processing_us = 4000;
  s.latency_us = 9000;
  return s;
}

TEST_F(JsonlRecorder, StatusReportsFromAnotherThreadGoBetweenWholeLines) {
  graph::QueueBuffer<SampleBatch> in("batches");
  JsonlBatchRecorderNode node("jsonl", path_);
  graph::connect(in, node.input);
  in.add_producer();
  node.start();
  constexpr int kFrames = 200;
  constexpr int kReports = 20;
  std::thread reporter([&] {
    for (int i = 0; i < kReports; ++i) node.append(Sample{status(static_cast<std::uint64_t>(i))});
  });
  for (int f = 0; f < kFrames; ++f) in.push(SampleBatch{pose(f, 0.001 * f), trigger(f, f % 2)});
  reporter.join();
  in.close_producer();
  node.join();
  record::StatusSample bad = status(99);
  bad.latency_us = NAN;
  node.append(Sample{bad});               // refused, counted
  node.append(Sample{status(kReports)});  // after the graph stopped: the final report
  EXPECT_EQ(node.state(), graph::NodeState::Finished) << node.error_message();
  EXPECT_EQ(node.counters().published(), 2u * kFrames + kReports + 1);
  EXPECT_EQ(node.counters().rejected(), 1u);
  EXPECT_THAT(node.counters().last_rejection(), ::testing::HasSubstr("latency_us"));

  const auto samples = record::JsonlReader::read_all(path_);  // every line parses
  ASSERT_EQ(samples.size(), 2u * kFrames + kReports + 1);
  std::vector<std::uint64_t> reports;
  std::int64_t last_pose_frame = -1;
  for (const auto& s : samples) {
    if (const auto* st = std::get_if<record::StatusSample>(&s)) reports.push_back(st->frames_in);
    if (const auto* p6 = std::get_if<record::Pose6Sample>(&s)) {
      EXPECT_EQ(p6->header.frame, last_pose_frame + 1);  // the graph's order is kept
      last_pose_frame = p6->header.frame;
    }
  }
  ASSERT_EQ(reports.size(), static_cast<std::size_t>(kReports + 1));
  for (std::size_t i = 0; i < reports.size(); ++i) EXPECT_EQ(reports[i], i);
  EXPECT_EQ(std::get<record::StatusSample>(samples.back()).algorithm_rate_hz, 250);
}

TEST_F(JsonlRecorder, AStopStillRecordsWhatIsQueued) {
  graph::QueueBuffer<Sample> in("samples");
  JsonlRecorderNode node("jsonl", path_);
  graph::connect(in, node.input);
  in.add_producer();
  for (int f = 0; f < 3; ++f) in.push(Sample{pose(f, 0.01)});
  node.request_stop();  // before it has taken any: they go out as it finishes
  node.start();
  node.join();
  EXPECT_EQ(node.state(), graph::NodeState::Stopped) << node.error_message();
  EXPECT_EQ(node.counters().published(), 3u);
  EXPECT_EQ(record::JsonlReader::read_all(path_).size(), 3u);
}

TEST_F(JsonlRecorder, UnwritablePathIsAClearError) {
  EXPECT_THAT([] { JsonlRecorderNode node("jsonl", "/no/such/dir/rec.jsonl"); },
              ::testing::ThrowsMessage<std::system_error>(::testing::HasSubstr("rec.jsonl")));
}

}  // namespace
}  // namespace vg::publish
