#include "vg/protocol/robustness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include <Eigen/Core>

#include "vg/device/mouse4d_processor.hpp"
#include "vg/device/mouse6d_processor.hpp"
#include "vg/protocol/mouse4d_protocol.hpp"
#include "vg/protocol/mouse6d_protocol.hpp"

namespace vg::protocol {

const char* to_string(RobustDevice device) {
  return device == RobustDevice::Mouse6d ? "mouse6d" : "mouse4d";
}

namespace {

using Apply = std::function<void(synth::Scene&, double)>;

// One effect at three strengths: the values, their flags ("%" marks the value), one setter.
void add_effect(std::vector<EffectLevel>& out, const std::string& effect,
                const std::array<double, 3>& values, const std::string& flags, const Apply& apply) {
  static const char* kStrength[] = {"mild", "realistic", "severe"};
  for (std::size_t i = 0; i < 3; ++i) {
    const double v = values[i];
    std::ostringstream value;
    value << v;
    std::string f = flags;
    f.replace(f.find('%'), 1, value.str());
    out.push_back({effect, kStrength[i], f, [apply, v](synth::Scene& s) { apply(s, v); }});
  }
}

}  // namespace

std::vector<EffectLevel> robustness_levels(RobustDevice device) {
  const bool six = device == RobustDevice::Mouse6d;
  std::vector<EffectLevel> out{{"clean", "none", "", [](synth::Scene&) {}}};
  add_effect(out, "motion blur", {0.25, 0.5, 1.0}, "--blur 8 --exposure-fraction %",
             [](synth::Scene& s, double v) {
               s.motion_blur_samples = 8;
               s.exposure_fraction = v;
             });
  add_effect(out, "rolling shutter", {0.3, 0.6, 0.9}, "--rolling-shutter %",
             [](synth::Scene& s, double v) { s.rolling_shutter_readout = v; });
  add_effect(out, "analog gain", {2, 4, 8}, "--analog-gain %",
             [](synth::Scene& s, double v) { s.sensor.analog_gain = v; });
  // The same gains with the threshold following the background (the remedy of the fixed
  // threshold's limit, docs/protocol.md).
  const std::size_t gain = out.size() - 3;
  for (std::size_t i = gain; i < gain + 3; ++i) {
    EffectLevel l = out[i];
    l.effect = "analog gain, adaptive threshold";
    l.adaptive_threshold = true;
    out.push_back(l);
  }
  add_effect(out, "defocus", {1, 2.5, 5}, "--defocus %",
             [](synth::Scene& s, double v) { s.defocus_radius_px = v; });
  add_effect(out, "vignetting", {0.7, 0.5, 0.3}, "--vignetting %",
             [](synth::Scene& s, double v) { s.vignetting_corner = v; });
  add_effect(out, "mains flicker", {0.1, 0.35, 1.0}, "--ambient 15 --flicker %",
             [](synth::Scene& s, double v) {
               s.sensor.ambient_dn = 15;
               s.flicker.depth = v;
             });
  add_effect(out, "overexposure, blooming", {1.5, 3, 6}, "--exposure % --full-well 300",
             [](synth::Scene& s, double v) {
               s.sensor.exposure_scale = v;
               s.blooming.full_well_dn = 300;
             });
  add_effect(out, "halo fragments", {0.1, 0.3, 0.5}, "--halo-fraction % --halo-grain 1",
             [](synth::Scene& s, double v) {
               s.led_halo_fraction = v;
               s.led_halo_grain = 1.0;
             });
  add_effect(out, "hot pixels", {60, 300, 1000}, "--hot-pixels % --hot-pixel-pairs 0.5",
             [](synth::Scene& s, double v) {
               s.hot_pixels.count = static_cast<int>(v);
               s.hot_pixels.pair_fraction = 0.5;
             });
  const double desk_y = six ? 0.08 : 0.15;
  add_effect(out, "desk reflection", {0.05, 0.1, 0.3},
             std::string(six ? "--desk-y 0.08" : "--desk-y 0.15") + " --desk-reflectance %",
             [desk_y](synth::Scene& s, double v) {
               s.desk = synth::DeskReflection{desk_y, v, 1.5};
             });
  return out;
}

synth::LissajousSpec robustness_motion(RobustDevice device) {
  synth::LissajousSpec l;
  l.period_frames = kRobustCycleFrames;
  l.trigger_period = 0;
  if (device == RobustDevice::Mouse6d) {
    l.centre = synth::Pose::from_euler_deg(15.0, -10.0, 0.0, {0.0, 0.0, 0.35});
    l.amplitude_m = {0.05, 0.03, 0.05};
    l.angle_amplitude_deg = {15.0, 15.0, 30.0};
  } else {
    l.centre = synth::Pose::from_euler_deg(0, 0, 0, {0.0, 0.0, 1.0});
    l.amplitude_m = {0.15, 0.1, 0.3};
    l.angle_amplitude_deg = {0.0, 0.0, 30.0};
  }
  return l;
}

synth::Scene robustness_scene(RobustDevice device, std::uint64_t seed) {
  const synth::Motion motion =
      synth::lissajous_motion(robustness_motion(device), kRobustCycleFrames);
  if (device == RobustDevice::Mouse6d) {
    Mouse6dSetup setup;
    setup.seed = seed;
    return mouse6d_scene(setup, motion);
  }
  Mouse4dSetup setup;
  setup.seed = seed;
  return mouse4d_scene(setup, motion);
}

namespace {

// Blobs farther than a lit LED's radius + 3 px from every one of them.
int false_blobs(const std::vector<cv::Point2d>& blobs, const synth::FrameTruth& truth) {
  int n = 0;
  for (const cv::Point2d& b : blobs) {
    bool led = false;
    for (const synth::LedTruth& l : truth.leds)
      led = led || (l.on && l.in_front && cv::norm(b - l.uv) <= 0.5 * l.diameter_px + 3.0);
    n += !led;
  }
  return n;
}

// What one frame gave: the position (when tracked), the blobs seen, the cap's drops.
struct FrameOutcome {
  std::optional<cv::Vec3d> position_m;
  std::vector<cv::Point2d> blobs;
  std::size_t dropped{0};
};

// Runs the device's processor over the scene's frames, one outcome per frame.
template <class Process>
RobustnessRow score(const synth::Scene& scene, int frames, Process process) {
  const synth::SyntheticCamera cam(scene);
  RobustnessRow row;
  std::vector<double> errors;
  int false_total = 0;
  const int stride = std::max(1, kRobustCycleFrames / std::max(1, frames));
  for (int i = 0; i < frames; ++i) {
    const std::int64_t k = static_cast<std::int64_t>(i) * stride;
    const synth::SyntheticFrame f = cam.render(k);
    const FrameOutcome o = process(Frame{f.image, k, f.truth.stamp_ns, "synthetic"});
    ++row.frames;
    false_total += false_blobs(o.blobs, f.truth);
    row.blobs_dropped += o.dropped;
    if (!o.position_m) continue;
    ++row.tracked;
    const Eigen::Vector3d& t = f.truth.pose->t;
    const double mm = cv::norm(*o.position_m - cv::Vec3d(t.x(), t.y(), t.z())) * 1e3;
    errors.push_back(mm);
    row.wrong += mm > kRobustWrongMm;
  }
  row.false_blobs_per_frame = frames > 0 ? static_cast<double>(false_total) / frames : 0;
  if (!errors.empty()) {
    const auto mid = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
    std::nth_element(errors.begin(), mid, errors.end());
    row.median_mm = *mid;
    row.worst_mm = *std::max_element(errors.begin(), errors.end());
  }
  return row;
}

RobustnessRow score6(const synth::Scene& scene, int frames, std::uint64_t seed, bool adaptive) {
  Mouse6dSetup setup;
  setup.seed = seed;
  device::Mouse6dProcessing processing = mouse6d_processing(setup);
  processing.adaptive_threshold = adaptive;
  device::Mouse6dProcessor proc(mouse6d_camera(setup), processing);
  return score(scene, frames, [&proc](const Frame& f) {
    const device::Mouse6dResult r = proc.process(f);
    FrameOutcome o;
    if (r.tracking() && r.raw_pose) {
      const Eigen::Vector3d& p = r.raw_pose->position_m;
      o.position_m = cv::Vec3d(p.x(), p.y(), p.z());
    }
    for (const detect::Target& b : r.blobs) o.blobs.push_back(b.centre);
    o.dropped = r.blobs_dropped;
    return o;
  });
}

RobustnessRow score4(const synth::Scene& scene, int frames, std::uint64_t seed, bool adaptive) {
  Mouse4dSetup setup;
  setup.seed = seed;
  setup.processing.adaptive_threshold = adaptive;
  device::Mouse4dProcessor proc(make_model(setup), setup.processing);
  return score(scene, frames, [&proc](const Frame& f) {
    const device::Mouse4dResult r = proc.process(f);
    FrameOutcome o;
    if (r.raw.pose) o.position_m = r.raw.pose->position_m;
    for (const detect::Target& s : proc.last_spots()) o.blobs.push_back(s.centre);
    o.dropped = r.blobs_dropped;
    return o;
  });
}

}  // namespace

RobustnessRow measure_robustness(RobustDevice device, const EffectLevel& level, int frames,
                                 std::uint64_t seed) {
  synth::Scene scene = robustness_scene(device, seed);
  level.apply(scene);
  RobustnessRow row = device == RobustDevice::Mouse6d
                          ? score6(scene, frames, seed, level.adaptive_threshold)
                          : score4(scene, frames, seed, level.adaptive_threshold);
  row.device = to_string(device);
  row.effect = level.effect;
  row.strength = level.strength;
  row.flags = level.flags;
  return row;
}

std::vector<RobustnessRow> run_robustness(const RobustnessOptions& options) {
  std::vector<RobustnessRow> rows;
  for (const RobustDevice d : options.devices)
    for (const EffectLevel& level : robustness_levels(d))
      rows.push_back(measure_robustness(d, level, options.frames, options.seed));
  return rows;
}

}  // namespace vg::protocol
