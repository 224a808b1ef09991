#include "vg/synth/synthetic_camera_grabber.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "vg/io/source_error.hpp"
#include "vg/io/source_registry.hpp"

namespace vg::synth {

namespace {

constexpr Nanos kMaxSleepSliceNs = 5'000'000;  // stay responsive to stop requests

template <class Number>
Number parse_number(const io::SourceSpec& spec, const std::string& key, const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty())
    throw io::SourceError("source '" + spec.uri + "': parameter " + key + "='" + text +
                          "' is not a valid number");
  return value;
}

io::OpenedSource open_scene(const io::SourceSpec& spec, const std::string& scene_name) {
  Scene scene = make_scene(scene_name);
  std::int64_t frames = -1;
  double fps = 0.0;
  for (const auto& [key, value] : spec.params) {
    if (key == "frames")
      frames = parse_number<std::int64_t>(spec, key, value);
    else if (key == "seed")
      scene.seed = parse_number<std::uint64_t>(spec, key, value);
    else if (key == "fps")
      fps = parse_number<double>(spec, key, value);
    else if (key == "noise")
      scene.sensor.noise = parse_number<int>(spec, key, value) != 0;
    else if (key == "read_noise")
      scene.sensor.read_noise_dn = parse_number<double>(spec, key, value);
    else if (key == "ambient")
      scene.sensor.ambient_dn = parse_number<double>(spec, key, value);
    else if (key == "blur")
      scene.motion_blur_samples = parse_number<int>(spec, key, value);
    else
      throw io::SourceError("source '" + spec.uri + "': unknown parameter '" + key +
                            "' (known: frames, seed, fps, noise, read_noise, ambient, blur)");
  }
  if (fps < 0.0) throw io::SourceError("source '" + spec.uri + "': fps must be >= 0");
  io::OpenedSource out;
  try {
    auto g = std::make_unique<SyntheticCameraGrabber>(std::move(scene), frames, fps);
    out.description = "synthetic camera, scene " + scene_name + ", " +
                      (g->frames() >= 0 ? std::to_string(g->frames()) + " frames" : "endless") +
                      (fps > 0.0 ? ", paced at " + std::to_string(fps) + " fps" : ", unpaced");
    out.grabber = std::move(g);
  } catch (const std::invalid_argument& e) {
    throw io::SourceError("source '" + spec.uri + "': " + e.what());
  }
  out.live = fps > 0.0;
  return out;
}

}  // namespace

SyntheticCameraGrabber::SyntheticCameraGrabber(Scene scene, std::int64_t frames, double pace_fps,
                                               std::string node_name)
    : graph::Grabber<Frame>(std::move(node_name)),
      camera_(std::move(scene)),
      frames_(frames >= 0 ? frames : camera_.scene().frame_count()),
      pace_fps_(pace_fps),
      source_("synthetic:" + camera_.scene().name) {
  if (!(pace_fps_ >= 0.0)) throw std::invalid_argument("synthetic camera: pace fps must be >= 0");
}

std::optional<Frame> SyntheticCameraGrabber::grab() {
  if (frames_ >= 0 && next_ >= frames_) return std::nullopt;
  if (next_ == 0) start_ns_ = monotonic_now_ns();
  if (pace_fps_ > 0.0) {
    const Nanos due = start_ns_ + static_cast<Nanos>(static_cast<double>(next_) * 1e9 / pace_fps_);
    for (Nanos now = monotonic_now_ns(); now < due && !stop_requested(); now = monotonic_now_ns())
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min(due - now, kMaxSleepSliceNs)));
    if (stop_requested()) return std::nullopt;
  }
  SyntheticFrame rendered = camera_.render(next_);
  Frame f;
  f.image = std::move(rendered.image);
  f.index = next_++;
  f.capture_ns = monotonic_now_ns();
  f.source = source_;
  return f;
}

void register_synthetic_sources(io::SourceRegistry& registry) {
  for (const std::string& name : scene_names())
    registry.add("synthetic:" + name,
                 [name](const io::SourceSpec& spec) { return open_scene(spec, name); });
  registry.add("synthetic:camera",
               [](const io::SourceSpec& spec) { return open_scene(spec, "mouse6d-static"); });
}

}  // namespace vg::synth
