#include "vg/device/mouse4d_processor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>

#include "vg/device/device_error.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

synth::SyntheticFrame render_at(double x, double y, double z, double roll_deg) {
  synth::Scene s = synth::make_scene("mouse4d-static");
  s.motion = synth::static_motion(synth::Pose::from_euler_deg(0, 0, roll_deg, {x, y, z}), 1);
  return synth::SyntheticCamera(s).render(0);
}

Frame frame_of(synth::SyntheticFrame f, std::int64_t index, Nanos stamp) {
  Frame out;
  out.image = std::move(f.image);
  out.index = index;
  out.capture_ns = stamp;
  return out;
}

TEST(Mouse4dProcessor, FovModelGivesThePoseWithTheFramesStamp) {
  Mouse4dProcessor p(CameraSource::from_fov(37.0), default_mouse4d_processing());
  const Mouse4dResult r = p.process(frame_of(render_at(0.05, -0.02, 1.0, 10), 7, 12345));
  ASSERT_TRUE(r.tracking()) << r.overlay.state;
  EXPECT_EQ(r.frame, 7);
  EXPECT_EQ(r.capture_ns, 12345);
  EXPECT_NEAR(r.pose->position_m[0], 0.05, 0.003);
  EXPECT_NEAR(r.pose->position_m[1], -0.02, 0.003);
  EXPECT_NEAR(r.pose->position_m[2], 1.0, 0.01);
  EXPECT_NEAR(r.pose->roll_rad, 10 * kDeg, 0.5 * kDeg);
  EXPECT_EQ(r.overlay.state, "tracking");
  EXPECT_EQ(r.overlay.labels.size(), 2u);
  EXPECT_EQ(r.overlay.targets.size(), 2u);
}

TEST(Mouse4dProcessor, OneEuroFilterKeepsAStaticPoseAndResetsWhenLost) {
  Mouse4dProcessing cfg = default_mouse4d_processing();
  cfg.filter = filter::PoseFilterKind::OneEuro;
  Mouse4dProcessor p(CameraSource::from_fov(37.0), cfg);
  for (int k = 0; k < 5; ++k) {
    const Mouse4dResult r = p.process(frame_of(render_at(0, 0, 0.8, -20), k, k * 16'666'667));
    ASSERT_TRUE(r.tracking());
    EXPECT_NEAR(r.pose->roll_rad, -20 * kDeg, 0.5 * kDeg);
    EXPECT_NEAR(r.pose->position_m[2], 0.8, 0.01);
  }
  const Mouse4dResult lost = p.process(frame_of({cv::Mat::zeros(480, 640, CV_8UC1), {}}, 5, 1));
  EXPECT_FALSE(lost.tracking());
  EXPECT_FALSE(lost.raw.tracking());
  EXPECT_EQ(lost.overlay.state, "lost: fewer than two plausible LEDs");
}

// More spots of an LED's size than the detector's cap: the pair cannot be known to be unique
// among them (the spots left out are as large as the LEDs), so the frame is lost (too many
// LEDs), and the result says how many the cap left out.
TEST(Mouse4dProcessor, MoreSpotsThanTheCapAreLostAndCounted) {
  synth::Scene s = synth::make_scene("mouse4d-static");
  for (int k = 0; k < 100; ++k)
    s.distractors.push_back({20.0 + 30.0 * (k % 20), 12.0 + 22.0 * (k / 20), 3.0, 200.0, 0, 0});
  Mouse4dProcessor p(CameraSource::from_fov(37.0), default_mouse4d_processing());
  const Mouse4dResult r = p.process(frame_of(synth::SyntheticCamera(s).render(0), 0, 0));
  EXPECT_FALSE(r.tracking());
  EXPECT_EQ(r.raw.reason, pose4::LostReason::TooManyLeds);
  EXPECT_EQ(r.blobs_found, 102u);
  EXPECT_EQ(r.blobs_dropped, 102u - 64u);
}

// 300 hot pixels, half of them pairs, give about 150 spots of 2 px: over the cap of 64, which
// keeps the two LEDs (the largest) and 62 of them. Every spot left out is no larger than those
// kept, so the LED pair, at least 3x larger than every one, is the device among all of them:
// tracked on every pose, as near the truth as without hot pixels, and never another pair.
TEST(Mouse4dProcessor, HotPixelsOverTheCapStillGiveThePair) {
  const std::array<cv::Vec4d, 4> poses{cv::Vec4d(0.05, -0.02, 1.0, 10),
                                       cv::Vec4d(-0.1, 0.05, 0.8, -25),
                                       cv::Vec4d(0.12, 0.08, 1.2, 40), cv::Vec4d(0, 0, 1.0, 0)};
  for (const cv::Vec4d& q : poses) {
    SCOPED_TRACE(testing::Message()
                 << "pose " << q[0] << ", " << q[1] << ", " << q[2] << " m, roll " << q[3]);
    synth::Scene s = synth::make_scene("mouse4d-static");
    s.motion = synth::static_motion(synth::Pose::from_euler_deg(0, 0, q[3], {q[0], q[1], q[2]}), 1);
    s.hot_pixels.count = 300;
    s.hot_pixels.pair_fraction = 0.5;
    Mouse4dProcessor p(CameraSource::from_fov(37.0), default_mouse4d_processing());
    const Mouse4dResult r = p.process(frame_of(synth::SyntheticCamera(s).render(0), 0, 0));
    EXPECT_GT(r.blobs_dropped, 0u);  // over the cap
    ASSERT_TRUE(r.tracking()) << r.overlay.state;
    EXPECT_NEAR(r.pose->position_m[0], q[0], 0.003);
    EXPECT_NEAR(r.pose->position_m[1], q[1], 0.003);
    EXPECT_NEAR(r.pose->position_m[2], q[2], 0.01);
    EXPECT_NEAR(r.pose->roll_rad, q[3] * kDeg, 0.5 * kDeg);
  }
}

// Defocus of 5 px at 1.26 m: each LED a disc of ~110 px about 8 DN over the background (its
// ~900 DN spread over it), of which the 25 DN threshold keeps a few pixels of noise peaks. The
// window grown to the disc (SpreadSpots) measures the disc's centre; the window sized from those
// few pixels follows the noise: worst 19.5 mm over the same 40 frames, 5.8 mm with the window
// grown.
double worst_defocused_error_mm(const SpreadSpots& spread) {
  synth::Scene s = synth::make_scene("mouse4d-static");
  const cv::Vec3d t(0.15, 0.0, 1.26);
  s.motion = synth::static_motion(synth::Pose::from_euler_deg(0, 0, 30, {t[0], t[1], t[2]}), 40);
  s.defocus_radius_px = 5;
  const synth::SyntheticCamera cam(s);
  Mouse4dProcessing cfg = default_mouse4d_processing();
  cfg.spread = spread;
  double worst = 0;
  int tracked = 0;
  for (std::int64_t k = 0; k < 40; ++k) {
    Mouse4dProcessor p(CameraSource::from_fov(37.0), cfg);  // no track: every frame on its own
    const Mouse4dResult r = p.process(frame_of(cam.render(k), k, 0));
    if (!r.tracking()) continue;
    ++tracked;
    worst = std::max(worst, cv::norm(cv::Vec3d(r.pose->position_m[0], r.pose->position_m[1],
                                               r.pose->position_m[2]) -
                                     t) *
                                1e3);
  }
  EXPECT_GE(tracked, 30);
  return worst;
}

TEST(Mouse4dProcessor, ADefocusedSpotIsMeasuredWithAWindowGrownToIt) {
  const double grown = worst_defocused_error_mm(SpreadSpots{});
  const double fixed = worst_defocused_error_mm(SpreadSpots{0, 0.05, 1.5});
  std::printf("defocus 5 px at 1.26 m: worst %.2f mm (window from the threshold's area: %.2f)\n",
              grown, fixed);
  EXPECT_LT(grown, 7.0);  // measured 5.82: the noise on a disc of ~8 DN
  EXPECT_GT(fixed, 2 * grown);
}

TEST(Mouse4dProcessor, BadImagesAreLostNotErrors) {
  Mouse4dProcessor p(CameraSource::from_fov(37.0), default_mouse4d_processing());
  EXPECT_FALSE(p.process(Frame{}).tracking());
  Frame colour;
  colour.image = cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
  EXPECT_FALSE(p.process(colour).tracking());
}

TEST(Mouse4dProcessor, CalibratedCameraForAnotherSizeIsADeviceError) {
  const camera::CameraModel cam = camera::from_fov(320, 240, 37 * std::numbers::pi / 180);
  Mouse4dProcessor p(CameraSource::from_model(cam, "cam.yaml"), default_mouse4d_processing());
  EXPECT_THROW(p.process(frame_of(render_at(0, 0, 1, 0), 0, 0)), DeviceError);
}

TEST(Mouse4dProcessor, UnknownFilterIsRefused) {
  Mouse4dProcessing cfg = default_mouse4d_processing();
  cfg.filter = static_cast<filter::PoseFilterKind>(7);  // not one of the kinds
  EXPECT_THROW(Mouse4dProcessor(CameraSource::from_fov(37), cfg), std::invalid_argument);
}

}  // namespace
}  // namespace vg::device
