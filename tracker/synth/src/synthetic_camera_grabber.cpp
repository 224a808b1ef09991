#include "vg/synth/synthetic_camera_grabber.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "vg/io/frame_stamps.hpp"
#include "vg/io/source_error.hpp"
#include "vg/io/source_registry.hpp"
#include "vg/synth/rig.hpp"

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

// Camera `id` of the rig file `rig_path`: the world scene seen from it, clocked.
Scene rig_camera_scene(const io::SourceSpec& spec, const Scene& world, const std::string& rig_path,
                       const std::string& id) {
  if (rig_path.empty() || id.empty())
    throw io::SourceError("source '" + spec.uri + "': rig and camera go together (rig=RIG.yaml" +
                          "&camera=ID, docs/synth.md)");
  if (!world.device || world.screen)
    throw io::SourceError("source '" + spec.uri + "': rig= renders an LED device (mouse6d or " +
                          "mouse4d scenes), not a projected screen");
  const RigCameraOfFile c = read_rig_camera(rig_path, id);
  return camera_scene(world, c.camera, c.index);
}

io::OpenedSource open_scene(const io::SourceSpec& spec, const std::string& scene_name) {
  io::OpenedSource out;
  try {
    Scene scene = make_scene(scene_name);
    SyntheticSourceOptions o;
    o.fps = scene.fps;  // a camera runs at its rate unless told otherwise
    std::string rig, camera_id;
    for (const auto& [key, value] : spec.params) {
      if (key == "rig")
        rig = value;
      else if (key == "camera")
        camera_id = value;
      else if (key == "frames")
        o.frames = parse_number<std::int64_t>(spec, key, value);
      else if (key == "fps")
        o.fps = parse_number<double>(spec, key, value);
      else if (key == "loop")
        o.loop = parse_number<int>(spec, key, value) != 0;
      else if (key == "seed")
        scene.seed = parse_number<std::uint64_t>(spec, key, value);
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
                              "' (known: frames, fps, loop, seed, noise, read_noise, ambient, "
                              "blur, rig, camera)");
    }
    if (spec.params.count("rig") || spec.params.count("camera")) {
      if (o.fps <= 0.0)
        throw io::SourceError("source '" + spec.uri + "': a rig camera is paced: fps must be " +
                              "above 0");
      scene = rig_camera_scene(spec, scene, rig, camera_id);
      o.clocked = true;
    }
    auto g =
        std::make_unique<SyntheticCameraGrabber>(std::move(scene), o, "synthetic-" + scene_name);
    out.description = g->describe();
    out.live = g->paced();
    out.stamps_are_now = g->paced();
    out.grabber = std::move(g);
  } catch (const std::invalid_argument& e) {
    throw io::SourceError("source '" + spec.uri + "': " + e.what());
  }
  return out;
}

}  // namespace

SyntheticCameraGrabber::SyntheticCameraGrabber(Scene scene, SyntheticSourceOptions options,
                                               std::string node_name)
    : graph::Grabber<Frame>(std::move(node_name)),
      camera_(std::move(scene)),
      options_(options),
      scene_frames_(camera_.scene().frame_count()),
      source_("synthetic:" + camera_.scene().name) {
  if (options_.frames == 0 || options_.frames < -1)
    throw std::invalid_argument("synthetic camera: frames must be positive");
  if (!(options_.fps >= 0.0 && options_.fps <= 10000.0))
    throw std::invalid_argument("synthetic camera: fps must be 0..10000");
  if (options_.clocked && !(options_.fps > 0.0))
    throw std::invalid_argument("synthetic camera: a clocked script needs fps above 0");
  if (options_.clocked)
    limit_ = options_.frames > 0 ? options_.frames : -1;
  else if (options_.frames > 0)
    limit_ = options_.loop || scene_frames_ < 0 ? options_.frames
                                                : std::min(options_.frames, scene_frames_);
  else
    limit_ = options_.loop ? -1 : scene_frames_;
}

std::int64_t SyntheticCameraGrabber::scene_frame(std::int64_t index) const {
  return options_.loop && scene_frames_ > 0 ? index % scene_frames_ : index;
}

std::string SyntheticCameraGrabber::describe() const {
  std::ostringstream out;
  const auto& cam = camera_.scene().camera;
  out << "built-in synthetic camera, scene " << camera_.scene().name << " (" << cam.width() << 'x'
      << cam.height() << ", ";
  if (limit_ < 0)
    out << "endless";
  else
    out << limit_ << " frames";
  if (options_.loop && !options_.clocked) out << ", looped";
  if (options_.clocked) out << ", its script on the capture clock";
  if (options_.fps > 0)
    out << " at " << options_.fps << " fps)";
  else
    out << ", unpaced)";
  return out.str();
}

std::optional<Frame> SyntheticCameraGrabber::grab() {
  if (limit_ >= 0 && next_ >= limit_) return std::nullopt;
  if (next_ == 0) start_ns_ = monotonic_now_ns();
  if (options_.fps > 0.0) {
    // A live camera delivers frame k at start + k / fps.
    const Nanos due =
        start_ns_ + static_cast<Nanos>(static_cast<double>(next_) * 1e9 / options_.fps);
    for (Nanos now = monotonic_now_ns(); now < due && !stop_requested(); now = monotonic_now_ns())
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min(due - now, kMaxSleepSliceNs)));
    if (stop_requested()) return std::nullopt;
  }
  Frame f;
  if (options_.clocked) {
    // The stamp first: the device is drawn where the script has it at that instant.
    f.capture_ns = monotonic_now_ns();
    f.image = camera_.render(next_, clock_frame_time(camera_.scene(), f.capture_ns)).image;
  } else {
    f.image = camera_.render(scene_frame(next_)).image;
    // Paced, the time it is delivered; file-like, the scene's time (frame index / the scene's
    // rate from the first frame), as a recording's frames carry theirs.
    f.capture_ns =
        paced() ? monotonic_now_ns() : io::rate_stamp(start_ns_, next_, camera_.scene().fps);
  }
  f.index = next_++;
  f.source = source_;
  return f;
}

FrameTruth SyntheticCameraGrabber::truth(std::int64_t index, Nanos stamp_ns) const {
  FrameTruth t = camera_.truth(index, clock_frame_time(camera_.scene(), stamp_ns));
  t.stamp_ns = stamp_ns;
  return t;
}

void register_synthetic_sources(io::SourceRegistry& registry) {
  for (const std::string& name : scene_names())
    registry.add("synthetic:" + name,
                 [name](const io::SourceSpec& spec) { return open_scene(spec, name); });
  registry.add("synthetic:camera",
               [](const io::SourceSpec& spec) { return open_scene(spec, "mouse6d-static"); });
  // Any other name: make_scene names the known scenes.
  registry.add("synthetic",
               [](const io::SourceSpec& spec) { return open_scene(spec, spec.target); });
}

}  // namespace vg::synth
