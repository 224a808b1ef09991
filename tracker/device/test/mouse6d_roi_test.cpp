// ROI tracking of the 6-DOF mouse: the same frames through two processors, one searching every
// frame whole, one searching windows around the predicted LEDs. ROI must never lose a frame
// that the full search keeps, and must give the same pose and the same trigger edges.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mouse6d_test_scenes.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/pose6/rotation.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

// A moving device (k1 = -0.2 lens, read noise 2 DN), the button pressed 20 of every 60
// frames, two LED-like distractor lights; at frame 50 the device jumps 2.5 cm (70 px: a window
// search cannot follow) and from frame 80 to 84 it is out of the view (lost, then reacquired).
synth::Scene moving_scene() {
  synth::Scene s = test_scenes::thesis_camera_scene();
  const synth::Motion smooth =
      synth::lissajous_motion(test_scenes::hand_held_motion(120, 0.02), 120);
  s.motion = synth::Motion("roi-test", 120, [smooth](double t) {
    synth::MotionSample m = smooth.at(t);
    if (t >= 50) m.pose.t.x() += 0.025;
    if (t >= 80 && t < 85) m.pose.t.x() += 1.0;  // far outside the view
    return m;
  });
  s.distractors.push_back(synth::Spot{40.0, 60.0, 6.0, 200.0});
  s.distractors.push_back(synth::Spot{600.0, 420.0, 8.0, 220.0});
  return s;
}

TEST(Mouse6dRoi, NeverLosesAFrameTheFullSearchKeepsAndGivesTheSamePose) {
  const synth::Scene scene = moving_scene();
  const synth::SyntheticCamera camera(scene);
  Mouse6dProcessing full_cfg = default_mouse6d_processing();
  Mouse6dProcessing roi_cfg = full_cfg;
  roi_cfg.roi.enabled = true;
  Mouse6dProcessor full(CameraSource::from_model(test_scenes::true_camera(scene)), full_cfg);
  Mouse6dProcessor roi(CameraSource::from_model(test_scenes::true_camera(scene)), roi_cfg);
  int tracked = 0, from_roi = 0, edges = 0;
  for (std::int64_t k = 0; k < scene.frame_count(); ++k) {
    const Frame frame = test_scenes::frame_of(camera, k);
    const Mouse6dResult a = full.process(frame);
    const Mouse6dResult b = roi.process(frame);
    EXPECT_FALSE(b.from_roi && !b.tracking()) << k;
    if (a.tracking()) {
      ++tracked;
      ASSERT_TRUE(b.tracking()) << "frame " << k
                                << ": ROI lost what the full search kept: " << b.failure;
      EXPECT_LT((a.raw_pose->position_m - b.raw_pose->position_m).norm(), 1e-6) << k;
      EXPECT_LT(pose6::rotation_angle_between(a.raw_pose->rotation, b.raw_pose->rotation), 1e-6)
          << k;
    }
    if (!a.tracking()) {
      EXPECT_FALSE(b.tracking()) << k << ": ROI invented a pose";
    }
    from_roi += b.from_roi;
    EXPECT_EQ(a.trigger.has_value(), b.trigger.has_value()) << k;
    if (a.trigger && b.trigger) {
      EXPECT_EQ(a.trigger->pressed, b.trigger->pressed) << k;
      ++edges;
    }
    // The jump and the return into view are found by the full-frame fallback, on that frame.
    if (k == 50 || k == 85) {
      EXPECT_TRUE(a.tracking()) << k;
      EXPECT_FALSE(b.from_roi) << k;
    }
    if (k >= 80 && k < 85) {
      EXPECT_FALSE(b.tracking()) << k;
    }
  }
  EXPECT_GE(tracked, 110);
  EXPECT_GE(edges, 3);  // presses and releases seen through the trigger LED's window
  EXPECT_GE(from_roi, 100) << "the windows served too few frames";
}

TEST(Mouse6dRoi, OffByDefault) { EXPECT_FALSE(default_mouse6d_processing().roi.enabled); }

}  // namespace
}  // namespace vg::device
