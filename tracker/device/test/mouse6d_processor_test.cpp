#include "vg/device/mouse6d_processor.hpp"

#include <gtest/gtest.h>

#include "mouse6d_test_scenes.hpp"
#include "vg/device/device_error.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

synth::Scene static_scene(std::vector<double> distortion, bool trigger_from = false) {
  synth::Scene s = synth::make_scene(
      "mouse6d-static",
      camera::from_fov(640, 480, 37.0 * 3.14159265358979323846 / 180.0, distortion));
  const synth::Pose pose = synth::Pose::from_euler_deg(15, -10, 20, {0.01, -0.01, 0.3});
  if (trigger_from) {
    // Button up for frames 0-4, pressed from frame 5 on.
    s.motion = synth::Motion("press", 12, [pose](double t) {
      return synth::MotionSample{pose, t >= 5};
    });
  } else {
    s.motion = synth::static_motion(pose, 3);
  }
  return s;
}

using test_scenes::frame_of;
using test_scenes::true_camera;

void expect_pose_near_truth(const Mouse6dResult& r, const synth::FrameTruth& t, double mm,
                            double deg) {
  ASSERT_TRUE(r.tracking()) << r.overlay.state;
  ASSERT_TRUE(r.pose && r.raw_pose);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.pose->position_m[i], t.pose->t[i], mm * 1e-3);
  const auto e = t.pose->euler_deg();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.pose->euler_deg[i], e[static_cast<std::size_t>(i)], deg);
}

TEST(Mouse6dProcessor, CalibratedOnADistortedLens) {
  const synth::Scene s = static_scene({-0.2, 0, 0, 0, 0});
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessor p(CameraSource::from_model(true_camera(s)), default_mouse6d_processing());
  const Mouse6dResult r = p.process(frame_of(cam, 0));
  expect_pose_near_truth(r, cam.truth(0), 0.5, 0.5);
  EXPECT_EQ(r.capture_ns, cam.truth(0).stamp_ns);
  EXPECT_GE(r.leds, 5);
  EXPECT_TRUE(r.overlay.axes.has_value());
  EXPECT_GE(r.overlay.labels.size(), 5u);
}

// 120 small lights (a lamp array, sparkle) above the pattern: more blobs than the detector's
// cap of 64, all of them first in raster order. The cap keeps the largest, so the LEDs are
// there and the pose is right; the result counts what the cap left out.
TEST(Mouse6dProcessor, MoreBlobsThanTheCapStillFindTheDevice) {
  synth::Scene s = static_scene({});
  for (int k = 0; k < 120; ++k)
    s.distractors.push_back(
        {20.0 + 30.0 * (k % 20), 12.0 + 22.0 * (k / 20), 2.5, 220.0 - k % 40, 0.0, 0.0});
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessor p(CameraSource::from_model(true_camera(s)), default_mouse6d_processing());
  const Mouse6dResult r = p.process(frame_of(cam, 0));
  expect_pose_near_truth(r, cam.truth(0), 0.5, 0.5);
  EXPECT_GE(r.blobs_found, 120u);  // the lights (a dim one may stay below 2 px) and 5 LEDs
  EXPECT_EQ(r.blobs_dropped, r.blobs_found - 64u);
  const Mouse6dResult clean =
      Mouse6dProcessor(CameraSource::from_model(true_camera(s)), default_mouse6d_processing())
          .process(frame_of(synth::SyntheticCamera(static_scene({})), 0));
  EXPECT_EQ(clean.blobs_dropped, 0u);
}

// A camera's gain of 4 lifts the dark background (6 DN) and its noise to 24 +- 9 DN: over the
// fixed threshold of 25 DN noise fills the frame with 2,700 blobs, the cap's 64 largest hold
// the LEDs and noise as large, and a labelling among them gave a pose 144 mm off. A frame over
// the cap whose background crosses the threshold is searched again with the threshold raised
// to median + 8 robust sigmas: the pose is right, nothing is capped. The adaptive threshold
// (every frame) gives the same.
TEST(Mouse6dProcessor, ANoisyBackgroundOverTheCapIsSearchedAgainAboveItsNoise) {
  synth::Scene s = static_scene({});
  s.sensor.analog_gain = 4.0;
  const synth::SyntheticCamera cam(s);
  for (const bool adaptive : {false, true}) {
    Mouse6dProcessing cfg = default_mouse6d_processing();
    cfg.adaptive_threshold = adaptive;
    Mouse6dProcessor p(CameraSource::from_model(true_camera(s)), cfg);
    const Mouse6dResult r = p.process(frame_of(cam, 0));
    expect_pose_near_truth(r, cam.truth(0), 0.5, 0.5);
    EXPECT_EQ(r.blobs_dropped, 0u);
    EXPECT_LT(r.blobs_found, 20u);
  }
  // The sparkle of MoreBlobsThanTheCapStillFindTheDevice is on a dark, quiet background: the
  // threshold stays, the cap keeps the largest (that test).
}

TEST(Mouse6dProcessor, SpotFitCentresGiveTheSamePose) {
  const synth::Scene s = static_scene({});
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessing cfg = default_mouse6d_processing();
  cfg.centre = CentreRefinement::SpotFit;
  Mouse6dProcessor p(CameraSource::from_model(true_camera(s)), cfg);
  expect_pose_near_truth(p.process(frame_of(cam, 0)), cam.truth(0), 0.5, 0.5);
}

TEST(Mouse6dProcessor, TriggerEdgeOneFrameAfterThePressWithDebouncing) {
  const synth::Scene s = static_scene({}, true);
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessor p(CameraSource::from_fov(37.0), default_mouse6d_processing());
  std::vector<std::int64_t> edges;
  for (std::int64_t k = 0; k < 12; ++k) {
    const Mouse6dResult r = p.process(frame_of(cam, k));
    ASSERT_TRUE(r.tracking()) << k << ": " << r.overlay.state;
    if (r.trigger) {
      EXPECT_TRUE(r.trigger->pressed);
      edges.push_back(r.trigger->frame);
    }
  }
  EXPECT_EQ(edges, std::vector<std::int64_t>{6});
}

TEST(Mouse6dProcessor, AutocalIsInitialisingOnAFrontalViewThenNeverInventsAPose) {
  synth::Scene s = static_scene({});
  s.motion = synth::static_motion(synth::Pose::from_euler_deg(0, 0, 0, {0, 0, 0.3}), 2);
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessing cfg = default_mouse6d_processing();
  cfg.autocal = true;
  Mouse6dProcessor p(CameraSource::from_fov(37.0), cfg);
  // Fronto-parallel: the focal length is undefined, so no estimate and no pose.
  const Mouse6dResult r = p.process(frame_of(cam, 0));
  EXPECT_EQ(r.state, TrackingState::Initialising) << r.overlay.state;
  EXPECT_FALSE(r.pose.has_value());
  ASSERT_NE(p.autocal(), nullptr);
}

TEST(Mouse6dProcessor, BadImagesAreLostNotErrors) {
  Mouse6dProcessor p(CameraSource::from_fov(37.0), default_mouse6d_processing());
  EXPECT_EQ(p.process(Frame{}).state, TrackingState::Lost);
  Frame dark;
  dark.image = cv::Mat::zeros(480, 640, CV_8UC1);
  const Mouse6dResult r = p.process(dark);
  EXPECT_EQ(r.state, TrackingState::Lost);
  EXPECT_FALSE(r.pose.has_value());
  EXPECT_FALSE(r.trigger.has_value());
}

TEST(Mouse6dProcessor, CalibratedCameraForAnotherSizeIsADeviceError) {
  Mouse6dProcessor p(
      CameraSource::from_model(camera::from_fov(320, 240, 37 * std::numbers::pi / 180), "c.yaml"),
      default_mouse6d_processing());
  Frame f;
  f.image = cv::Mat::zeros(480, 640, CV_8UC1);
  EXPECT_THROW(p.process(f), DeviceError);
}

}  // namespace
}  // namespace vg::device
