#include "vg/input/dwell_detector.hpp"

#include <gtest/gtest.h>

namespace vg::input {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(DwellDetector, FiresOnceAfterTheDwellTime) {
  DwellDetector d(1.0, 10.0);
  EXPECT_FALSE(d.update(100, 100, 0));
  EXPECT_FALSE(d.update(103, 98, 500 * kMs));
  EXPECT_TRUE(d.update(101, 101, 1000 * kMs));
  EXPECT_FALSE(d.update(101, 101, 1500 * kMs));  // once per dwell
}

TEST(DwellDetector, MovingAwayRestartsTheDwell) {
  DwellDetector d(1.0, 10.0);
  d.update(100, 100, 0);
  EXPECT_FALSE(d.update(150, 100, 900 * kMs));
  EXPECT_FALSE(d.update(150, 100, 1500 * kMs));
  EXPECT_TRUE(d.update(151, 100, 1900 * kMs));
}

TEST(DwellDetector, ZeroDwellDisables) {
  DwellDetector d(0.0, 10.0);
  EXPECT_FALSE(d.update(1, 1, 0));
  EXPECT_FALSE(d.update(1, 1, 10'000 * kMs));
}

}  // namespace
}  // namespace vg::input
