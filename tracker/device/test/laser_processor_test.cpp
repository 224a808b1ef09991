#include "vg/device/laser_processor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vg/device/device_error.hpp"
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

// A k1 = -0.2 lens (the screen's edges bent, docs/synth.md): with the camera's model the
// outline is undistorted before the sides are fitted and each spot before the homography;
// without it the cursor is off by pixels towards the screen's sides.
TEST(LaserProcessor, TheCameraModelUndoesTheLensBeforeTheHomography) {
  const camera::CameraModel lens =
      camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0, {-0.2, 0.0, 0.0, 0.0});
  synth::Scene scene = synth::make_scene("laser", lens);
  scene.screen->content_contrast = 0.0;  // the geometry alone
  const synth::SyntheticCamera cam(scene);
  LaserProcessing with_lens, no_model;
  with_lens.camera = CameraSource::from_model(lens, "lens");
  no_model.estimate_lens = false;
  LaserProcessor p(with_lens), plain(no_model), self;  // self: k1 from the screen's sides
  double worst = 0, worst_plain = 0, worst_self = 0;
  for (std::int64_t k = 0; k < 70; ++k) {
    const Frame f = frame_of(cam, k);
    const LaserResult r = p.process(f), q = plain.process(f), e = self.process(f);
    if (k < 10) continue;
    ASSERT_TRUE(r.cursor_px && q.cursor_px && e.cursor_px) << k;
    const cv::Point2d truth = cam.truth(k).cursor->screen_px;
    worst = std::max(worst, cv::norm(*r.cursor_px - truth));
    worst_plain = std::max(worst_plain, cv::norm(*q.cursor_px - truth));
    worst_self = std::max(worst_self, cv::norm(*e.cursor_px - truth));
  }
  ASSERT_TRUE(p.calibrated());
  EXPECT_TRUE(p.screen()->lens_corrected);
  EXPECT_FALSE(p.screen()->lens_estimated);
  EXPECT_FALSE(plain.screen()->lens_corrected);
  EXPECT_TRUE(self.screen()->lens_estimated);
  EXPECT_NEAR(self.screen()->plumb_k1, -0.2, 0.03);
  EXPECT_LT(worst_self, 1.0);
  const auto truth = cam.truth(0).screen->corners_px;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(cv::norm(p.screen()->corners_px[i] - truth[i]), 0.5) << i;
    EXPECT_LT(cv::norm(p.screen()->undistorted_corners_px[i] - undistort_pixel(lens, truth[i])),
              0.5)
        << i;
    // The homography takes its own corners to the screen's.
    const cv::Point2d u = p.screen()->undistorted_corners_px[i];
    const cv::Vec3d h = p.screen()->homography * cv::Vec3d(u.x, u.y, 1.0);
    EXPECT_NEAR(h[0] / h[2], i == 1 || i == 2 ? 1024 : 0, 1e-3);
    EXPECT_NEAR(h[1] / h[2], i >= 2 ? 768 : 0, 1e-3);
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_GT(worst_plain, 1.5);
}

// An ideal lens: the sides are straight already, so no k1 is taken from them and the
// processing is the plain homography's.
TEST(LaserProcessor, AnIdealLensGivesNoEstimatedDistortion) {
  const synth::SyntheticCamera cam(synth::make_scene("laser"));
  LaserProcessor p;
  for (std::int64_t k = 0; k < 10; ++k) (void)p.process(frame_of(cam, k));
  ASSERT_TRUE(p.calibrated());
  EXPECT_FALSE(p.screen()->lens_corrected);
  EXPECT_LT(std::abs(p.screen()->plumb_k1), 0.01);
}

TEST(LaserProcessor, ACameraModelForAnotherImageSizeIsADeviceError) {
  LaserProcessing c;
  c.camera = CameraSource::from_model(
      camera::from_fov(800, 600, 37.0 * std::numbers::pi / 180.0, {-0.2, 0.0, 0.0, 0.0}), "x.yaml");
  LaserProcessor p(c);
  const synth::SyntheticCamera cam(synth::make_scene("laser"));
  for (std::int64_t k = 0; k < 9; ++k) (void)p.process(frame_of(cam, k));
  EXPECT_THROW((void)p.process(frame_of(cam, 9)), DeviceError);
}

// A live source may drop frames: with the first two of the scene's ten white frames lost, the
// calibration ends on the eight it has when the slide appears, with the white level of all ten.
TEST(LaserProcessor, DroppedCalibrationFramesKeepTheSlideOutOfTheWhiteLevel) {
  const synth::SyntheticCamera cam(synth::make_scene("laser"));
  LaserProcessor clean;
  for (std::int64_t k = 0; k < 10; ++k) (void)clean.process(frame_of(cam, k));
  ASSERT_TRUE(clean.calibrated());

  LaserProcessor p;
  for (std::int64_t k = 2; k < 10; ++k) EXPECT_FALSE(p.process(frame_of(cam, k)).screen) << k;
  const LaserResult at_slide = p.process(frame_of(cam, 10));
  ASSERT_TRUE(at_slide.screen) << "calibrated on the 8 white frames when the slide appears";
  EXPECT_FALSE(at_slide.cursor_px);
  EXPECT_NEAR(p.screen()->white_dn, clean.screen()->white_dn, 1.0);
  EXPECT_NEAR(p.screen()->noise_dn, clean.screen()->noise_dn, 0.5);
  EXPECT_EQ(p.screen()->spot_threshold, clean.screen()->spot_threshold);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LT(cv::norm(p.screen()->corners_px[i] - clean.screen()->corners_px[i]), 0.1) << i;
  double worst = 0;
  for (std::int64_t k = 11; k < 40; ++k) {
    const LaserResult r = p.process(frame_of(cam, k));
    ASSERT_TRUE(r.cursor_px) << k;
    worst = std::max(worst, cv::norm(*r.cursor_px - cam.truth(k).cursor->screen_px));
  }
  EXPECT_LT(worst, 3.0);

  // Without the change test the slide's frames join the average: another white level.
  LaserProcessing blind;
  blind.calibration_change_fraction = 1.0;
  LaserProcessor q(blind);
  for (std::int64_t k = 2; k < 12; ++k) (void)q.process(frame_of(cam, k));
  ASSERT_TRUE(q.calibrated());
  EXPECT_GT(std::abs(q.screen()->noise_dn - clean.screen()->noise_dn), 0.5);
}

// Fewer than min_calibration_frames white frames before the slide: the calibration restarts
// from the slide: no screen yet, no cursor, and the overlay says why.
TEST(LaserProcessor, TooFewWhiteFramesBeforeTheSlideRestartTheCalibration) {
  const synth::SyntheticCamera cam(synth::make_scene("laser"));
  LaserProcessor p;
  (void)p.process(frame_of(cam, 8));
  (void)p.process(frame_of(cam, 9));
  const LaserResult r = p.process(frame_of(cam, 10));
  EXPECT_FALSE(r.screen);
  EXPECT_NE(r.overlay.state.find("changed during calibration"), std::string::npos)
      << r.overlay.state;
  EXPECT_FALSE(p.calibrated());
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

// A processor calibrated on the "laser" scene (indoor light), and the same screen seen later
// with `ambient_dn` of room light and the laser at `laser` (nullopt: off).
struct Room {
  synth::Scene scene = synth::make_scene("laser");
  LaserProcessor processor;
  explicit Room(LaserProcessing cfg = {}) : processor(cfg) {
    const synth::SyntheticCamera cam(scene);
    for (std::int64_t k = 0; k < 10; ++k) processor.process(frame_of(cam, k));
  }
  synth::SyntheticCamera later(double ambient_dn, std::optional<cv::Point2d> laser,
                               double contrast = 0.3, double level_dn = 170,
                               double icon_px = 0) const {
    synth::Scene s = scene;
    s.sensor.ambient_dn = ambient_dn;
    s.screen->content_contrast = contrast;
    s.screen->level_dn = level_dn;
    if (icon_px > 0) {  // a white disc on the slide at (0.3 W, 0.3 H)
      const cv::Point2d c = s.screen->to_camera({0.3 * 1024, 0.3 * 768});
      s.distractors.push_back({c.x, c.y, icon_px, 170 - level_dn, 0.0, 0.0});
    }
    s.laser_path = [laser](std::int64_t) { return laser; };
    return synth::SyntheticCamera(s);
  }
};

TEST(LaserProcessor, LightsSwitchedOnRaiseTheSpotThresholdWithoutAFalseCursor) {
  Room room;
  ASSERT_TRUE(room.processor.calibrated());
  const int calibrated = room.processor.screen()->spot_threshold;
  // The lights go on (ambient 6 -> 30 DN) on a white slide: with the calibration's threshold
  // the screen's noise passes it; followed, no cursor appears while the laser is off ...
  const auto off = room.later(30, std::nullopt, 0.0);
  for (std::int64_t k = 10; k < 25; ++k) {
    const LaserResult r = room.processor.process(frame_of(off, k));
    EXPECT_FALSE(r.cursor_px.has_value()) << k;
    EXPECT_FALSE(r.washed_out) << k;
    EXPECT_GT(r.spot_threshold, calibrated + 15) << k;
    EXPECT_NEAR(r.background_dn, 200 + 2.6 * 7.4, 6) << k;  // white 170 + 30, its 99.5 %
  }
  // ... and the spot is still found where it is.
  const cv::Point2d at(300, 500);
  const auto on = room.later(30, at, 0.0);
  for (std::int64_t k = 25; k < 35; ++k) {
    const LaserResult r = room.processor.process(frame_of(on, k));
    ASSERT_TRUE(r.cursor_px) << k;
    EXPECT_LT(cv::norm(*r.cursor_px - at), 2.0) << k;
  }
}

// A dark slide (40 DN) whose only bright part is a small white icon (24 px across, ~0.3 % of
// the screen), the lights raised after calibration (6 -> 30 DN): the background's quantile sees
// the dark slide, the threshold sits at the 200 DN floor and the icon (~200 DN) passes it in
// noisy fragments. Spots must then saturate: no false cursor, and the laser on the icon found.
TEST(LaserProcessor, ASmallWhiteIconOnADarkSlideUnderRaisedLightIsNoCursor) {
  const auto icon_frames = [](LaserProcessing cfg, std::optional<cv::Point2d> laser) {
    Room room(cfg);
    const auto later = room.later(30, laser, 0.3, 40, 24);
    std::vector<LaserResult> out;
    for (std::int64_t k = 10; k < 40; ++k)
      out.push_back(room.processor.process(frame_of(later, k)));
    return out;
  };
  int false_cursors = 0;
  for (const LaserResult& r : icon_frames({}, std::nullopt)) {
    EXPECT_EQ(r.spot_threshold, 200);  // the floor
    false_cursors += r.cursor_px.has_value();
  }
  EXPECT_EQ(false_cursors, 0);
  const cv::Point2d on_icon(0.3 * 1024, 0.3 * 768);
  for (const LaserResult& r : icon_frames({}, on_icon)) {
    ASSERT_TRUE(r.cursor_px) << r.frame;
    EXPECT_LT(cv::norm(*r.cursor_px - on_icon), 2.0) << r.frame;
  }
  // Without the saturation demand the icon's fragments give false cursors.
  LaserProcessing unsaturated;
  unsaturated.saturated_at_floor = false;
  int fragments = 0;
  for (const LaserResult& r : icon_frames(unsaturated, std::nullopt))
    fragments += r.cursor_px.has_value();
  EXPECT_GT(fragments, 0);
}

TEST(LaserProcessor, NeitherTheSpotNorAHandDragTheBackground) {
  Room room;
  const auto off = room.later(6, std::nullopt);
  const auto on = room.later(6, cv::Point2d(512, 384));
  LaserResult plain, spot, hand;
  for (std::int64_t k = 10; k < 20; ++k) plain = room.processor.process(frame_of(off, k));
  for (std::int64_t k = 20; k < 30; ++k) spot = room.processor.process(frame_of(on, k));
  ASSERT_TRUE(spot.cursor_px);
  EXPECT_NEAR(spot.background_dn, plain.background_dn, 3);
  EXPECT_NEAR(spot.spot_threshold, plain.spot_threshold, 3);
  // A hand (dark, 40 % of the screen) in front of it, the spot beside it.
  const auto box = cv::boundingRect(std::vector<cv::Point2f>(
      room.processor.screen()->corners_px.begin(), room.processor.screen()->corners_px.end()));
  for (std::int64_t k = 30; k < 40; ++k) {
    Frame f = frame_of(on, k);
    f.image(cv::Rect(box.x, box.y, box.width * 4 / 10, box.height)).setTo(40);
    hand = room.processor.process(f);
  }
  ASSERT_TRUE(hand.cursor_px);
  EXPECT_NEAR(hand.background_dn, plain.background_dn, 3);
  EXPECT_NEAR(hand.spot_threshold, plain.spot_threshold, 3);
}

TEST(LaserProcessor, AWashedOutScreenSaysSoAndGivesNoCursor) {
  Room room;
  const auto sunlit = room.later(60, cv::Point2d(512, 384));
  for (std::int64_t k = 10; k < 20; ++k) {
    const LaserResult r = room.processor.process(frame_of(sunlit, k));
    EXPECT_TRUE(r.washed_out) << k;
    EXPECT_EQ(r.state, TrackingState::Lost);
    EXPECT_FALSE(r.cursor_px.has_value());
    EXPECT_NE(r.overlay.state.find("screen washed out"), std::string::npos) << r.overlay.state;
  }
  // The lights go down again: the cursor comes back within a few frames (the level falls
  // gradually, so the threshold does too).
  const auto indoor = room.later(6, cv::Point2d(512, 384));
  int found = 0;
  for (std::int64_t k = 20; k < 50; ++k)
    found += room.processor.process(frame_of(indoor, k)).cursor_px.has_value();
  EXPECT_GE(found, 25);
}

TEST(LaserProcessor, AFrameOfAnotherSizeAfterCalibrationIsLostNotACursor) {
  Room room;
  Frame f;
  f.image = cv::Mat(240, 320, CV_8UC1, cv::Scalar(255));
  const LaserResult r = room.processor.process(f);
  EXPECT_EQ(r.state, TrackingState::Lost);
  EXPECT_FALSE(r.cursor_px.has_value());
  EXPECT_NE(r.overlay.state.find("calibrated size"), std::string::npos);
}

TEST(LaserProcessor, RefusesABadConfiguration) {
  LaserProcessing cfg;
  cfg.screen_width = 0;
  EXPECT_THROW(LaserProcessor{cfg}, std::invalid_argument);
  LaserProcessing quantile;
  quantile.background_quantile = 1.0;
  EXPECT_THROW(LaserProcessor{quantile}, std::invalid_argument);
  LaserProcessing no_minimum;
  no_minimum.min_calibration_frames = 0;
  EXPECT_THROW(LaserProcessor{no_minimum}, std::invalid_argument);
  LaserProcessing nan_change;
  nan_change.calibration_change_fraction = std::nan("");
  EXPECT_THROW(LaserProcessor{nan_change}, std::invalid_argument);
}

}  // namespace
}  // namespace vg::device
