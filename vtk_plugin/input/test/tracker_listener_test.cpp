// Two tracker processes publish different devices on loopback DDS (vg_dds_test_peer
// "publish"); the plugin's listener feeds an InputQueue and per-role DeviceHealth as the
// interactor style does. Killing one tracker marks only the roles of its device lost.
#include "vg/input/tracker_listener.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "vg/dds/participant.hpp"
#include "vg/input/device_health.hpp"

namespace vg::input {
namespace {

using namespace std::chrono_literals;
using Clock = DeviceHealth::Clock;

dds::test::ChildProcess spawn_tracker(const std::string& device) {
  return dds::test::ChildProcess({VG_DDS_PEER_PATH, "publish", device});
}

int test_domain() { return static_cast<int>(dds::domain_from_env(VG_TEST_DOMAIN_DEFAULT)); }

// The render thread's side: roles bound to device ids, as in a scene's "interaction" block.
struct Roles {
  std::map<std::string, std::string> device_of{{"manipulate", "left"}, {"navigate", "right"}};
  // A silence timeout far longer than the DDS lease (500 ms): within this test only the
  // per-device DDS notice can mark a role lost.
  std::map<std::string, DeviceHealth> health{{"manipulate", DeviceHealth(5s)},
                                             {"navigate", DeviceHealth(5s)}};
  std::size_t samples_of_left{0};

  void process(InputQueue& queue) {
    const auto now = Clock::now();
    for (const auto& s : queue.drain()) {
      const auto& h = header_of(s);
      samples_of_left += h.device == "left";
      for (auto& [role, device] : device_of) {
        if (device == h.device)
          health.at(role).on_sample(std::get<record::Pose6Sample>(s).state, now);
      }
    }
    for (const auto& device : queue.take_gone()) {
      for (auto& [role, bound] : device_of) {
        if (bound == device) health.at(role).on_tracker_gone();
      }
    }
  }
  DeviceState state(const std::string& role) const { return health.at(role).state(Clock::now()); }
};

TEST(TrackerListener, KillingOneOfTwoTrackersMarksOnlyItsRolesLost) {
  auto left = spawn_tracker("left");
  auto right = spawn_tracker("right");
  InputQueue queue;
  TrackerListener listener(queue);
  listener.start(test_domain());
  ASSERT_TRUE(listener.running());
  Roles roles;

  auto deadline = Clock::now() + 10s;
  while ((roles.state("manipulate") != DeviceState::Tracking ||
          roles.state("navigate") != DeviceState::Tracking) &&
         Clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    roles.process(queue);
  }
  ASSERT_EQ(roles.state("manipulate"), DeviceState::Tracking);
  ASSERT_EQ(roles.state("navigate"), DeviceState::Tracking);

  right.kill(SIGKILL);  // the tracker of "right" dies without a word
  const auto killed_at = Clock::now();
  ASSERT_EQ(right.wait(), 128 + SIGKILL);
  deadline = killed_at + 900ms;
  while (roles.state("navigate") != DeviceState::Lost && Clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    roles.process(queue);
    EXPECT_EQ(roles.state("manipulate"), DeviceState::Tracking);
  }
  const auto noticed_after = Clock::now() - killed_at;
  EXPECT_EQ(roles.state("navigate"), DeviceState::Lost);
  EXPECT_EQ(queue.counters().devices_gone, 1u);

  // "left" goes on tracking, with samples still arriving.
  const std::size_t left_before = roles.samples_of_left;
  const auto until = Clock::now() + 300ms;
  while (Clock::now() < until) {
    std::this_thread::sleep_for(10ms);
    roles.process(queue);
  }
  EXPECT_EQ(roles.state("manipulate"), DeviceState::Tracking);
  EXPECT_EQ(roles.state("navigate"), DeviceState::Lost);
  EXPECT_GT(roles.samples_of_left, left_before + 5);
  EXPECT_EQ(roles.health.at("manipulate").lost_episodes(Clock::now()), 0u);
  std::printf("role 'navigate' (device right) lost %.0f ms after SIGKILL; 'manipulate' tracking\n",
              std::chrono::duration<double, std::milli>(noticed_after).count());

  // A new tracker for "right" brings the role back.
  auto right_again = spawn_tracker("right");
  deadline = Clock::now() + 10s;
  while (roles.state("navigate") != DeviceState::Tracking && Clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    roles.process(queue);
  }
  EXPECT_EQ(roles.state("navigate"), DeviceState::Tracking);
  listener.stop();
  EXPECT_FALSE(listener.running());
  EXPECT_EQ(listener.rejected(), 0u);
}

// A writer of another process the listener's readers cannot match is named (policy, topic).
TEST(TrackerListener, NamesAWriterItsReadersCannotMatch) {
  InputQueue queue;
  TrackerListener listener(queue);
  listener.start(test_domain());
  EXPECT_EQ(listener.qos_problem(), "");
  // Volatile: the listener's screen reader requests transient local.
  dds::test::ChildProcess peer({VG_DDS_PEER_PATH, "screen-volatile", "odd"});
  const auto deadline = Clock::now() + 10s;
  while (listener.qos_problem().empty() && Clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  const std::string problem = listener.qos_problem();
  EXPECT_NE(problem.find("vg/screen: incompatible QoS Durability"), std::string::npos) << problem;
  EXPECT_NE(problem.find("offers volatile durability"), std::string::npos) << problem;
}

TEST(TrackerListener, StartsAgainAfterAStop) {
  InputQueue queue;
  TrackerListener listener(queue);
  listener.start(test_domain());
  listener.start(test_domain());  // already running: nothing happens
  listener.stop();
  listener.stop();
  listener.start(test_domain());
  EXPECT_TRUE(listener.running());
}

}  // namespace
}  // namespace vg::input
