// libFuzzer target for the vg-tracker config file (YAML): any bytes are a config file, read with
// load_config_file. The contract: the file loads or it is refused with a UsageError naming the
// file. A crash, a sanitizer report, any other exception, a 10 s hang or 1 GB of memory is a
// finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tracker_options.hpp"
#include "vg/fuzzing/scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const vg::fuzzing::ScratchFile scratch("config.yaml", data, size);
  const std::string path = scratch.path().string();
  vg::app::TrackerOptions options;
  try {
    vg::app::load_config_file(path, options);
  } catch (const vg::app::UsageError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();
  }
  return 0;
}
