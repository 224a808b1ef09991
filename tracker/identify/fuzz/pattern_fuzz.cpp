// libFuzzer target for the 6-DOF device file (an LED pattern, YAML or JSON): any bytes are a
// device file's text, read with parse_pattern. The contract: the text gives a Pattern (whose
// constructor checks it: four corners in convex order, at most one trigger, LEDs apart and
// within reach) or it is refused with std::invalid_argument naming the origin. A crash, a
// sanitizer report, any other exception, a 10 s hang or 1 GB of memory is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vg/identify/pattern.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const vg::identify::Pattern p = vg::identify::parse_pattern(text, "fuzz-device.yaml");
    std::set<int> corners(p.corners().begin(), p.corners().end());
    if (corners.size() != 4 || *corners.begin() < 0) std::abort();
    if (*corners.rbegin() >= static_cast<int>(p.leds().size())) std::abort();
    if (p.corners().size() + p.interior().size() != p.leds().size()) std::abort();
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find("fuzz-device.yaml") == std::string::npos) std::abort();
  }
  return 0;
}
