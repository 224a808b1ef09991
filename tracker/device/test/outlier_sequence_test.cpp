// Identification with outliers on whole sequences: the synthetic camera with what a real one
// adds (a halo that fragments at the threshold, hot pixels, the LEDs' reflection on a desk, a
// light beside the pattern). Every frame whose lit LEDs are all visible must be tracked, and
// the largest error over the sequence must stay within the clean sequence's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "mouse6d_test_scenes.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

using test_scenes::frame_of;

struct SequenceStats {
  int all_visible{0};  // frames whose lit LEDs are all in view
  int tracked{0};      // ... of them tracked
  std::vector<std::int64_t> lost;
  double worst_mm{0};   // largest position error over every tracked frame
  double worst_deg{0};  // largest rotation error (angle of R_est R_true^T)
  double sum_mm{0};
  int overlapped_wrong{0};  // frames with an LED overlapped, tracked more than 1 mm off
  int mislabelled{0};       // identified frames with a label on a blob that is not that LED
  std::string first_failure;
};

// Every lit LED in view and plainly visible: no other light (a distractor, a device light, a
// desk reflection, a hot pixel) on top of it, i.e. within the two spots' radii + 6 px (the
// blur and the halo), where it would change the LED's own image and centroid.
bool all_lit_visible(const synth::SyntheticCamera& camera, const synth::FrameTruth& t) {
  for (const synth::LedTruth& l : t.leds) {
    if (!l.on) continue;
    if (!l.visible) return false;
    for (const synth::DistractorTruth& d : t.distractors)
      if (cv::norm(d.uv - l.uv) < 0.5 * (d.diameter_px + l.diameter_px) + 6.0) return false;
    for (const auto& h : camera.hot_pixels())
      if (cv::norm(cv::Point2d(h.x, h.y) - l.uv) < 0.5 * l.diameter_px + 6.0) return false;
  }
  return true;
}

// Every label on the blob of its own LED: within the LED's image radius + 1 px of its true
// position (a halo fragment or another light is farther).
bool labels_right(const Mouse6dProcessing& config, const Mouse6dResult& r,
                  const synth::FrameTruth& truth) {
  const auto& leds = config.pattern.leds();
  for (std::size_t i = 0; i < leds.size(); ++i) {
    const int b = r.identification.blob_of_led[i];
    if (b < 0) continue;
    const synth::LedTruth* t = truth.led(leds[i].name);
    if (t == nullptr || !t->on ||
        cv::norm(r.blobs[static_cast<std::size_t>(b)].centre - t->uv) > 0.5 * t->diameter_px + 1)
      return false;
  }
  return true;
}

SequenceStats run(const synth::Scene& scene, const Mouse6dProcessing& config) {
  const synth::SyntheticCamera camera(scene);
  Mouse6dProcessor p(CameraSource::from_model(scene.camera), config);
  SequenceStats s;
  for (std::int64_t k = 0; k < scene.frame_count(); ++k) {
    const Frame f = frame_of(camera, k);
    const synth::FrameTruth truth = camera.truth(k);
    const Mouse6dResult r = p.process(f);
    if (r.identification.identified()) s.mislabelled += !labels_right(config, r, truth);
    const bool visible = all_lit_visible(camera, truth);
    s.all_visible += visible;
    if (r.tracking() && r.raw_pose) {
      const double mm = (r.raw_pose->position_m - truth.pose->t).norm() * 1e3;
      const Eigen::AngleAxisd d(r.raw_pose->rotation * truth.pose->R.transpose());
      const double deg = std::abs(d.angle()) * 180.0 / 3.14159265358979323846;
      if (!visible) {  // an LED overlapped by another light: no error bound, but no wrong pose
        s.overlapped_wrong += mm > 1.0;
        continue;
      }
      ++s.tracked;
      s.worst_mm = std::max(s.worst_mm, mm);
      s.sum_mm += mm;
      s.worst_deg = std::max(s.worst_deg, deg);
    } else if (visible) {
      s.lost.push_back(k);
      if (s.first_failure.empty())
        s.first_failure =
            std::to_string(k) + ": " + r.overlay.state + " (" + std::to_string(r.leds) + " leds)";
    }
  }
  return s;
}

synth::Scene hand_held(int frames) {
  synth::Scene s = test_scenes::thesis_camera_scene();
  s.name = "hand-held";
  s.motion = synth::lissajous_motion(test_scenes::hand_held_motion(frames, 0.04), frames);
  s.seed = 11;
  return s;
}

constexpr int kFrames = 600;  // 10 s at 60 Hz

void report(const std::string& name, const SequenceStats& s) {
  std::printf("%-34s clear %3d tracked %3d worst %.4f mm %.4f deg mean %.4f mm %s\n", name.c_str(),
              s.all_visible, s.tracked, s.worst_mm, s.worst_deg, s.sum_mm / std::max(1, s.tracked),
              s.first_failure.c_str());
}

synth::Led device_light(const synth::Scene& s, double x_mm, double y_mm) {
  synth::Led l = s.device->leds.front();  // an LED's twin: the hardest light to tell apart
  l.name = "light";
  l.position_m = {x_mm * 1e-3, y_mm * 1e-3, 0.0};
  return l;
}

struct Effect {
  std::string name;
  void (*apply)(synth::Scene&);
};

// What a real camera adds (docs/synth.md "Camera effects"), at settings where it shows: a halo
// that breaks into 1-3 pixel fragments at the threshold now and then (0.3) or beside every
// LED on every frame (0.5), hot pixels (half of
// them pairs, which the two-pixel minimum area keeps), a glossy desk 8 cm below the axis
// (the pattern's mirrored copy under it) and an LED-like light 40 mm beside the pattern's
// right edge or 50 mm above its top (within two LED spacings: the corners are 60 and 80 mm
// apart).
const std::vector<Effect>& effects() {
  static const std::vector<Effect> list{
      {"halo", [](synth::Scene& s) { s.led_halo_fraction = 0.3, s.led_halo_grain = 1.0; }},
      {"strong halo", [](synth::Scene& s) { s.led_halo_fraction = 0.5, s.led_halo_grain = 1.0; }},
      {"hot pixels",
       [](synth::Scene& s) {
         s.hot_pixels = {60, 200.0, 0.5};
       }},
      {"desk",
       [](synth::Scene& s) {
         s.desk = synth::DeskReflection{0.065, 0.3, 1.5};
       }},
      {"light right", [](synth::Scene& s) { s.device_lights = {device_light(s, 80, 0)}; }},
      {"light above", [](synth::Scene& s) { s.device_lights = {device_light(s, 0, -80)}; }},
      {"all", [](synth::Scene& s) {
         s.led_halo_fraction = 0.3, s.led_halo_grain = 1.0;
         s.hot_pixels = {60, 200.0, 0.5};
         s.desk = synth::DeskReflection{0.065, 0.3, 1.5};
         s.device_lights = {device_light(s, 80, 0)};
       }}};
  return list;
}

void expect_every_clear_frame_tracked(const std::string& name, const SequenceStats& r) {
  EXPECT_GT(r.all_visible, kFrames / 2) << name;
  EXPECT_EQ(r.tracked, r.all_visible) << name << ": first lost " << r.first_failure;
  EXPECT_EQ(r.overlapped_wrong, 0) << name << ": a pose more than 1 mm off";
  EXPECT_EQ(r.mislabelled, 0) << name;
}

// Noise-free, the same LEDs give the same pixels whatever else is in the image: a frame whose
// extra blobs were all set aside gives exactly the clean frame's pose. A halo changes the LEDs'
// own images (its grain moves their centroids), so it is held to correct labels and no lost
// frame; its worst error is the bias of its grain (reported).
TEST(OutlierSequence, NoiseFreeWorstErrorIsTheCleanSequences) {
  const Mouse6dProcessing config = default_mouse6d_processing();
  synth::Scene clean = hand_held(kFrames);
  clean.sensor.noise = false;
  const SequenceStats ref = run(clean, config);
  report("noise-free clean", ref);
  ASSERT_EQ(ref.tracked, kFrames);
  for (const Effect& e : effects()) {
    synth::Scene s = clean;
    e.apply(s);
    const SequenceStats r = run(s, config);
    report("noise-free " + e.name, r);
    expect_every_clear_frame_tracked(e.name, r);
    if (s.led_halo_grain > 0) continue;
    EXPECT_LE(r.worst_mm, ref.worst_mm + 1e-3) << e.name;
    EXPECT_LE(r.worst_deg, ref.worst_deg + 1e-3) << e.name;
  }
}

// The worst error of a sequence with the effect's halo but nothing else, noise-free: the bias
// the halo's grain puts on the LED centroids (0 without a grainy halo).
SequenceStats halo_bias(const synth::Scene& with_effect) {
  synth::Scene s = hand_held(kFrames);
  s.sensor.noise = false;
  s.led_halo_fraction = with_effect.led_halo_fraction;
  s.led_halo_grain = with_effect.led_halo_grain;
  return run(s, default_mouse6d_processing());
}

// With shot and read noise (the thesis camera: k1 = -0.2, read noise 2 DN), full-frame search
// and ROI tracking: every clear frame tracked and rightly labelled, the worst error over the
// 600 frames within the clean sequence's worst (0.150 mm, 0.100 deg) plus a third (the
// sensor's random stream follows the image content, so each effect draws another noise
// realisation) plus, with a grainy halo, that halo's own bias (halo_bias).
TEST(OutlierSequence, NoisyEveryClearFrameTrackedWithinTheCleanWorst) {
  for (bool roi : {false, true}) {
    Mouse6dProcessing config = default_mouse6d_processing();
    config.roi.enabled = roi;
    const std::string mode = roi ? "roi " : "";
    const synth::Scene clean = hand_held(kFrames);
    const SequenceStats ref = run(clean, config);
    report(mode + "clean", ref);
    ASSERT_EQ(ref.tracked, kFrames);
    for (const Effect& e : effects()) {
      synth::Scene s = clean;
      e.apply(s);
      const SequenceStats r = run(s, config);
      report(mode + e.name, r);
      expect_every_clear_frame_tracked(mode + e.name, r);
      const SequenceStats bias = s.led_halo_grain > 0 ? halo_bias(s) : SequenceStats{};
      EXPECT_LE(r.worst_mm, ref.worst_mm * 4 / 3 + bias.worst_mm) << mode << e.name;
      EXPECT_LE(r.worst_deg, ref.worst_deg * 4 / 3 + bias.worst_deg) << mode << e.name;
    }
  }
}

// Two rules set the fragments aside, each enough alone on this halo: their removal before
// identification (detect::remove_fragments) and identification's size band
// (IdentifyRules::max_size_ratio). Without both the halo loses frames ("ambiguous labelling"
// with 6 blobs for 5 LEDs) and takes a fragment for a corner (a pose 7 mm, 12 deg off).
TEST(OutlierSequence, EitherFragmentRuleAloneKeepsTheHaloFramesNeitherLosesThem) {
  synth::Scene s = hand_held(kFrames);
  s.led_halo_fraction = 0.3, s.led_halo_grain = 1.0;
  const SequenceStats ref = run(hand_held(kFrames), default_mouse6d_processing());
  for (int rules = 0; rules < 3; ++rules) {
    Mouse6dProcessing config = default_mouse6d_processing();
    config.fragments.enabled = rules == 1;
    if (rules != 2) config.identify.max_size_ratio = 0;
    const SequenceStats r = run(s, config);
    report(rules == 0   ? "halo, neither rule"
           : rules == 1 ? "halo, fragment removal only"
                        : "halo, size band only",
           r);
    if (rules == 0) {
      EXPECT_LT(r.tracked, r.all_visible - 5);
      EXPECT_GT(r.worst_mm, 10 * ref.worst_mm);
    } else {
      EXPECT_EQ(r.tracked, r.all_visible);
      EXPECT_LE(r.worst_mm, ref.worst_mm * 4 / 3);
    }
  }
}

}  // namespace
}  // namespace vg::device
