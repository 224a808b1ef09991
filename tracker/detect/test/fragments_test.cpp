#include "vg/detect/fragments.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace vg::detect {
namespace {

// A target of `area` pixels as a square box around its centre.
Target spot(double u, double v, int area, std::uint8_t peak = 250) {
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(area))));
  const int x0 = static_cast<int>(std::lround(u)) - side / 2;
  const int y0 = static_cast<int>(std::lround(v)) - side / 2;
  return Target{{u, v}, area, cv::Rect(x0, y0, side, side), peak};
}

TEST(Fragments, AHaloFragmentBesideASpotIsDropped) {
  // A 100 px LED (radius 5.6 px: reach 2.5 x 5.6 + 2 = 16 px) and two fragments 8 and 14 px off.
  std::vector<Target> t{spot(100, 100, 100), spot(108, 100, 2, 30), spot(100, 114, 3, 28)};
  EXPECT_EQ(remove_fragments(t, {}), 2);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].centre, cv::Point2d(100, 100));  // dropped: the spot keeps its own centre
  EXPECT_EQ(t[0].area, 100);
}

TEST(Fragments, MergeJoinsTheFragmentsPixelsToTheSpot) {
  std::vector<Target> t{spot(108, 100, 4, 30), spot(100, 100, 96)};
  FragmentRules rules;
  rules.action = FragmentAction::Merge;
  EXPECT_EQ(remove_fragments(t, rules), 1);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].area, 100);
  EXPECT_NEAR(t[0].centre.x, (100.0 * 96 + 108.0 * 4) / 100, 1e-12);
  EXPECT_TRUE((t[0].bbox & spot(108, 100, 4).bbox).area() > 0);
}

TEST(Fragments, LedsOfOneSizeAndFarSmallSpotsAreKept) {
  // Two LEDs of the pattern 15 px apart (L1 beside L2 at a steep tilt), a far LED of a quarter
  // the area 60 px away and a hot pixel pair far from everything: no fragment.
  std::vector<Target> t{spot(100, 100, 100), spot(115, 100, 70), spot(160, 100, 20),
                        spot(300, 300, 2)};
  EXPECT_EQ(remove_fragments(t, {}), 0);
  EXPECT_EQ(t.size(), 4u);
  // A 30 % smaller neighbour is no fragment even when it touches: the area ratio decides.
  std::vector<Target> pair{spot(100, 100, 100), spot(108, 100, 30)};
  EXPECT_EQ(remove_fragments(pair, {}), 0);
  // A small LED as bright as a lamp beside it (a 400 px disc, reach 30 px) is a light of its
  // own, not the lamp's fragment: the peak ratio decides.
  std::vector<Target> lamp{spot(100, 100, 400, 255), spot(125, 100, 8, 230)};
  EXPECT_EQ(remove_fragments(lamp, {}), 0);
}

TEST(Fragments, AFragmentIsNoHostAndOrderIsKept) {
  // A 16 px target beside a 100 px spot is its fragment; a 2 px one beside that fragment (but
  // beyond the spot's reach) stays: a fragment never hosts another.
  std::vector<Target> t{spot(50, 50, 5), spot(100, 100, 100), spot(112, 100, 16, 60),
                        spot(119, 100, 2, 30), spot(10, 10, 40)};
  EXPECT_EQ(remove_fragments(t, {}), 1);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].area, 5);
  EXPECT_EQ(t[1].area, 100);
  EXPECT_EQ(t[2].area, 2);
  EXPECT_EQ(t[3].area, 40);
}

TEST(Fragments, DisabledUnusableAndBadRules) {
  std::vector<Target> t{spot(100, 100, 100), spot(106, 100, 2)};
  FragmentRules off;
  off.enabled = false;
  EXPECT_EQ(remove_fragments(t, off), 0);
  std::vector<Target> nan{spot(100, 100, 100), spot(106, 100, 2)};
  nan[1].centre.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(remove_fragments(nan, {}), 0);  // left alone (identification ignores it)
  FragmentRules bad;
  bad.max_area_ratio = 1.5;
  EXPECT_THROW(remove_fragments(t, bad), std::invalid_argument);
  bad = {};
  bad.reach_radii = -1;
  EXPECT_STRNE(fragment_rules_problem(bad), "");
  EXPECT_STREQ(fragment_rules_problem({}), "");
}

}  // namespace
}  // namespace vg::detect
