// The 4-DOF mouse on whole sequences with what a real camera adds (see
// outlier_sequence_test.cpp for the 6-DOF mouse): every frame whose two LEDs are plainly
// visible tracked, on the right spots, the worst error within the clean sequence's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vg/device/mouse4d_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

constexpr int kFrames = 600;
constexpr double kPi = 3.14159265358979323846;

struct Stats4 {
  int clear{0}, tracked{0}, mislabelled{0}, overlapped_wrong{0};
  double worst_mm{0}, worst_roll_deg{0};
  std::string first_failure;
};

// Both LEDs in view, no other light or hot pixel within their radii + 6 px.
bool plainly_visible(const synth::SyntheticCamera& camera, const synth::FrameTruth& t) {
  for (const synth::LedTruth& l : t.leds) {
    if (!l.visible) return false;
    for (const synth::DistractorTruth& d : t.distractors)
      if (cv::norm(d.uv - l.uv) < 0.5 * (d.diameter_px + l.diameter_px) + 6.0) return false;
    for (const auto& h : camera.hot_pixels())
      if (cv::norm(cv::Point2d(h.x, h.y) - l.uv) < 0.5 * l.diameter_px + 6.0) return false;
  }
  return true;
}

// Roll difference modulo 180 degrees (identical LEDs: A and B interchangeable).
double roll_error_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), kPi);
  d = std::min(d, kPi - d);
  return d * 180 / kPi;
}

// The scene's frames; the first `clean_start` from the same scene without its extras (the
// device picked up before a light appears beside it).
Stats4 run4(const synth::Scene& scene, const Mouse4dProcessing& config, int clean_start = 0) {
  const synth::SyntheticCamera camera(scene);
  synth::Scene plain = scene;
  plain.device_lights.clear();
  plain.desk.reset();
  plain.hot_pixels = {};
  const synth::SyntheticCamera start(plain);
  Mouse4dProcessor p(CameraSource::from_model(scene.camera), config);
  Stats4 s;
  for (std::int64_t k = 0; k < scene.frame_count(); ++k) {
    const synth::SyntheticFrame f = (k < clean_start ? start : camera).render(k);
    const Mouse4dResult r = p.process(Frame{f.image, k, f.truth.stamp_ns, "synthetic"});
    const bool clear = plainly_visible(k < clean_start ? start : camera, f.truth);
    s.clear += clear;
    if (!r.raw.pose) {
      if (clear && s.first_failure.empty())
        s.first_failure = std::to_string(k) + ": " + std::string(pose4::to_string(r.raw.reason)) +
                          " (" + std::to_string(r.raw.quality.spots_in) + " spots)";
      continue;
    }
    const cv::Vec3d t(f.truth.pose->t.x(), f.truth.pose->t.y(), f.truth.pose->t.z());
    const double mm = cv::norm(r.raw.pose->position_m - t) * 1e3;
    const double roll =
        roll_error_deg(r.raw.pose->roll_rad, f.truth.pose->euler_deg()[2] * kPi / 180);
    if (!clear) {
      s.overlapped_wrong += mm > 20.0;
      continue;
    }
    ++s.tracked;
    // Each chosen spot is one of the LEDs.
    for (int idx : r.raw.spot_index) {
      const cv::Point2d c = p.last_spots()[static_cast<std::size_t>(idx)].centre;
      bool on_led = false;
      for (const auto& l : f.truth.leds) on_led |= cv::norm(c - l.uv) < 0.5 * l.diameter_px + 1;
      s.mislabelled += !on_led;
    }
    s.worst_mm = std::max(s.worst_mm, mm);
    s.worst_roll_deg = std::max(s.worst_roll_deg, roll);
  }
  return s;
}

void report4(const std::string& name, const Stats4& s) {
  std::printf("%-26s clear %3d tracked %3d mislabelled %d worst %.3f mm roll %.4f deg %s\n",
              name.c_str(), s.clear, s.tracked, s.mislabelled, s.worst_mm, s.worst_roll_deg,
              s.first_failure.c_str());
}

// The 4-DOF device around 1 m (the thesis's working distance), moving and rolling.
synth::Scene hand_held4() {
  synth::Scene s = synth::make_scene("mouse4d-static");
  s.camera = camera::from_fov(640, 480, 37.0 * kPi / 180.0, {-0.2, 0, 0, 0, 0});
  s.sensor.read_noise_dn = 2.0;
  synth::LissajousSpec l;
  l.centre = synth::Pose::from_euler_deg(0, 0, 0, {0.0, 0.0, 1.0});
  l.amplitude_m = {0.15, 0.1, 0.3};
  l.angle_amplitude_deg = {0.0, 0.0, 30.0};
  l.period_frames = kFrames;
  s.motion = synth::lissajous_motion(l, kFrames);
  s.seed = 5;
  return s;
}

synth::Led light4(const synth::Scene& s, double x_mm, double y_mm) {
  synth::Led l = s.device->leds.front();
  l.name = "light";
  l.position_m = {x_mm * 1e-3, y_mm * 1e-3, 0.0};
  return l;
}

struct Effect4 {
  std::string name;
  void (*apply)(synth::Scene&);
  int clean_start;  // frames before the extras appear (the device already picked up)
};

// The 6-DOF sequences' effects at the 4-DOF's distance (1 m: 3 px LEDs): the fragmenting halo,
// 60 hot pixels (half pairs), a glossy desk 10 cm below the axis, an LED-like light 100 mm
// beside B or above the midpoint (one and two baselines from the LEDs: within two spacings).
// Identical LEDs and a light of their size and brightness beside them make three pairs that
// one frame cannot tell apart: the lights appear after 10 frames, the device picked up.
const std::vector<Effect4>& effects4() {
  static const std::vector<Effect4> list{
      {"halo", [](synth::Scene& s) { s.led_halo_fraction = 0.3, s.led_halo_grain = 1.0; }, 0},
      {"strong halo", [](synth::Scene& s) { s.led_halo_fraction = 0.5, s.led_halo_grain = 1.0; },
       0},
      {"hot pixels",
       [](synth::Scene& s) {
         s.hot_pixels = {60, 200.0, 0.5};
       },
       0},
      {"desk",
       [](synth::Scene& s) {
         s.desk = synth::DeskReflection{0.1, 0.3, 1.5};
       },
       0},
      {"light beside", [](synth::Scene& s) { s.device_lights = {light4(s, 150, 0)}; }, 10},
      {"light above", [](synth::Scene& s) { s.device_lights = {light4(s, 0, -100)}; }, 10},
      {"all",
       [](synth::Scene& s) {
         s.led_halo_fraction = 0.3, s.led_halo_grain = 1.0;
         s.hot_pixels = {60, 200.0, 0.5};
         s.desk = synth::DeskReflection{0.1, 0.3, 1.5};
         s.device_lights = {light4(s, 150, 0)};
       },
       10}};
  return list;
}

// Every clear frame tracked on the device's own two spots, the worst error within the clean
// sequence's worst (1.46 mm, 0.081 deg at about 1 m) plus a third (another noise realisation)
// plus the halo's noise-free bias; no frame, clear or not, more than 20 mm off.
TEST(OutlierSequence4, EveryClearFrameTrackedWithinTheCleanWorst) {
  for (bool roi : {false, true}) {
    Mouse4dProcessing config = default_mouse4d_processing();
    config.roi_tracking = roi;
    const std::string mode = roi ? "roi " : "";
    const synth::Scene clean = hand_held4();
    const Stats4 ref = run4(clean, config);
    report4(mode + "clean", ref);
    ASSERT_EQ(ref.tracked, kFrames);
    for (const Effect4& e : effects4()) {
      synth::Scene s = clean;
      e.apply(s);
      Stats4 bias;
      if (s.led_halo_grain > 0) {
        synth::Scene h = clean;
        h.sensor.noise = false;
        h.led_halo_fraction = s.led_halo_fraction, h.led_halo_grain = s.led_halo_grain;
        bias = run4(h, config);
      }
      const Stats4 r = run4(s, config, e.clean_start);
      report4(mode + e.name, r);
      EXPECT_GT(r.clear, kFrames * 9 / 10) << e.name;
      EXPECT_EQ(r.tracked, r.clear) << mode << e.name << ": " << r.first_failure;
      EXPECT_EQ(r.mislabelled, 0) << mode << e.name;
      EXPECT_EQ(r.overlapped_wrong, 0) << mode << e.name;
      EXPECT_LE(r.worst_mm, ref.worst_mm * 4 / 3 + bias.worst_mm) << mode << e.name;
      EXPECT_LE(r.worst_roll_deg, ref.worst_roll_deg * 4 / 3 + bias.worst_roll_deg)
          << mode << e.name;
    }
  }
}

// A light like the LEDs beside them from the first frame: three pairs, no way to tell from
// one frame; the device is picked up only when the light is out of view (or hidden), and no
// frame ever gives another pair's pose.
TEST(OutlierSequence4, ALightBesideFromTheStartIsNeverTakenForAnLed) {
  synth::Scene s = hand_held4();
  s.device_lights = {light4(s, 150, 0)};
  const Stats4 r = run4(s, default_mouse4d_processing());
  report4("light beside from the start", r);
  EXPECT_EQ(r.mislabelled, 0);
  EXPECT_EQ(r.overlapped_wrong, 0);
  EXPECT_LT(r.tracked, r.clear);
}

// Without fragment removal, the expected pair and the dominance rule (the pose4 rules before
// them), hot pixels and a light beside lose frames.
TEST(OutlierSequence4, WithoutTheRulesExtraSpotsCostFrames) {
  Mouse4dProcessing config = default_mouse4d_processing();
  config.fragments.enabled = false;
  config.expect_from_last_pair = false;
  config.rules.dominance_ratio = 0;
  synth::Scene s = hand_held4();
  s.hot_pixels = {60, 200.0, 0.5};
  const Stats4 hot = run4(s, config);
  report4("hot pixels, rules off", hot);
  EXPECT_LT(hot.tracked, hot.clear / 2);
  s = hand_held4();
  s.device_lights = {light4(s, 0, -100)};
  const Stats4 light = run4(s, config, 10);
  report4("light above, rules off", light);
  EXPECT_LT(light.tracked, light.clear / 2);
}

}  // namespace
}  // namespace vg::device
