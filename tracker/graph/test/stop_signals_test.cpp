#include "vg/graph/stop_signals.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

namespace vg::graph {
namespace {

bool wait_until(const std::atomic<int>& v, int expected) {
  for (int i = 0; i < 500 && v.load() != expected; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return v.load() == expected;
}

TEST(StopSignals, SigintAndSigtermReachTheCallbackOutsideTheHandler) {
  std::atomic<int> got{0};
  StopSignals signals([&](int signo) { got = signo; });
  std::raise(SIGINT);
  EXPECT_TRUE(wait_until(got, SIGINT));
  std::raise(SIGTERM);
  EXPECT_TRUE(wait_until(got, SIGTERM));
  EXPECT_EQ(StopSignals::last_signal(), SIGTERM);
}

TEST(StopSignals, OnlyOneInstanceAtATime) {
  StopSignals first([](int) {});
  EXPECT_THROW(StopSignals([](int) {}), std::logic_error);
}

TEST(StopSignals, RestoresThePreviousHandler) {
  static std::atomic<int> previous_got{0};
  auto* old = std::signal(SIGINT, [](int signo) { previous_got = signo; });
  {
    StopSignals signals([](int) {});
  }
  std::raise(SIGINT);  // must reach the handler installed before StopSignals
  EXPECT_EQ(previous_got.load(), SIGINT);
  std::signal(SIGINT, old);
}

}  // namespace
}  // namespace vg::graph
