#pragma once
// The synthetic camera as a Vision Graph frame source (library vg_synth_source; the renderer,
// vg_synth, knows nothing of the graph). Registered in a SourceRegistry as "synthetic:NAME" for
// every named scene:
//   synthetic:mouse6d-grid[?frames=N&seed=S&fps=F&noise=0|1&read_noise=DN&ambient=DN&blur=K]
// fps=0 (the default) is file-like: every frame, as fast as the graph takes them, then the end;
// fps>0 paces the frames like a live camera. frames defaults to the scene's count.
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

class SyntheticCameraGrabber final : public graph::Grabber<Frame> {
 public:
  // frames < 0: the scene's count (a scene without one runs until stopped). pace_fps 0: no
  // pacing. Throws std::invalid_argument for a bad scene.
  SyntheticCameraGrabber(Scene scene, std::int64_t frames = -1, double pace_fps = 0.0,
                         std::string node_name = "synthetic-camera");

  const SyntheticCamera& camera() const noexcept { return camera_; }
  std::int64_t frames() const noexcept { return frames_; }
  // Ground truth of frame `index` (the frame's Frame::index).
  FrameTruth truth(std::int64_t index) const { return camera_.truth(index); }

 protected:
  std::optional<Frame> grab() override;

 private:
  SyntheticCamera camera_;
  std::int64_t frames_;
  double pace_fps_;
  std::string source_;
  std::int64_t next_{0};
  Nanos start_ns_{0};
};

// Adds "synthetic:NAME" for every name in scene_names() (and "synthetic:camera", an alias of
// mouse6d-static) to the registry.
void register_synthetic_sources(io::SourceRegistry& registry);

}  // namespace vg::synth
