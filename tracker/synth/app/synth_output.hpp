#pragma once
// What vg-synth writes into one source folder (frames, truth.jsonl, camera.yaml), shared by the
// one-camera run and each camera of a rig (rig_output.hpp).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth::app {

// The files vg-synth writes into a source folder: NNNNN.png, truth.jsonl, camera.yaml.
bool synth_owns(const std::string& name);

// Creates dir, opens its truth.jsonl into truth and writes its camera.yaml; false after
// reporting what could not be written.
bool open_outputs(const std::filesystem::path& dir, const Scene& scene, std::ofstream& truth);

// Renders (or, truth_only, only computes the truth of) every frame into dir; false after
// reporting a file it could not write.
bool write_frames(const SyntheticCamera& camera, std::int64_t frames,
                  const std::filesystem::path& dir, std::ofstream& truth, bool truth_only,
                  bool quiet);

}  // namespace vg::synth::app
