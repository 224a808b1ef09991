#pragma once
// Every --source vg-tracker understands: vg::io's built-ins (video file, image sequence,
// synthetic:spots), v4l2:/dev/videoN (vg::capture) and synthetic:NAME (the synth scenes).
#include <functional>
#include <memory>
#include <string>

#include "tracker_options.hpp"
#include "vg/capture/reconnecting_camera.hpp"
#include "vg/io/source_registry.hpp"

namespace vg::app {

using LinkListener = std::function<void(const capture::LinkEvent&)>;

// `device` supplies the V4L2 settings (size, rate, format, controls, stall timeout); `link`
// hears about camera losses, stalls and recoveries; `device_io` is what V4L2 goes through
// (nullptr: the real system calls; tests pass the fake camera).
io::SourceRegistry make_source_registry(const DeviceOptions& device, LinkListener link,
                                        std::shared_ptr<capture::DeviceIo> device_io = nullptr);

// The default source of a mode when --source is absent: the built-in synthetic camera.
std::string default_source(Mode mode);

}  // namespace vg::app
