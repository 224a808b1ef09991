#include <vector>

#include <gtest/gtest.h>

#include "vg/identify/trigger_debouncer.hpp"

namespace vg::identify {
namespace {

// Feeds a lit sequence ('1' lit, '0' dark, '-' pattern lost) and collects the edges.
std::vector<TriggerEdge> run(TriggerDebouncer& d, const std::string& seq) {
  std::vector<TriggerEdge> edges;
  for (std::size_t f = 0; f < seq.size(); ++f) {
    std::optional<bool> lit;
    if (seq[f] != '-') lit = seq[f] == '1';
    if (auto e = d.update(static_cast<std::int64_t>(f), lit)) edges.push_back(*e);
  }
  return edges;
}

TEST(TriggerDebouncer, WithoutDebouncingTheEdgeIsOnTheFrameOfTheChange) {
  TriggerDebouncer d(1);
  const auto e = run(d, "0001111000");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].pressed);
  EXPECT_EQ(e[0].frame, 3);
  EXPECT_FALSE(e[1].pressed);
  EXPECT_EQ(e[1].frame, 7);
  EXPECT_EQ(e[1].first_seen_frame, 7);
}

TEST(TriggerDebouncer, DebouncedEdgesComeOneFrameLater) {
  TriggerDebouncer d;  // default: two agreeing frames
  const auto e = run(d, "0001111000");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].frame, 4);
  EXPECT_EQ(e[0].first_seen_frame, 3);
  EXPECT_EQ(e[1].frame, 8);
  EXPECT_FALSE(d.pressed());
}

TEST(TriggerDebouncer, DebouncingSuppressesOneFrameGlitches) {
  TriggerDebouncer d(2);
  EXPECT_TRUE(run(d, "0010001000").empty());
  TriggerDebouncer held(2);
  const auto e = run(held, "0111101111");  // a one-frame dropout while held
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].pressed);
  EXPECT_EQ(e[0].frame, 2);
}

TEST(TriggerDebouncer, LostFramesCarryNoEvidence) {
  TriggerDebouncer d(2);
  const auto e = run(d, "01-1--0-0");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].frame, 3);
  EXPECT_EQ(e[0].first_seen_frame, 1);
  EXPECT_EQ(e[1].frame, 8);
  TriggerDebouncer none(1);
  EXPECT_TRUE(run(none, "-----").empty());
}

TEST(TriggerDebouncer, RejectsBadConfirmCount) {
  EXPECT_THROW(TriggerDebouncer(0), std::invalid_argument);
  EXPECT_THROW(TriggerDebouncer(17), std::invalid_argument);
}

}  // namespace
}  // namespace vg::identify
