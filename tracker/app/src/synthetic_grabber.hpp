#pragma once
// The built-in synthetic camera (vg::synth scenes) as a frame source: synthetic:NAME.
// Parameters: frames=N (stop after N frames; default: the scene's length), fps=F (0: unpaced,
// every frame delivered like a file; default: the scene's rate, a live source), loop=1
// (repeat the scene endlessly), seed=S (sensor noise).
#include <cstdint>
#include <optional>
#include <string>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::app {

struct SyntheticOptions {
  std::string scene;
  std::int64_t frames{-1};  // -1: the scene's own count
  double fps{-1};           // -1: the scene's rate; 0: unpaced
  bool loop{false};
  std::optional<std::uint64_t> seed;
};

class SyntheticGrabber final : public graph::Grabber<Frame> {
 public:
  // Throws std::invalid_argument for an unknown scene or bad options.
  explicit SyntheticGrabber(SyntheticOptions options);

  const synth::SyntheticCamera& camera() const noexcept { return camera_; }
  bool paced() const noexcept { return fps_ > 0; }
  std::string describe() const;

 protected:
  std::optional<Frame> grab() override;

 private:
  SyntheticOptions options_;
  synth::SyntheticCamera camera_;
  std::int64_t scene_frames_;
  std::int64_t limit_;  // -1: endless
  double fps_;
  std::int64_t next_{0};
  Nanos start_ns_{0};
};

}  // namespace vg::app
