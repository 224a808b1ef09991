// DDS between two processes on loopback: this test and vg_dds_test_peer (spawned).
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "test_domain.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

test::ChildProcess spawn_peer(const std::vector<std::string>& args) {
  std::vector<std::string> argv;
  argv.reserve(args.size() + 1);
  argv.emplace_back(VG_DDS_PEER_PATH);
  for (const auto& a : args) argv.push_back(a);
  return test::ChildProcess(argv);
}

vg_msg_Pose6 ping(std::int64_t frame) {
  record::Pose6Sample s;
  s.header = {"ping", frame, 1'000'000 + frame, 2'000'000 + frame};
  s.state = record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.001 * static_cast<double>(frame), -0.125, 0.75};
  s.quaternion_wxyz = std::array<double, 4>{0.5, -0.5, 0.5, -0.5};
  s.euler_deg = std::array<double, 3>{-90, 0, 90};
  s.leds = 5;
  s.reproj_px = 0.0625;
  return to_wire(s);
}

TEST(TwoProcesses, PoseSamplesMakeARoundTripThroughAnotherProcess) {
  auto peer = spawn_peer({"echo"});
  Participant p(test::test_domain());
  Reader<vg_msg_Pose6> reader(p);
  Writer<vg_msg_Pose6> writer(p);
  // Our reader matches our own writer and the peer's; our writer our reader and the peer's.
  ASSERT_TRUE(writer.wait_for_readers(2, 10s)) << "the peer never showed up";
  const auto matched_deadline = Clock::now() + 10s;
  while (reader.subscription_matched().current_count < 2 && Clock::now() < matched_deadline) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(reader.subscription_matched().current_count, 2u);

  constexpr int kSamples = 50;
  int answered = 0;
  for (int frame = 0; frame < kSamples; ++frame) {
    const vg_msg_Pose6 sent = ping(frame);
    std::optional<vg_msg_Pose6> back;
    for (int attempt = 0; attempt < 5 && !back; ++attempt) {  // best effort: may resend
      writer.write(sent);
      const auto deadline = Clock::now() + 500ms;
      while (!back && Clock::now() < deadline) {
        if (!reader.wait_for_data(50ms)) continue;
        auto pong = reader.take_latest("pong");
        if (pong && pong->frame == frame) back = pong;
      }
    }
    ASSERT_TRUE(back.has_value()) << "no answer to frame " << frame;
    ++answered;
    EXPECT_EQ(back->capture_ns, sent.capture_ns);
    EXPECT_EQ(back->publish_ns, sent.publish_ns);
    EXPECT_EQ(back->state, vg_msg_TRACKING);
    EXPECT_EQ(std::memcmp(back->position_m, sent.position_m, sizeof sent.position_m), 0);
    EXPECT_EQ(std::memcmp(back->quaternion_wxyz, sent.quaternion_wxyz, sizeof sent.quaternion_wxyz),
              0);
    EXPECT_EQ(back->leds_seen, 5);
    EXPECT_EQ(back->reproj_px, 0.0625);
  }
  EXPECT_EQ(answered, kSamples);
  vg_msg_Pose6 stop = ping(0);
  stop.frame = -1;
  writer.write(stop);
}

TEST(TwoProcesses, LivelinessLossIsReportedSoonAfterTheWriterIsKilled) {
  auto peer = spawn_peer({"publish", "mouse6d"});
  Participant p(test::test_domain());
  std::atomic<int> alive{-1};
  ReaderEvents events;
  events.on_liveliness_changed = [&](const LivelinessChanged& st) {
    alive.store(static_cast<int>(st.alive_count));
  };
  // What every reader of the project requests: no lease; the writer's 500 ms lease decides.
  const QosProfile requested = reader_profile_for(TopicKind::Pose6);
  ASSERT_FALSE(requested.liveliness_lease.has_value());
  Reader<vg_msg_Pose6> reader(p, requested, events);

  // The peer publishes every 20 ms: wait for its data and an alive writer.
  auto deadline = Clock::now() + 10s;
  bool got_data = false;
  while ((!got_data || alive.load() != 1) && Clock::now() < deadline) {
    if (reader.wait_for_data(50ms))
      got_data = reader.take_latest("mouse6d").has_value() || got_data;
  }
  ASSERT_TRUE(got_data);
  ASSERT_EQ(alive.load(), 1);

  peer.kill(SIGKILL);  // no goodbye message: only the lease can tell
  const auto killed_at = Clock::now();
  EXPECT_EQ(peer.wait(), 128 + SIGKILL);
  deadline = killed_at + 5s;
  while (alive.load() != 0 && Clock::now() < deadline) std::this_thread::sleep_for(5ms);
  const auto noticed_after = Clock::now() - killed_at;
  EXPECT_EQ(alive.load(), 0) << "liveliness loss not reported";
  EXPECT_LT(noticed_after, 2s);
  EXPECT_EQ(reader.liveliness_changed().alive_count, 0u);
  std::printf("liveliness loss noticed %.0f ms after SIGKILL (lease %lld ms)\n",
              std::chrono::duration<double, std::milli>(noticed_after).count(),
              static_cast<long long>(kStreamLivelinessLease.count()));
}

TEST(TwoProcesses, AKilledWriterMarksOnlyItsOwnDevicesGone) {
  auto left = spawn_peer({"publish", "left"});
  auto right = spawn_peer({"publish", "right"});
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Pose6});
  std::vector<SampleSubscriber::DeviceGone> gone;
  std::set<std::string> seen;
  auto deadline = Clock::now() + 10s;
  while (seen.size() < 2 && Clock::now() < deadline) {
    sub.wait(50ms);
    for (const auto& s : sub.take_all(gone))
      seen.insert(std::get<record::Pose6Sample>(s).header.device);
  }
  ASSERT_EQ(seen, (std::set<std::string>{"left", "right"}));
  EXPECT_TRUE(gone.empty());

  right.kill(SIGKILL);  // no goodbye: only its lease can tell
  const auto killed_at = Clock::now();
  EXPECT_EQ(right.wait(), 128 + SIGKILL);
  std::size_t left_after_kill = 0;
  deadline = killed_at + 5s;
  while (gone.empty() && Clock::now() < deadline) {
    sub.wait(50ms);
    for (const auto& s : sub.take_all(gone)) {
      left_after_kill += std::get<record::Pose6Sample>(s).header.device == "left";
    }
  }
  const auto noticed_after = Clock::now() - killed_at;
  ASSERT_EQ(gone.size(), 1u) << "the killed writer's device was not reported gone";
  EXPECT_EQ(gone[0].device, "right");
  EXPECT_EQ(gone[0].topic, TopicKind::Pose6);
  EXPECT_LT(noticed_after, 2s);
  // The other tracker goes on and is never reported gone.
  const auto until = Clock::now() + 300ms;
  while (Clock::now() < until) {
    sub.wait(20ms);
    for (const auto& s : sub.take_all(gone)) {
      left_after_kill += std::get<record::Pose6Sample>(s).header.device == "left";
    }
  }
  EXPECT_EQ(gone.size(), 1u);
  EXPECT_GT(left_after_kill, 5u);
  std::printf("device 'right' reported gone %.0f ms after SIGKILL; 'left' kept publishing\n",
              std::chrono::duration<double, std::milli>(noticed_after).count());
}

long resident_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      status >> kb;
      return kb;
    }
    std::getline(status, key);
  }
  return -1;
}

// A peer that invents device ids (docs/reliability.md, DDS peers): the reader holds at most
// kMaxReaderInstances of them, counts the samples it refuses, and frees them when the peer goes.
TEST(TwoProcesses, APeerInventingDeviceIdsIsBoundedAndItsIdsAreFreedWhenItGoes) {
  constexpr long kIds = 50'000;  // unbounded, the reader would grow by about 35 MB
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Pose6});
  const long rss_before = resident_kb();
  auto flood = spawn_peer({"flood-ids", std::to_string(kIds)});
  std::set<std::string> seen;
  std::vector<SampleSubscriber::DeviceGone> gone;
  const auto take = [&] {
    sub.wait(20ms);
    for (const auto& s : sub.take_all(gone))
      seen.insert(std::get<record::Pose6Sample>(s).header.device);
  };
  ASSERT_EQ(flood.read_line(), std::optional<std::string>("flooded"));
  for (const auto until = Clock::now() + 500ms; Clock::now() < until;) take();
  const long grown_kb = resident_kb() - rss_before;
  const std::uint64_t refused = sub.refused_over_instance_limit();
  EXPECT_LE(seen.size(), static_cast<std::size_t>(kMaxReaderInstances));
  EXPECT_GT(seen.size(), 0u);
  EXPECT_GE(refused + seen.size(), static_cast<std::uint64_t>(kIds) / 2)
      << "most of the flood should have reached the reader and been counted";
  EXPECT_LT(grown_kb, 8 * 1024);

  // The peer goes: its ids are reported gone once each, and a new device gets in again.
  flood.kill(SIGKILL);
  flood.wait();
  auto legit = spawn_peer({"publish", "legit"});
  for (const auto deadline = Clock::now() + 10s; !seen.count("legit") && Clock::now() < deadline;)
    take();
  EXPECT_TRUE(seen.count("legit")) << "a new device after the flood never got in";
  std::set<std::string> gone_ids;
  for (const auto& g : gone) gone_ids.insert(g.device);
  EXPECT_EQ(gone_ids.size(), gone.size()) << "a device reported gone twice";
  EXPECT_GE(gone.size(), seen.size() - 1);  // every flood id the reader held (not "legit")
  std::printf("%ld invented ids: %zu held, %llu samples refused, reader grew %ld kB; %zu gone\n",
              kIds, seen.size() - 1, static_cast<unsigned long long>(refused), grown_kb,
              gone.size());
}

// A writer that offers no lease (another vendor's default) is noticed gone when its
// participant's lease (Discovery/LeaseDuration of the shipped configuration) runs out.
TEST(TwoProcesses, AKilledWriterWithoutALeaseIsNoticedByTheParticipantLease) {
  auto peer = spawn_peer({"publish-no-lease", "foreign"});
  Participant p(test::test_domain());
  SampleSubscriber sub(p, {TopicKind::Pose6});
  std::vector<SampleSubscriber::DeviceGone> gone;
  std::size_t received = 0;
  auto deadline = Clock::now() + 10s;
  while (received == 0 && Clock::now() < deadline) {
    sub.wait(50ms);
    received += sub.take_all(gone).size();
  }
  ASSERT_GT(received, 0u) << "the writer without a lease was not matched";
  EXPECT_TRUE(p.take_qos_mismatches().empty());

  peer.kill(SIGKILL);
  const auto killed_at = Clock::now();
  EXPECT_EQ(peer.wait(), 128 + SIGKILL);
  deadline = killed_at + 5s;
  while (gone.empty() && Clock::now() < deadline) {
    sub.wait(20ms);
    sub.take_all(gone);
  }
  const auto noticed_after = Clock::now() - killed_at;
  ASSERT_EQ(gone.size(), 1u) << "the killed participant was not noticed within 5 s";
  EXPECT_EQ(gone[0].device, "foreign");
  EXPECT_LT(noticed_after, 2s);
  std::printf("writer without a lease reported gone %.0f ms after SIGKILL (participant lease)\n",
              std::chrono::duration<double, std::milli>(noticed_after).count());
}

TEST(TwoProcesses, LateReaderGetsTheTransientLocalScreenCalibration) {
  auto peer = spawn_peer({"screen", "laser"});
  ASSERT_EQ(peer.read_line(), "published");
  Participant p(test::test_domain());
  Reader<vg_msg_Screen> reader(p);  // created after the sample was written
  std::optional<vg_msg_Screen> got;
  const auto deadline = Clock::now() + 10s;
  while (!got && Clock::now() < deadline) {
    if (reader.wait_for_data(100ms)) got = reader.take_latest("laser");
  }
  ASSERT_TRUE(got.has_value());
  const auto s = from_wire(*got);
  EXPECT_EQ(s.header.frame, 9);
  EXPECT_EQ(s.corners_px[2][0], 610);
  EXPECT_EQ(s.homography[0], 1.7);
  EXPECT_EQ(s.camera_width, 640);
}

}  // namespace
}  // namespace vg::dds
