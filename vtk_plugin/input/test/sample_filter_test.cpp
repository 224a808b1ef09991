#include "vg/input/sample_filter.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "samples_for_tests.hpp"

namespace vg::input {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SampleFilter, AcceptsPlausibleSamples) {
  const SampleFilter f;
  EXPECT_FALSE(f.check(testing::pose6("a", 0, 0.1)).has_value());
  EXPECT_FALSE(f.check(testing::trigger("a", 0, true)).has_value());
  EXPECT_FALSE(f.check(testing::cursor("l", 0, 512, 384)).has_value());
  record::Pose6Sample lost;
  lost.header.device = "a";
  lost.state = record::TrackingState::Lost;
  EXPECT_FALSE(f.check(lost).has_value());
}

TEST(SampleFilter, RejectsNonFiniteAndAbsurdValues) {
  const SampleFilter f(Limits{.max_position_m = 3.0});
  EXPECT_TRUE(f.check(testing::pose6("a", 0, kInf)).has_value());
  EXPECT_TRUE(f.check(testing::pose6("a", 0, 0, 0, 4.0)).has_value());
  auto q = testing::pose6("a", 0, 0.1);
  q.quaternion_wxyz = {2, 0, 0, 0};
  EXPECT_TRUE(f.check(q).has_value());
  EXPECT_TRUE(f.check(testing::cursor("l", 0, 1e7, 10)).has_value());
  auto hidden = testing::cursor("l", 0, 1, 1);
  hidden.screen_px.reset();
  hidden.normalised.reset();
  EXPECT_TRUE(f.check(hidden).has_value());  // visible without a position
}

TEST(SampleFilter, RejectsALostPoseCarryingAPose) {
  auto s = testing::pose6("a", 0, 0.1);
  s.state = record::TrackingState::Lost;
  EXPECT_TRUE(SampleFilter{}.check(s).has_value());
}

}  // namespace
}  // namespace vg::input
