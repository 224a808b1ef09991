#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using R = QosProfile::Reliability;
using D = QosProfile::Durability;

TEST(QosProfiles, FollowTheDesignTopicTable) {
  for (TopicKind k : {TopicKind::Pose6, TopicKind::Pose4, TopicKind::Cursor}) {
    const QosProfile p = profile_for(k);
    EXPECT_EQ(p.reliability, R::BestEffort);
    EXPECT_EQ(p.durability, D::Volatile);
    EXPECT_EQ(p.history_depth, 1);
    ASSERT_TRUE(p.liveliness_lease.has_value());
    EXPECT_LE(*p.liveliness_lease, 1000ms);
  }
  EXPECT_EQ(profile_for(TopicKind::Trigger).reliability, R::Reliable);
  EXPECT_EQ(profile_for(TopicKind::Trigger).history_depth, 8);
  EXPECT_EQ(profile_for(TopicKind::Screen).reliability, R::Reliable);
  EXPECT_EQ(profile_for(TopicKind::Screen).durability, D::TransientLocal);
  EXPECT_EQ(profile_for(TopicKind::Screen).history_depth, 1);
  EXPECT_EQ(profile_for(TopicKind::Status).reliability, R::Reliable);
  EXPECT_EQ(profile_for(TopicKind::Status).history_depth, 1);
  EXPECT_EQ(topic_name(TopicKind::Pose6), "vg/pose6");
  EXPECT_EQ(topic_name(TopicKind::Screen), "vg/screen");
}

// Readers request no liveliness lease, so any writer's lease satisfies them; the rest of the
// profile is the writers'.
TEST(QosProfiles, ReadersRequestWhatTheWritersOfferExceptALease) {
  for (TopicKind k : {TopicKind::Pose6, TopicKind::Pose4, TopicKind::Trigger, TopicKind::Cursor,
                      TopicKind::Screen, TopicKind::Status}) {
    const QosProfile offered = profile_for(k);
    const QosProfile requested = reader_profile_for(k);
    EXPECT_EQ(requested.reliability, offered.reliability) << topic_name(k);
    EXPECT_EQ(requested.durability, offered.durability) << topic_name(k);
    EXPECT_EQ(requested.history_depth, offered.history_depth) << topic_name(k);
    EXPECT_FALSE(requested.liveliness_lease.has_value()) << topic_name(k);
  }
}

// What another vendor's writer offers by default (Fast DDS: reliable, transient local, keep
// last 1, automatic liveliness with an infinite lease) satisfies every reader of the project.
TEST(QosProfiles, ADefaultQosWriterMatchesTheProjectsReaders) {
  Participant p(test::test_domain());
  const QosProfile vendor_default{R::Reliable, D::TransientLocal, 1, std::nullopt, std::nullopt};
  Reader<vg_msg_Pose6> pose_reader(p);
  Reader<vg_msg_Screen> screen_reader(p);
  Writer<vg_msg_Pose6> pose_writer(p, vendor_default);
  Writer<vg_msg_Screen> screen_writer(p, vendor_default);
  EXPECT_TRUE(pose_writer.wait_for_readers(1, 5s));
  EXPECT_TRUE(screen_writer.wait_for_readers(1, 5s));
  EXPECT_EQ(pose_reader.requested_incompatible_qos().total_count, 0u);
  EXPECT_EQ(pose_writer.offered_incompatible_qos().total_count, 0u);
  EXPECT_TRUE(p.take_qos_mismatches().empty());
  vg_msg_Pose6 sample{};
  std::strcpy(sample.device_id, "foreign");
  sample.frame = 3;
  pose_writer.write(sample);
  ASSERT_TRUE(pose_reader.wait_for_data(5s));
  const auto got = pose_reader.take_latest("foreign");
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->frame, 3);
}

// The case of a foreign default writer against a reader that asks for the writers' short
// lease: both sides are told, by the participant, with the policy, the topic and the remote.
TEST(QosMismatch, TheParticipantNamesPolicyTopicAndRemoteOfBothSides) {
  Participant p(test::test_domain());
  Reader<vg_msg_Cursor> reader(p, profile_for(TopicKind::Cursor));  // requests a 500 ms lease
  QosProfile infinite = profile_for(TopicKind::Cursor);
  infinite.liveliness_lease.reset();
  Writer<vg_msg_Cursor> writer(p, infinite);
  std::vector<QosMismatch> all;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (all.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    for (auto& m : p.take_qos_mismatches()) all.push_back(std::move(m));
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(all.size(), 2u);
  const auto& on_reader = all[0].side == QosMismatch::Side::Reader ? all[0] : all[1];
  const auto& on_writer = all[0].side == QosMismatch::Side::Reader ? all[1] : all[0];
  ASSERT_EQ(on_reader.side, QosMismatch::Side::Reader);
  ASSERT_EQ(on_writer.side, QosMismatch::Side::Writer);
  for (const auto* m : {&on_reader, &on_writer}) {
    EXPECT_EQ(m->topic, "vg/cursor");
    EXPECT_EQ(m->policy, "Liveliness");
    EXPECT_EQ(m->total_count, 1u);
  }
  EXPECT_EQ(on_reader.local, "automatic liveliness, lease 500 ms");
  EXPECT_THAT(on_reader.remote, HasSubstr("writer "));
  EXPECT_THAT(on_reader.remote,
              HasSubstr("this participant; offers automatic liveliness, lease infinite"));
  EXPECT_EQ(on_writer.local, "automatic liveliness, lease infinite");
  EXPECT_THAT(on_writer.remote, HasSubstr("reader "));
  EXPECT_THAT(on_writer.remote, HasSubstr("requests automatic liveliness, lease 500 ms"));
  const std::string line = describe(on_reader);
  EXPECT_THAT(line, HasSubstr("vg/cursor: incompatible QoS Liveliness: this reader requests "
                              "automatic liveliness, lease 500 ms; not matched: writer "));
  EXPECT_THAT(describe(on_writer),
              HasSubstr("this writer offers automatic liveliness, lease infinite"));
  EXPECT_TRUE(p.take_qos_mismatches().empty());  // reported once
}

// Cyclone matches nothing when QoS disagree; both sides must say so.
TEST(QosMismatch, BestEffortWriterAndReliableReaderReportIncompatibleQos) {
  Participant p(test::test_domain());
  std::mutex m;
  IncompatibleQos from_callback;
  std::atomic<int> callbacks{0};
  ReaderEvents events;
  events.on_requested_incompatible_qos = [&](const IncompatibleQos& st) {
    std::lock_guard l(m);
    from_callback = st;
    callbacks.fetch_add(1);
  };
  QosProfile reliable = profile_for(TopicKind::Pose6);
  reliable.reliability = R::Reliable;
  Reader<vg_msg_Pose6> reader(p, reliable, events);
  Writer<vg_msg_Pose6> writer(p);  // the profile: best effort

  const auto deadline = std::chrono::steady_clock::now() + 5s;
  IncompatibleQos offered;
  while (std::chrono::steady_clock::now() < deadline) {
    offered = writer.offered_incompatible_qos();
    if (offered.total_count > 0 && callbacks.load() > 0) break;
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(offered.total_count, 1u);
  EXPECT_EQ(offered.last_policy, "Reliability");
  ASSERT_GT(callbacks.load(), 0);
  {
    std::lock_guard l(m);
    EXPECT_EQ(from_callback.total_count, 1u);
    EXPECT_EQ(from_callback.last_policy, "Reliability");
  }
  const IncompatibleQos requested = reader.requested_incompatible_qos();
  EXPECT_EQ(requested.total_count, 1u);
  EXPECT_EQ(requested.last_policy, "Reliability");
  EXPECT_EQ(reader.subscription_matched().current_count, 0u);
  EXPECT_FALSE(writer.wait_for_readers(1, 50ms));
}

TEST(QosMismatch, ReaderAskingForDurabilityTheWriterDoesNotOfferIsReported) {
  Participant p(test::test_domain());
  QosProfile transient = profile_for(TopicKind::Status);
  transient.durability = D::TransientLocal;
  Reader<vg_msg_Status> reader(p, transient);
  Writer<vg_msg_Status> writer(p);  // volatile
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (reader.requested_incompatible_qos().total_count == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(writer.offered_incompatible_qos().last_policy, "Durability");
  std::string reported;
  while (reported.empty() && std::chrono::steady_clock::now() < deadline + 5s) {
    for (const auto& m : p.take_qos_mismatches())
      if (m.side == QosMismatch::Side::Reader) reported = describe(m);
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_THAT(reported, HasSubstr("vg/status: incompatible QoS Durability: this reader requests "
                                  "transient local durability; not matched: writer "));
  EXPECT_THAT(reported, HasSubstr("offers volatile durability"));
}

TEST(Liveliness, ReaderSeesAWriterAppearAndGoAway) {
  Participant p(test::test_domain());
  std::atomic<int> alive{-1};
  ReaderEvents events;
  events.on_liveliness_changed = [&](const LivelinessChanged& st) {
    alive.store(static_cast<int>(st.alive_count));
  };
  Reader<vg_msg_Pose4> reader(p, std::nullopt, events);
  {
    Writer<vg_msg_Pose4> writer(p);
    ASSERT_TRUE(writer.wait_for_readers(1, 5s));
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (alive.load() != 1 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(5ms);
    }
    EXPECT_EQ(alive.load(), 1);
    EXPECT_EQ(reader.liveliness_changed().alive_count, 1u);
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (alive.load() != 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(alive.load(), 0);
  EXPECT_EQ(reader.liveliness_changed().alive_count, 0u);
}

}  // namespace
}  // namespace vg::dds
