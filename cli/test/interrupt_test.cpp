#include "vg/cli/interrupt.hpp"

#include <csignal>

#include <gtest/gtest.h>

namespace vg::cli {
namespace {

TEST(StopOnInterrupt, SigintAndSigtermSetTheFlagTheToolPolls) {
  const auto& stop = stop_on_interrupt();
  EXPECT_FALSE(stop.load());
  ASSERT_EQ(std::raise(SIGTERM), 0);  // handled: the test process goes on
  EXPECT_TRUE(stop.load());
  EXPECT_EQ(&stop_on_interrupt(), &stop);
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_TRUE(stop.load());
}

}  // namespace
}  // namespace vg::cli
