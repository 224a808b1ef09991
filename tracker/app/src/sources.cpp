#include "sources.hpp"

#include "vg/capture/v4l2_grabber.hpp"
#include "vg/io/source_error.hpp"
#include "vg/synth/synthetic_camera_grabber.hpp"

namespace vg::app {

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

io::SourceRegistry make_source_registry(const DeviceOptions& device, LinkListener link,
                                        std::shared_ptr<capture::DeviceIo> device_io) {
  io::SourceRegistry registry = io::SourceRegistry::with_builtins(device.fps.value_or(0.0));
  synth::register_synthetic_sources(registry);
  if (!device_io) device_io = capture::system_device_io();
  registry.add("v4l2", [device, link, device_io](const io::SourceSpec& spec) {
    capture::CaptureSettings s;
    s.device = spec.target;
    s.width = device.width;
    s.height = device.height;
    s.fps = device.fps.value_or(60.0);
    if (!device.pixel_format.empty())
      s.formats = {*capture::parse_pixel_format(device.pixel_format)};
    s.manual_controls = !device.auto_controls;
    s.exposure = device.exposure;
    s.gain = device.gain;
    s.stall_timeout_ms = static_cast<int>(device.stall_timeout_s * 1000.0 + 0.5);
    std::unique_ptr<capture::V4l2Grabber> g;
    try {
      g = std::make_unique<capture::V4l2Grabber>(device_io, s);
    } catch (const capture::CaptureError& e) {
      throw io::SourceError(e.what());
    }
    if (link) g->on_link_event(link);
    io::OpenedSource out;
    out.live = true;
    out.stamps_are_now = true;
    out.description = g->describe();
    out.files = {spec.target};
    out.grabber = std::move(g);
    return out;
  });
  return registry;
}

}  // namespace vg::app
