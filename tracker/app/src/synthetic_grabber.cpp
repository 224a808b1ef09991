#include "synthetic_grabber.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace vg::app {
namespace {

synth::Scene scene_for(const SyntheticOptions& o) {
  synth::Scene s = synth::make_scene(o.scene);
  if (o.seed) s.seed = *o.seed;
  return s;
}

}  // namespace

SyntheticGrabber::SyntheticGrabber(SyntheticOptions options)
    : graph::Grabber<Frame>("synthetic-" + options.scene),
      options_(std::move(options)),
      camera_(scene_for(options_)),
      scene_frames_(camera_.scene().frame_count()),
      fps_(options_.fps < 0 ? camera_.scene().fps : options_.fps) {
  if (options_.frames == 0 || options_.frames < -1)
    throw std::invalid_argument("synthetic: frames must be positive");
  if (fps_ > 10000) throw std::invalid_argument("synthetic: fps must be 0..10000");
  if (options_.frames > 0)
    limit_ = options_.frames;
  else if (options_.loop || scene_frames_ < 0)
    limit_ = -1;
  else
    limit_ = scene_frames_;
  if (!options_.loop && scene_frames_ > 0 && limit_ > scene_frames_) limit_ = scene_frames_;
}

std::string SyntheticGrabber::describe() const {
  std::ostringstream out;
  const auto& cam = camera_.scene().camera;
  out << "built-in synthetic camera, scene " << options_.scene << " (" << cam.width << 'x'
      << cam.height << ", ";
  if (limit_ < 0)
    out << "endless";
  else
    out << limit_ << " frames";
  if (fps_ > 0)
    out << " at " << fps_ << " fps)";
  else
    out << ", unpaced)";
  return out.str();
}

std::optional<Frame> SyntheticGrabber::grab() {
  if (limit_ >= 0 && next_ >= limit_) return std::nullopt;
  if (next_ == 0) start_ns_ = monotonic_now_ns();
  if (fps_ > 0) {
    // A live camera delivers frame k at start + k / fps.
    const Nanos due = start_ns_ + static_cast<Nanos>(static_cast<double>(next_) * 1e9 / fps_);
    while (!stop_requested()) {
      const Nanos now = monotonic_now_ns();
      if (now >= due) break;
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<Nanos>(due - now, 20'000'000)));
    }
    if (stop_requested()) return std::nullopt;
  }
  const std::int64_t scene_frame = scene_frames_ > 0 ? next_ % scene_frames_ : next_;
  synth::SyntheticFrame rendered = camera_.render(scene_frame);
  Frame f;
  f.image = std::move(rendered.image);
  f.index = next_++;
  f.capture_ns = monotonic_now_ns();
  f.source = "synthetic:" + options_.scene;
  return f;
}

}  // namespace vg::app
