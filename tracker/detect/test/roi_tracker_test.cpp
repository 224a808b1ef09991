#include "vg/detect/roi_tracker.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "draw.hpp"
#include "vg/detect/blob_detector.hpp"

namespace vg::detect {
namespace {

cv::Mat frame_with(const std::vector<cv::Point2d>& centres) {
  cv::Mat img = testing::blank(320, 240, 5);
  for (const auto& c : centres) {
    cv::circle(
        img,
        cv::Point(static_cast<int>(std::lround(c.x * 16)), static_cast<int>(std::lround(c.y * 16))),
        4 * 16, cv::Scalar(230), cv::FILLED, cv::LINE_AA, 4);
  }
  return img;
}

DetectParams params() {
  DetectParams p;
  p.threshold = 60;
  p.min_area = 4;
  return p;
}

TEST(RoiTracker, AcquiresThenSearchesSmallWindowsAroundThePrediction) {
  BlobDetector det(params());
  RoiTrackerParams rp;
  rp.expected_targets = 2;
  RoiTracker tracker(det, rp);
  const double dt = 1.0 / 60.0;
  for (int f = 0; f < 60; ++f) {
    const cv::Point2d a(40.0 + 2.3 * f, 60.0 + 0.7 * f);
    const cv::Point2d b(250.0 - 1.1 * f, 180.0 - 1.9 * f);
    const auto tracks = tracker.update(frame_with({a, b}), dt);
    ASSERT_EQ(tracks.size(), 2u) << "frame " << f;
    EXPECT_EQ(tracker.phase(), TrackPhase::tracking);
    // Identities are kept: track 0 is the one acquired first (a is above b in raster order).
    EXPECT_NEAR(tracks[0].position.x, a.x, 0.2);
    EXPECT_NEAR(tracks[0].position.y, a.y, 0.2);
    EXPECT_NEAR(tracks[1].position.x, b.x, 0.2);
    EXPECT_EQ(tracks[0].id, 0);
    EXPECT_EQ(tracks[1].id, 1);
    if (f > 0) {
      ASSERT_EQ(tracker.windows().size(), 2u);
      for (const cv::Rect& w : tracker.windows()) EXPECT_LT(w.area(), 30 * 30);
    }
    if (f > 2) {
      EXPECT_NEAR(tracks[0].velocity.x, 2.3 / dt, 20.0);
    }
  }
  EXPECT_EQ(tracker.acquisitions(), 1);
}

TEST(RoiTracker, FallsBackToFullFrameWhenATargetIsLost) {
  BlobDetector det(params());
  RoiTracker tracker(det, {});
  EXPECT_EQ(tracker.update(frame_with({{100, 100}})).size(), 1u);
  EXPECT_EQ(tracker.update(frame_with({{101, 100}})).size(), 1u);
  // The target jumps far away: the window misses it, the same frame is searched whole.
  const auto tracks = tracker.update(frame_with({{250, 200}}));
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].position.x, 250.0, 0.2);
  EXPECT_EQ(tracker.acquisitions(), 2);
  // Gone entirely: lost, and nothing invented.
  EXPECT_TRUE(tracker.update(frame_with({})).empty());
  EXPECT_EQ(tracker.phase(), TrackPhase::acquiring);
  EXPECT_TRUE(tracker.update(cv::Mat()).empty());
  EXPECT_EQ(tracker.last_status(), DetectStatus::bad_input);
  // Back again: re-acquired.
  EXPECT_EQ(tracker.update(frame_with({{60, 50}})).size(), 1u);
}

TEST(RoiTracker, AcquisitionNeedsTheExpectedCount) {
  BlobDetector det(params());
  RoiTrackerParams rp;
  rp.expected_targets = 2;
  RoiTracker tracker(det, rp);
  EXPECT_TRUE(tracker.update(frame_with({{100, 100}})).empty());
  EXPECT_TRUE(tracker.update(frame_with({{100, 100}, {150, 100}, {200, 100}})).empty());
  EXPECT_EQ(tracker.update(frame_with({{100, 100}, {150, 100}})).size(), 2u);
}

}  // namespace
}  // namespace vg::detect
