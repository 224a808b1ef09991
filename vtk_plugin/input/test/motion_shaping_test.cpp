#include "vg/input/motion_shaping.hpp"

#include <gtest/gtest.h>

namespace vg::input {
namespace {

TEST(MotionShaping, DeadZoneIsZeroInsideAndContinuousOutside) {
  EXPECT_EQ(apply_dead_zone({0.01, 0, 0}, 0.02), (Vec3{0, 0, 0}));
  const Vec3 v = apply_dead_zone({0.05, 0, 0}, 0.02);
  EXPECT_NEAR(v[0], 0.03, 1e-12);
  EXPECT_NEAR(length(apply_dead_zone({0.0201, 0, 0}, 0.02)), 0.0001, 1e-9);
}

TEST(MotionShaping, FlyVelocityHasGainAndSpeedLimit) {
  const Vec3 slow = fly_velocity({0, 0.06, 0}, 0.02, 2.0, 1.0);
  EXPECT_NEAR(slow[1], 0.08, 1e-12);
  const Vec3 fast = fly_velocity({0, 0, -2.0}, 0.02, 2.0, 1.0);
  EXPECT_NEAR(length(fast), 1.0, 1e-12);
  EXPECT_LT(fast[2], 0);
}

TEST(MotionShaping, StepLimit) {
  const Vec3 s = limit_step({3, 4, 0}, 1.0, 0.5);
  EXPECT_NEAR(length(s), 0.5, 1e-12);
  EXPECT_NEAR(s[0], 0.3, 1e-12);
  EXPECT_EQ(limit_step({0.1, 0, 0}, 1.0, 0.5), (Vec3{0.1, 0, 0}));
}

}  // namespace
}  // namespace vg::input
