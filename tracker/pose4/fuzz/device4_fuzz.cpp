// libFuzzer target for the 4-DOF device file (YAML map): any bytes are a device file, read with
// load_device4. The contract: the file loads, with a baseline in (0, 10] m and an LED diameter
// in [0, 0.1] m, or it is refused with std::invalid_argument naming the file. A crash, a
// sanitizer report, any other exception, a 10 s hang or 1 GB of memory is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "vg/fuzzing/scratch_file.hpp"
#include "vg/pose4/device.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const vg::fuzzing::ScratchFile scratch("device4.yaml", data, size);
  const std::string path = scratch.path().string();
  try {
    const vg::pose4::Device4 d = vg::pose4::load_device4(path);
    if (!(d.baseline_m > 0 && d.baseline_m <= 10.0)) std::abort();
    if (!(d.led_diameter_m >= 0 && d.led_diameter_m <= 0.1)) std::abort();
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();
  }
  return 0;
}
