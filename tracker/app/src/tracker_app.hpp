#pragma once
// vg-tracker's body: opens every device's source and pipeline, then the outputs (DDS, record,
// video), builds one graph per device under one NodeManager, runs it with a status line, and
// returns the exit code. Inputs are checked before any output is created, so a bad input
// leaves nothing behind.
#include "tracker_options.hpp"

namespace vg::app {

int run_tracker(const TrackerOptions& options);

}  // namespace vg::app
