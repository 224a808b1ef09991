// ROI tracking of the laser spot against the full search on the same rendered frames: ROI
// never loses a frame that the full search keeps, and gives the same cursor.
#include <gtest/gtest.h>

#include <optional>

#include "vg/device/laser_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

// The "laser" scene's sweep, with the laser switched off for a while and jumping across the
// screen (a new slide pointed at): the cases where the window must give way to the full search.
synth::Scene sweep_with_gaps() {
  synth::Scene s = synth::make_scene("laser");
  const auto sweep = s.laser_path;
  s.laser_path = [sweep](std::int64_t k) -> std::optional<cv::Point2d> {
    if (k >= 100 && k < 110) return std::nullopt;               // off
    if (k >= 150 && k < 160) return cv::Point2d(100.0, 650.0);  // jumped
    if (k >= 160 && k < 170) return cv::Point2d(900.0, 100.0);  // and again
    return sweep(k);
  };
  return s;
}

TEST(LaserRoi, NeverLosesAFrameTheFullSearchKeepsAndGivesTheSameCursor) {
  const synth::SyntheticCamera cam(sweep_with_gaps());
  LaserProcessing with_roi;
  with_roi.roi.enabled = true;
  LaserProcessor full, roi(with_roi);
  int from_roi = 0, tracked = 0;
  for (std::int64_t k = 0; k < cam.scene().frame_count(); ++k) {
    const synth::SyntheticFrame f = cam.render(k);
    const Frame frame{f.image, k, f.truth.stamp_ns, {}};
    const LaserResult a = full.process(frame);
    const LaserResult b = roi.process(frame);
    ASSERT_EQ(a.cursor_px.has_value(), b.cursor_px.has_value()) << k;
    EXPECT_EQ(a.state, b.state) << k;
    if (!a.cursor_px) continue;
    ++tracked;
    from_roi += b.from_roi;
    EXPECT_NEAR(a.cursor_px->x, b.cursor_px->x, 1e-6) << k;
    EXPECT_NEAR(a.cursor_px->y, b.cursor_px->y, 1e-6) << k;
  }
  EXPECT_EQ(tracked, 300 - 10);  // every frame with the laser on
  // The window serves every frame but the first after calibration, after the gap and after
  // each of the three jumps (frames 10, 110, 150, 160, 170).
  EXPECT_EQ(from_roi, tracked - 5);
}

}  // namespace
}  // namespace vg::device
