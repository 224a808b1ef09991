// The 6-DOF mouse close to the camera (27 cm), tilted about 20 degrees, its pattern reaching
// the image's lower edge through the k1 = -0.2 lens (the mouse6d-lissajous scene, frames
// 360-399): corner L4 is cut by the edge (6 frames up to 370), then out of the frame.
#include <algorithm>
#include <cstdint>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "mouse6d_test_scenes.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

using test_scenes::frame_of;
using test_scenes::true_camera;

bool all_lit_leds_visible(const synth::FrameTruth& t) {
  for (const auto& l : t.leds)
    if (l.on && !l.visible) return false;
  return true;
}

bool touches_edge(const cv::Rect& box, int width, int height) {
  return box.x <= 0 || box.y <= 0 || box.x + box.width >= width || box.y + box.height >= height;
}

// An identified LED's blob touches the image's edge.
bool uses_a_cut_blob(const Mouse6dResult& r, int width, int height) {
  for (const int b : r.identification.blob_of_led)
    if (b >= 0 && touches_edge(r.blobs[static_cast<std::size_t>(b)].bbox, width, height))
      return true;
  return false;
}

bool observed(const Mouse6dResult& r, int led) {
  return std::any_of(r.observed.begin(), r.observed.end(),
                     [led](const ObservedPoint& q) { return q.led == led; });
}

struct EdgeRun {
  int all_visible{0}, all_visible_tracked{0}, tracked_with_a_cut_blob{0};
  double worst_mm{0};
  // Mouse6dProcessing::observations: identified LEDs published in the observation, whole and
  // cut by the edge, and those left out of it.
  int whole_observed{0}, whole_missing{0}, cut_observed{0}, cut_left_out{0};
};

// The observation of a tracked frame against its identified blobs.
void count_observed(const Mouse6dResult& r, EdgeRun& out) {
  const auto& leds = r.identification.blob_of_led;
  for (std::size_t i = 0; i < leds.size(); ++i) {
    if (leds[i] < 0) continue;
    const bool cut = touches_edge(r.blobs[static_cast<std::size_t>(leds[i])].bbox, 640, 480);
    const bool seen = observed(r, static_cast<int>(i));
    (cut ? (seen ? out.cut_observed : out.cut_left_out)
         : (seen ? out.whole_observed : out.whole_missing)) += 1;
  }
}

EdgeRun run(bool roi) {
  const synth::Scene s = synth::make_scene(
      "mouse6d-lissajous",
      camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0, {-0.2, 0, 0, 0, 0}));
  const synth::SyntheticCamera cam(s);
  Mouse6dProcessing cfg = default_mouse6d_processing();
  cfg.roi.enabled = roi;
  cfg.observations = true;
  Mouse6dProcessor p(CameraSource::from_model(true_camera(s)), cfg);
  EdgeRun out;
  for (std::int64_t k = 360; k < 400; ++k) {
    const Mouse6dResult r = p.process(frame_of(cam, k));
    const synth::FrameTruth t = cam.truth(k);
    if (all_lit_leds_visible(t)) {
      ++out.all_visible;
      out.all_visible_tracked += r.tracking();
      EXPECT_TRUE(r.tracking()) << "frame " << k << ": " << r.overlay.state;
    }
    if (!r.tracking()) continue;
    out.tracked_with_a_cut_blob += uses_a_cut_blob(r, 640, 480);
    count_observed(r, out);
    const double mm = (r.raw_pose->position_m - t.pose->t).norm() * 1e3;
    EXPECT_LT(mm, 0.1) << "frame " << k;
    out.worst_mm = std::max(out.worst_mm, mm);
  }
  return out;
}

// Every frame whose lit LEDs are all in view is tracked, and no tracked frame's pose takes
// the cut LED's centre (pulled inwards by up to its radius, 6 px: 1-2 mm of pose): the
// calibrated pose leaves it out while four whole LEDs remain. Worst 0.030 mm over the tracked
// frames (noise-free, no motion blur); with the cut LED in the pose, 2.4 mm (frames 367-370
// above 0.7 mm).
TEST(Mouse6dProcessor, AnLedCutByTheImageEdgeIsLeftOutOfThePose) {
  for (const bool roi : {false, true}) {
    SCOPED_TRACE(roi ? "ROI tracking" : "full-frame search");
    const EdgeRun r = run(roi);
    EXPECT_EQ(r.all_visible, 8);  // frames 360-367
    EXPECT_EQ(r.all_visible_tracked, r.all_visible);
    EXPECT_GE(r.tracked_with_a_cut_blob, 3);  // the case is exercised
    EXPECT_LT(r.worst_mm, 0.1);
  }
}

// The published observation (vg/observation6, what vg-fuse combines) leaves the cut LED out as
// the pose does: its centre, pulled inwards by up to its radius, would bias the fused pose.
// Every whole identified LED is in it.
TEST(Mouse6dProcessor, AnLedCutByTheImageEdgeIsLeftOutOfTheObservation) {
  for (const bool roi : {false, true}) {
    SCOPED_TRACE(roi ? "ROI tracking" : "full-frame search");
    const EdgeRun r = run(roi);
    EXPECT_GE(r.cut_left_out, 3);  // the case is exercised
    EXPECT_EQ(r.cut_observed, 0);
    EXPECT_GT(r.whole_observed, 8 * 4);
    EXPECT_EQ(r.whole_missing, 0);
  }
}

}  // namespace
}  // namespace vg::device
