#include "sources.hpp"

#include <charconv>

#include "synthetic_grabber.hpp"
#include "vg/capture/v4l2_grabber.hpp"
#include "vg/io/source_error.hpp"

namespace vg::app {
namespace {

template <class Number>
Number number(const io::SourceSpec& spec, const std::string& key, const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty())
    throw io::SourceError("source '" + spec.uri + "': parameter " + key + "='" + text +
                          "' is not a valid number");
  return value;
}

io::OpenedSource open_synthetic(const io::SourceSpec& spec) {
  SyntheticOptions o;
  o.scene = spec.target;
  for (const auto& [key, value] : spec.params) {
    if (key == "frames")
      o.frames = number<std::int64_t>(spec, key, value);
    else if (key == "fps")
      o.fps = number<double>(spec, key, value);
    else if (key == "loop")
      o.loop = number<int>(spec, key, value) != 0;
    else if (key == "seed")
      o.seed = number<std::uint64_t>(spec, key, value);
    else
      throw io::SourceError("source '" + spec.uri + "': unknown parameter '" + key +
                            "' (known: frames, fps, loop, seed)");
  }
  std::unique_ptr<SyntheticGrabber> g;
  try {
    g = std::make_unique<SyntheticGrabber>(o);
  } catch (const std::invalid_argument& e) {
    throw io::SourceError("source '" + spec.uri + "': " + e.what());
  }
  io::OpenedSource out;
  out.live = g->paced();
  out.description = g->describe();
  out.grabber = std::move(g);
  return out;
}

}  // namespace

std::string default_source(Mode mode) {
  switch (mode) {
    case Mode::Mouse4d:
      return "synthetic:mouse4d-grid";
    case Mode::Mouse6d:
      return "synthetic:mouse6d-lissajous";
    case Mode::Laser:
      return "synthetic:laser";
  }
  return {};
}

io::SourceRegistry make_source_registry(const DeviceOptions& device, LinkListener link) {
  io::SourceRegistry registry = io::SourceRegistry::with_builtins();
  registry.add("synthetic", open_synthetic);
  registry.add("v4l2", [device, link](const io::SourceSpec& spec) {
    capture::CaptureSettings s;
    s.device = spec.target;
    s.width = device.width;
    s.height = device.height;
    s.fps = device.fps;
    if (!device.pixel_format.empty())
      s.formats = {*capture::parse_pixel_format(device.pixel_format)};
    s.manual_controls = !device.auto_controls;
    s.exposure = device.exposure;
    s.gain = device.gain;
    std::unique_ptr<capture::V4l2Grabber> g;
    try {
      g = std::make_unique<capture::V4l2Grabber>(capture::system_device_io(), s);
    } catch (const capture::CaptureError& e) {
      throw io::SourceError(e.what());
    }
    if (link) g->on_link_event(link);
    io::OpenedSource out;
    out.live = true;
    out.description = g->describe();
    out.grabber = std::move(g);
    return out;
  });
  return registry;
}

}  // namespace vg::app
