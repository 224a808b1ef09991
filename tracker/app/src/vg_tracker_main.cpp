// vg-tracker: see --help and docs/tracker.md.
#include <iostream>

#include "exit_codes.hpp"
#include "tracker_app.hpp"
#include "tracker_options.hpp"
#include "vg/capture/device_list.hpp"

int main(int argc, char** argv) {
  using namespace vg::app;
  std::optional<TrackerOptions> options;
  try {
    options = parse_command_line(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "vg-tracker: " << e.what() << '\n';
    return kExitUsage;
  }
  if (!options) return kExitOk;  // --help
  if (options->list_devices) {
    auto io = vg::capture::system_device_io();
    std::cout << vg::capture::format_device_list(
        vg::capture::describe_devices(*io, vg::capture::video_device_paths()));
    return kExitOk;
  }
  try {
    return run_tracker(*options);
  } catch (const std::exception& e) {
    std::cerr << "vg-tracker: " << e.what() << '\n';
    return kExitRuntime;
  }
}
