#include "vg/device/laser_processor.hpp"

#include <gtest/gtest.h>

#include "vg/device/screen_corners.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

Frame frame_of(const synth::SyntheticCamera& cam, std::int64_t k) {
  synth::SyntheticFrame f = cam.render(k);
  Frame out;
  out.image = f.image;
  out.index = k;
  out.capture_ns = f.truth.stamp_ns;
  return out;
}

TEST(LaserProcessor, CalibratesFromTheWhiteFramesThenFollowsTheSpot) {
  const synth::SyntheticCamera cam(synth::make_scene("laser"));
  LaserProcessor p;
  for (std::int64_t k = 0; k < 10; ++k) {
    const LaserResult r = p.process(frame_of(cam, k));
    EXPECT_TRUE(r.calibration_frame());
    EXPECT_FALSE(r.cursor_px.has_value());
    EXPECT_EQ(r.screen.has_value(), k == 9) << k;
  }
  ASSERT_TRUE(p.calibrated());
  const auto truth_corners = cam.truth(0).screen->corners_px;
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LT(cv::norm(p.screen()->corners_px[i] - truth_corners[i]), 0.5) << i;
  double worst = 0;
  for (std::int64_t k = 10; k < 40; ++k) {
    const LaserResult r = p.process(frame_of(cam, k));
    ASSERT_EQ(r.state, TrackingState::Tracking) << k;
    ASSERT_TRUE(r.cursor_px);
    EXPECT_EQ(r.capture_ns, cam.truth(k).stamp_ns);
    worst = std::max(worst, cv::norm(*r.cursor_px - cam.truth(k).cursor->screen_px));
  }
  EXPECT_LT(worst, 3.0);
}

TEST(LaserProcessor, NoScreenMeansStillInitialisingAndBadImagesNeverCrash) {
  LaserProcessing cfg;
  cfg.calibration_frames = 2;
  LaserProcessor p(cfg);
  Frame dark;
  dark.image = cv::Mat::zeros(480, 640, CV_8UC1);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p.process(dark).state, TrackingState::Initialising);
  EXPECT_FALSE(p.calibrated());
  EXPECT_EQ(p.process(Frame{}).state, TrackingState::Initialising);
  EXPECT_FALSE(find_screen_corners(cv::Mat()).has_value());
}

TEST(LaserProcessor, RefusesABadConfiguration) {
  LaserProcessing cfg;
  cfg.screen_width = 0;
  EXPECT_THROW(LaserProcessor{cfg}, std::invalid_argument);
}

}  // namespace
}  // namespace vg::device
