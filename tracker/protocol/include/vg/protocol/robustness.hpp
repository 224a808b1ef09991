#pragma once
// The robustness table (docs/protocol.md "Robustness"): the 6-DOF and 4-DOF mice moved by hand
// in front of the synthetic camera with one camera effect at a time (docs/synth.md "Camera
// effects"), each at a mild, a realistic and a severe setting, processed by the tracker's own
// device processors and scored against the renderer's truth.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "vg/protocol/stats.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

enum class RobustDevice { Mouse6d, Mouse4d };
const char* to_string(RobustDevice device);

// One effect at one strength: what it sets on the scene, as vg-synth's flags say it.
struct EffectLevel {
  std::string effect;    // e.g. "rolling shutter"
  std::string strength;  // "none", "mild", "realistic" or "severe"
  std::string flags;     // the vg-synth flags of the same setting
  std::function<void(synth::Scene&)> apply;
  // The tracker with its adaptive threshold (Mouse4dProcessing / Mouse6dProcessing::
  // adaptive_threshold) instead of the fixed one.
  bool adaptive_threshold{false};
};

// "clean" first, then every effect at its three strengths, for the device's scene.
std::vector<EffectLevel> robustness_levels(RobustDevice device);

// The hand-held motion: one Lissajous cycle in kRobustCycleFrames frames at 60 fps, the 6-DOF
// pattern around 35 cm (+-5, 3, 5 cm; +-15, 15, 30 degrees), the 4-DOF pair around 1 m (+-15,
// 10, 30 cm; roll +-30 degrees).
inline constexpr int kRobustCycleFrames = 240;
synth::LissajousSpec robustness_motion(RobustDevice device);
// Its scene with no effect, on the thesis camera with a k1 = -0.2 lens (a perfect calibration
// given to the tracker), read noise 2 DN.
synth::Scene robustness_scene(RobustDevice device, std::uint64_t seed);

// A frame is counted wrong when it is tracked more than this far from the truth.
inline constexpr double kRobustWrongMm = 5.0;

struct RobustnessRow {
  std::string device, effect, strength, flags;
  int frames{0};
  int tracked{0};
  double median_mm{kNaN};  // position error over the tracked frames
  double worst_mm{kNaN};
  int wrong{0};  // tracked more than kRobustWrongMm off
  // Blobs (after the fragments are dropped) farther than an LED's radius + 3 px from every
  // lit LED, per frame: what the tracker had to reject.
  double false_blobs_per_frame{0};
  std::uint64_t blobs_dropped{0};  // left out by the detector's cap, over the run
  double tracked_fraction() const { return frames > 0 ? static_cast<double>(tracked) / frames : 0; }
};

// `frames` frames spread evenly over the cycle (every kRobustCycleFrames / frames-th).
RobustnessRow measure_robustness(RobustDevice device, const EffectLevel& level, int frames,
                                 std::uint64_t seed);

struct RobustnessOptions {
  int frames{240};  // per row (--quick: 60)
  std::uint64_t seed{1};
  std::vector<RobustDevice> devices{RobustDevice::Mouse6d, RobustDevice::Mouse4d};
};

std::vector<RobustnessRow> run_robustness(const RobustnessOptions& options);

// The table and, per device, where each effect stops tracking (tracked below 90 %).
void write_robustness_markdown(const std::vector<RobustnessRow>& rows, int frames, std::ostream& os,
                               const std::string& command);
void write_robustness_csv(const std::vector<RobustnessRow>& rows, std::ostream& os);

}  // namespace vg::protocol
