#pragma once
// Every --source vg-tracker understands: vg::io's built-ins (video file, image sequence,
// synthetic:spots), v4l2:/dev/videoN (vg::capture) and synthetic:NAME (the synth scenes).
#include <functional>
#include <string>

#include "tracker_options.hpp"
#include "vg/capture/reconnecting_camera.hpp"
#include "vg/io/source_registry.hpp"

namespace vg::app {

using LinkListener = std::function<void(const capture::LinkEvent&)>;

// `device` supplies the V4L2 settings (size, rate, format, controls); `link` hears about
// camera losses and reconnections.
io::SourceRegistry make_source_registry(const DeviceOptions& device, LinkListener link);

// The default source of a mode when --source is absent: the built-in synthetic camera.
std::string default_source(Mode mode);

}  // namespace vg::app
