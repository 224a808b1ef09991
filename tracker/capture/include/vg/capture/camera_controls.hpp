#pragma once
// Switches a camera's automatic adjustments off and sets exposure, gain and white balance by
// hand. Controls a device lacks are reported, not treated as errors (webcams differ).
#include <cstdint>
#include <string>
#include <vector>

#include "vg/capture/capture_settings.hpp"
#include "vg/capture/device_io.hpp"

namespace vg::capture {

struct ControlResult {
  std::string name;
  std::uint32_t id{0};
  int value{0};
  enum class Outcome { Set, Unsupported, Failed } outcome{Outcome::Set};
  std::string detail;  // strerror text when Failed
};

std::vector<ControlResult> apply_manual_controls(DeviceIo& io, int fd,
                                                 const CaptureSettings& settings);

// "exposure_auto=manual(1) ok, autogain=0 unsupported, ..." for logs.
std::string describe(const std::vector<ControlResult>& results);

}  // namespace vg::capture
