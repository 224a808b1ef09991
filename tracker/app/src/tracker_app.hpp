#pragma once
// vg-tracker's body: opens every device's source and device node, then the outputs (DDS, record,
// video), builds one graph per device under one NodeManager, runs it with a status line, and
// returns the exit code. Inputs are checked before any output is created, so a bad input
// leaves nothing behind.
#include <memory>

#include "tracker_options.hpp"
#include "vg/capture/device_io.hpp"

namespace vg::app {

// `device_io`: what v4l2: sources go through (nullptr: the real system calls; tests pass the
// fake camera, these machines have none).
int run_tracker(const TrackerOptions& options,
                std::shared_ptr<capture::DeviceIo> device_io = nullptr);

}  // namespace vg::app
