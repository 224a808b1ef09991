#pragma once
// vg-tracker's exit codes (documented in --help and docs/tracker.md).
namespace vg::app {

enum ExitCode : int {
  kExitOk = 0,       // end of a file source, --duration reached, or SIGINT/SIGTERM
  kExitRuntime = 1,  // the graph failed while running (corrupt frame, DDS failure, ...)
  kExitUsage = 2,    // bad command line or config file (unknown mode, bad value, ...)
  kExitInput = 3,    // a camera file, device file or source that cannot be used
  kExitOutput = 4,   // an output cannot be written or made (record, video, --self-calibrate)
  kExitDds = 5,      // the DDS domain cannot be created (config, domain id)
};

}  // namespace vg::app
