#pragma once
// vg-synth --rig N: one scripted device rendered by N cameras around the working volume
// (vg::synth::make_rig), each into its own source folder OUT/camK/ (frames, truth.jsonl in that
// camera's frame, camera.yaml), with OUT/rig.yaml (the cameras' true poses in the world, a rig
// file: docs/camera.md) and OUT/world-truth.jsonl (the device's pose in the world per frame).
#include <cstdint>
#include <string>
#include <vector>

#include "vg/synth/rig.hpp"

namespace vg::synth::app {

struct RigRun {
  RigSpec spec;
  std::string out_dir;
  std::string device_file;  // never replaced
  std::int64_t frames{0};
  bool truth_only{false}, quiet{false}, overwrite{false};
  // --rig-hide camK:FIRST-LAST (frames, inclusive): camera K does not see the device then.
  std::vector<std::string> hide;
};

// Exit status as vg-synth's: 0 written, 2 bad rig or an earlier run in the way, 5 not writable.
int write_rig(const Scene& world, const RigRun& run);

}  // namespace vg::synth::app
