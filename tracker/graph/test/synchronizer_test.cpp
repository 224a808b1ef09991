#include "vg/graph/synchronizer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace vg::graph {
namespace {

// No participant may start round k+1 before every participant has finished round k.
TEST(Synchronizer, NoParticipantRunsAheadOfTheOthers) {
  constexpr int kThreads = 4, kRounds = 2000;
  Synchronizer sync("sync");
  for (int i = 0; i < kThreads; ++i) sync.add_participant();
  std::vector<std::atomic<int>> rounds(kThreads);
  std::atomic<bool> violated{false};
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        for (int k = 0; k < kRounds; ++k) {
          rounds[t].store(k + 1);
          for (int o = 0; o < kThreads; ++o)
            if (rounds[o].load() < k) violated = true;  // someone is a whole round behind
          ASSERT_TRUE(sync.arrive_and_wait());
        }
      });
  }
  EXPECT_FALSE(violated.load());
  EXPECT_EQ(sync.generation(), static_cast<std::uint64_t>(kRounds));
}

TEST(Synchronizer, WaitsUntilEveryoneHasArrived) {
  Synchronizer sync("sync");
  sync.add_participant();
  sync.add_participant();
  std::atomic<bool> released{false};
  std::jthread first([&] {
    sync.arrive_and_wait();
    released = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(released.load());
  sync.arrive_and_wait();
  first.join();
  EXPECT_TRUE(released.load());
}

TEST(Synchronizer, ADroppedParticipantNoLongerHoldsTheOthers) {
  Synchronizer sync("sync");
  sync.add_participant();
  sync.add_participant();
  std::jthread waiting([&] { EXPECT_TRUE(sync.arrive_and_wait()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  sync.drop_participant();
  waiting.join();
  EXPECT_EQ(sync.participants(), 1);
  EXPECT_TRUE(sync.arrive_and_wait());  // alone now: never waits
}

TEST(Synchronizer, StopWithdrawsTheArrival) {
  Synchronizer sync("sync");
  sync.add_participant();
  sync.add_participant();
  std::stop_source stop;
  std::jthread waiting([&] { EXPECT_FALSE(sync.arrive_and_wait(stop.get_token())); });
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  stop.request_stop();
  waiting.join();
  EXPECT_EQ(sync.generation(), 0u);
}

}  // namespace
}  // namespace vg::graph
