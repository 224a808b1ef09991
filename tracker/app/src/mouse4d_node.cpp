#include "mouse4d_node.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vg/record/validate.hpp"

namespace vg::app {

device::Mouse4dProcessing mouse4d_processing(const DeviceOptions& d) {
  device::Mouse4dProcessing p = device::default_mouse4d_processing();
  if (d.threshold >= 0) p.detect.threshold = d.threshold;
  p.adaptive_threshold = d.adaptive_threshold;
  if (d.max_blobs) {
    p.detect.max_targets = static_cast<std::size_t>(*d.max_blobs);
    p.rules.max_spots = *d.max_blobs;  // the pair search takes every blob kept
  }
  if (!d.device_file.empty()) {
    try {
      p.device = pose4::load_device4(d.device_file);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  p.filter = d.filter.value_or(kDefaultFilter);
  return p;
}

publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse4dResult& r) {
  record::Pose4Sample s;
  s.header = header_of(device, r.frame, r.capture_ns);
  s.leds = std::min(r.raw.quality.plausible_leds, record::kMaxLedsSeen);  // --max-blobs > 64
  if (r.pose) {
    s.state = TrackingState::Tracking;
    s.position_m =
        std::array<double, 3>{r.pose->position_m[0], r.pose->position_m[1], r.pose->position_m[2]};
    s.roll_deg = r.pose->roll_rad * 180.0 / std::numbers::pi;
  } else {
    s.state = TrackingState::Lost;
  }
  return {s};
}

}  // namespace vg::app
