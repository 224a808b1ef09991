// The robustness table's levels (docs/protocol.md "Robustness"): both mice on 60 frames of the
// hand-held cycle under each camera effect at its realistic strength, against bounds about
// twice the figures measured (vg-measure robustness --quick), and the limits the table
// documents (a fixed threshold under high gain; the 4-DOF mouse refusing frames over the cap).
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "vg/protocol/robustness.hpp"

namespace vg::protocol {
namespace {

constexpr int kFrames = 60;

const EffectLevel& level(const std::vector<EffectLevel>& levels, const std::string& effect,
                         const std::string& strength) {
  for (const EffectLevel& l : levels)
    if (l.effect == effect && l.strength == strength) return l;
  throw std::runtime_error("no level " + effect + " " + strength);
}

struct Bound {
  double worst_mm;
  double median_mm;
};

void expect_tracks(RobustDevice device, const std::map<std::string, Bound>& bounds) {
  const auto levels = robustness_levels(device);
  for (const auto& [effect, bound] : bounds) {
    const RobustnessRow r = measure_robustness(
        device, level(levels, effect, effect == "clean" ? "none" : "realistic"), kFrames, 1);
    SCOPED_TRACE(std::string(to_string(device)) + ", " + effect + " " + r.flags);
    EXPECT_EQ(r.frames, kFrames);
    EXPECT_GE(r.tracked_fraction(), 0.95);
    EXPECT_EQ(r.wrong, 0);
    EXPECT_LE(r.worst_mm, bound.worst_mm);
    EXPECT_LE(r.median_mm, bound.median_mm);
  }
}

TEST(Robustness, Mouse6dTracksEveryEffectAtItsRealisticStrength) {
  expect_tracks(RobustDevice::Mouse6d, {{"clean", {0.3, 0.05}},
                                        {"motion blur", {0.4, 0.05}},
                                        {"rolling shutter", {6.0, 2.0}},
                                        {"analog gain", {0.4, 0.08}},
                                        {"analog gain, adaptive threshold", {0.4, 0.08}},
                                        {"defocus", {0.4, 0.05}},
                                        {"vignetting", {0.4, 0.08}},
                                        {"mains flicker", {0.4, 0.05}},
                                        {"overexposure, blooming", {0.4, 0.05}},
                                        {"halo fragments", {0.4, 0.1}},
                                        {"hot pixels", {0.6, 0.1}},
                                        {"desk reflection", {0.4, 0.05}}});
}

TEST(Robustness, Mouse4dTracksEveryEffectAtItsRealisticStrength) {
  expect_tracks(RobustDevice::Mouse4d, {{"clean", {1.5, 0.4}},
                                        {"motion blur", {3.5, 0.7}},
                                        {"rolling shutter", {9.0, 5.0}},
                                        {"analog gain", {4.5, 0.7}},
                                        {"analog gain, adaptive threshold", {4.5, 0.7}},
                                        {"defocus", {6.5, 0.7}},
                                        {"vignetting", {2.5, 0.5}},
                                        {"mains flicker", {2.5, 0.5}},
                                        {"overexposure, blooming", {2.5, 0.4}},
                                        {"halo fragments", {2.5, 0.5}},
                                        {"desk reflection", {1.5, 0.4}}});
}

// The documented limits: at a gain of 8 the dark background itself (48 DN) is above the fixed
// threshold of 25 DN (the frame one area over max_area): lost with the fixed threshold, tracked
// with the adaptive one; and both mice track frames whose blobs exceed the cap (300 hot
// pixels, half of them pairs: the largest kept), the 4-DOF mouse because its pair dominates
// every blob, those left out too.
TEST(Robustness, TheTablesLimitsHold) {
  for (const RobustDevice d : {RobustDevice::Mouse6d, RobustDevice::Mouse4d}) {
    const auto levels = robustness_levels(d);
    SCOPED_TRACE(to_string(d));
    EXPECT_LT(measure_robustness(d, level(levels, "analog gain", "severe"), kFrames, 1)
                  .tracked_fraction(),
              0.1);
    const RobustnessRow adaptive = measure_robustness(
        d, level(levels, "analog gain, adaptive threshold", "severe"), kFrames, 1);
    EXPECT_GE(adaptive.tracked_fraction(), 0.95);
    EXPECT_EQ(adaptive.wrong, 0);
  }
  const auto levels4 = robustness_levels(RobustDevice::Mouse4d);
  EXPECT_GE(
      measure_robustness(RobustDevice::Mouse4d, level(levels4, "hot pixels", "mild"), kFrames, 1)
          .tracked_fraction(),
      0.95);
  // Over the cap (about 150 blobs): every frame tracked; no pair but the LEDs' is ever taken,
  // and the one frame more than 5 mm off (frame 32, 6.1 mm) is a hot pixel inside LED A's spot
  // (its peak 234 DN against B's 176), which moves that centre by 0.4 px.
  const RobustnessRow hot = measure_robustness(
      RobustDevice::Mouse4d, level(levels4, "hot pixels", "realistic"), kFrames, 1);
  EXPECT_GT(hot.blobs_dropped, 0u);
  EXPECT_GE(hot.tracked_fraction(), 0.95);
  EXPECT_LE(hot.wrong, 1);
  EXPECT_LE(hot.worst_mm, 8.0);
  EXPECT_LE(hot.median_mm, 0.4);
  // A 5 px defocus: the window grown to the LED's disc (Mouse4dProcessing::spread) leaves the
  // noise of a disc ~8 DN over the background, worst 5.3 mm (18 mm with the window sized from
  // the few pixels the threshold keeps: 14 mm on frame 24, 8.8 mm on 36 of these frames).
  const RobustnessRow defocus =
      measure_robustness(RobustDevice::Mouse4d, level(levels4, "defocus", "severe"), kFrames, 1);
  EXPECT_GE(defocus.tracked_fraction(), 0.9);
  EXPECT_LE(defocus.worst_mm, 7.0);
  EXPECT_LE(defocus.wrong, 2);
  // A whole-frame exposure at up to 0.88 m/s (an 8 px smear at 1.3 m): the window as wide as
  // the smear, worst 5.7 mm (10.7 mm and 6 frames over 5 mm with the round window of its area).
  const RobustnessRow blur = measure_robustness(
      RobustDevice::Mouse4d, level(levels4, "motion blur", "severe"), kFrames, 1);
  EXPECT_GE(blur.tracked_fraction(), 0.9);
  EXPECT_LE(blur.worst_mm, 7.0);
  EXPECT_LE(blur.wrong, 2);
  // The 6-DOF mouse keeps the largest blobs over the cap: 300 hot pixels cost it nothing.
  const auto levels6 = robustness_levels(RobustDevice::Mouse6d);
  EXPECT_GE(measure_robustness(RobustDevice::Mouse6d, level(levels6, "hot pixels", "realistic"),
                               kFrames, 1)
                .tracked_fraction(),
            0.95);
}

}  // namespace
}  // namespace vg::protocol
