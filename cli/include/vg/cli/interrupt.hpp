#pragma once
// Ctrl-C and SIGTERM for the command-line tools: the first call installs handlers for both
// that set the returned flag; a tool's loop polls it and ends as if its run were over (the
// summary is printed, outputs are closed). Every later call returns the same flag.
#include <atomic>

namespace vg::cli {

const std::atomic<bool>& stop_on_interrupt();

}  // namespace vg::cli
