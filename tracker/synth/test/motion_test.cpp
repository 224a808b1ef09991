#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "vg/synth/motion.hpp"

namespace vg::synth {
namespace {

TEST(Motion, GridVisitsTwentyFivePointsAtThreeDepths) {
  GridSpec g;
  g.half_extent_x_m = 0.1;
  g.half_extent_y_m = 0.05;
  g.depths_m = {0.3, 0.6, 0.9};
  g.ry_deg = 12.0;
  g.frames_per_point = 4;
  const Motion m = grid_motion(g);
  ASSERT_EQ(m.frame_count(), 25 * 3 * 4);
  std::set<std::pair<long, long>> plane_points;
  std::set<long> depths;
  for (std::int64_t f = 0; f < m.frame_count(); ++f) {
    const MotionSample s = m.at(static_cast<double>(f));
    // Held for frames_per_point frames.
    EXPECT_TRUE(s.pose.t.isApprox(grid_pose(g, f / 4).t));
    plane_points.emplace(std::lround(s.pose.t.x() * 1e4), std::lround(s.pose.t.y() * 1e4));
    depths.insert(std::lround(s.pose.t.z() * 1e4));
    EXPECT_NEAR(s.pose.euler_deg()[1], 12.0, 1e-9);
  }
  EXPECT_EQ(plane_points.size(), 25u);
  EXPECT_EQ(depths, (std::set<long>{3000, 6000, 9000}));
  // Uniform spacing, covering the extent: X fastest, then Y, then depth.
  EXPECT_NEAR(grid_pose(g, 0).t.x(), -0.1, 1e-12);
  EXPECT_NEAR(grid_pose(g, 1).t.x(), -0.05, 1e-12);
  EXPECT_NEAR(grid_pose(g, 4).t.x(), 0.1, 1e-12);
  EXPECT_NEAR(grid_pose(g, 5).t.y(), -0.025, 1e-12);
  EXPECT_NEAR(grid_pose(g, 24).t.y(), 0.05, 1e-12);
  EXPECT_NEAR(grid_pose(g, 25).t.z(), 0.6, 1e-12);
  EXPECT_NEAR(grid_pose(g, 12).t.x(), 0.0, 1e-12);
}

TEST(Motion, GridExtentScalesWithDepthFromAReferenceDepth) {
  GridSpec g;
  g.half_extent_x_m = 0.03;
  g.half_extent_y_m = 0.02;
  g.depths_m = {0.25, 0.30, 0.35};
  g.extent_reference_depth_m = 0.30;
  EXPECT_NEAR(grid_pose(g, 0).t.x(), -0.025, 1e-12);  // 25 cm: 5/6 of the extent
  EXPECT_NEAR(grid_pose(g, 24).t.y(), 0.02 * 25 / 30, 1e-12);
  EXPECT_NEAR(grid_pose(g, 29).t.x(), 0.03, 1e-12);   // 30 cm: as given
  EXPECT_NEAR(grid_pose(g, 74).t.x(), 0.035, 1e-12);  // 35 cm
  g.extent_reference_depth_m = -1;
  EXPECT_THROW(grid_motion(g), std::invalid_argument);
}

TEST(Motion, LissajousIsSmoothPeriodicAndHasTheStatedSpeed) {
  LissajousSpec l;
  l.period_frames = 300.0;
  l.trigger_period = 60;
  l.trigger_on = 15;
  const Motion m = lissajous_motion(l, 300);
  const MotionSample a = m.at(0.0), b = m.at(300.0);
  EXPECT_TRUE(a.pose.t.isApprox(b.pose.t, 1e-9));
  EXPECT_TRUE(a.pose.R.isApprox(b.pose.R, 1e-9));
  double max_step = 0.0;
  for (int f = 1; f < 300; ++f)
    max_step = std::max(max_step, (m.at(f).pose.t - m.at(f - 1).pose.t).norm());
  const double peak = lissajous_peak_speed(l, 60.0);
  EXPECT_NEAR(max_step * 60.0, peak, 0.02 * peak);
  // Speeding up doubles the speed.
  LissajousSpec fast = l;
  fast.period_frames = 150.0;
  EXPECT_NEAR(lissajous_peak_speed(fast, 60.0), 2.0 * peak, 1e-3 * peak);
  int pressed = 0;
  for (int f = 0; f < 300; ++f) pressed += m.at(f).trigger ? 1 : 0;
  EXPECT_EQ(pressed, 5 * 15);
  EXPECT_TRUE(m.at(0).trigger);
  EXPECT_FALSE(m.at(15).trigger);
}

TEST(Motion, BadSpecsAreRefused) {
  GridSpec g;
  g.depths_m = {};
  EXPECT_THROW(grid_motion(g), std::invalid_argument);
  g.depths_m = {-1.0};
  EXPECT_THROW(grid_motion(g), std::invalid_argument);
  LissajousSpec l;
  l.period_frames = 0.0;
  EXPECT_THROW(lissajous_motion(l, 10), std::invalid_argument);
}

}  // namespace
}  // namespace vg::synth
