#pragma once
// What the tracker asks of a V4L2 camera.
#include <optional>
#include <string>
#include <vector>

#include "vg/capture/pixel_format.hpp"

namespace vg::capture {

struct CaptureSettings {
  std::string device{"/dev/video0"};
  int width{640};
  int height{480};
  double fps{60.0};
  // Tried in this order; the first the device offers and accepts wins.
  std::vector<PixelFormat> formats{PixelFormat::Grey, PixelFormat::Yuyv, PixelFormat::Mjpeg};
  int buffers{4};
  // Thesis 4.x: "all camera auto-adjustments are turned off". When true, auto exposure, auto
  // gain and auto white balance are switched off and the manual values below applied.
  bool manual_controls{true};
  std::optional<int> exposure;         // V4L2_CID_EXPOSURE_ABSOLUTE, units of 100 us
  std::optional<int> gain;             // V4L2_CID_GAIN, driver units
  std::optional<int> white_balance_k;  // V4L2_CID_WHITE_BALANCE_TEMPERATURE, kelvin
  int poll_timeout_ms{1000};
  // A camera that stays open but sends no usable frame for this long is reported as stalled
  // and restarted (ReconnectingCamera). 0: max(1 s, 10 frame periods) of the negotiated rate.
  int stall_timeout_ms{0};
};

// The stall timeout in force: settings.stall_timeout_ms, or max(1 s, 10 frame periods) of
// `negotiated_fps` (the driver's rate; the requested one when the driver reports none).
int effective_stall_timeout_ms(const CaptureSettings& settings, double negotiated_fps);

}  // namespace vg::capture
