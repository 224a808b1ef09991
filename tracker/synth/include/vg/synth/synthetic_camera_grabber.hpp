#pragma once
// The synthetic camera as a Vision Graph frame source (library vg_synth_source; the renderer,
// vg_synth, knows nothing of the graph). Registered in a SourceRegistry as "synthetic:NAME" for
// every named scene (the tracker's --source synthetic:NAME):
//   synthetic:NAME[?frames=N&fps=F&loop=1&seed=S&noise=0|1&read_noise=DN&ambient=DN&blur=K]
// fps defaults to the scene's rate: a live camera, paced, dropping to the newest frame; fps=0 is
// file-like: every frame, as fast as the graph takes them, then the end, each stamped with the
// scene's time (the first frame's start + index / the scene's rate), not the render's. frames
// defaults to the scene's count; loop=1 repeats the scene endlessly (frame indices keep counting).
//   synthetic:NAME?rig=RIG.yaml&camera=ID[&fps=F&frames=N&...]
// is camera ID of a rig file (vg-synth --rig writes one): the scene seen from that camera, with
// its lens, paced and endless, its script's time taken from each frame's capture stamp
// (clock_frame_time, rig.hpp), so that trackers started at any time, at any rate, each on one
// camera of the rig, see the same device pose at the same stamp.
#include <cstdint>
#include <optional>
#include <string>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::io {
class SourceRegistry;
}

namespace vg::synth {

struct SyntheticSourceOptions {
  std::int64_t frames{-1};  // -1: the scene's count (endless with loop or an endless scene)
  double fps{0.0};          // 0: unpaced (file-like); > 0: paced like a live camera
  bool loop{false};         // repeat the scene; with frames, stop after that many in total
  // The script's time from the capture stamp (clock_frame_time) instead of the frame index:
  // endless unless frames is given; needs fps > 0.
  bool clocked{false};
};

class SyntheticCameraGrabber final : public graph::Grabber<Frame> {
 public:
  // Throws std::invalid_argument for a bad scene, frames == 0 or < -1, fps outside 0..10000,
  // clocked and not paced.
  SyntheticCameraGrabber(Scene scene, SyntheticSourceOptions options = {},
                         std::string node_name = "synthetic-camera");

  const SyntheticCamera& camera() const noexcept { return camera_; }
  // Frames it delivers in all (-1: endless).
  std::int64_t frames() const noexcept { return limit_; }
  bool paced() const noexcept { return options_.fps > 0; }
  // E.g. "built-in synthetic camera, scene laser (640x480, 310 frames at 60 fps)".
  std::string describe() const;
  // Ground truth of the frame whose Frame::index is `index` (the scene frame, with loop).
  // Not clocked: only the index counts.
  FrameTruth truth(std::int64_t index) const { return camera_.truth(scene_frame(index)); }
  // Clocked: the truth of the frame `index` stamped `stamp_ns` (its Frame::capture_ns).
  FrameTruth truth(std::int64_t index, Nanos stamp_ns) const;
  bool clocked() const noexcept { return options_.clocked; }

 protected:
  std::optional<Frame> grab() override;

 private:
  std::int64_t scene_frame(std::int64_t index) const;

  SyntheticCamera camera_;
  SyntheticSourceOptions options_;
  std::int64_t scene_frames_;
  std::int64_t limit_;
  std::string source_;
  std::int64_t next_{0};
  Nanos start_ns_{0};
};

// Adds "synthetic:NAME" for every name in scene_names(), "synthetic:camera" (an alias of
// mouse6d-static), and "synthetic" for any other name (a clear unknown-scene error).
void register_synthetic_sources(io::SourceRegistry& registry);

}  // namespace vg::synth
