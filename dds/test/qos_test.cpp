#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;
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
