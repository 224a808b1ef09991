#include "mouse6d_node.hpp"

#include <string>

namespace vg::app {
device::Mouse6dProcessing mouse6d_processing(const DeviceOptions& d) {
  device::Mouse6dProcessing p = device::default_mouse6d_processing();
  if (d.threshold >= 0) p.detect.threshold = d.threshold;
  if (!d.device_file.empty()) {
    try {
      p.pattern = identify::load_pattern(d.device_file);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  p.autocal = d.autocal;
  p.roi.enabled = d.roi;
  p.filter = d.filter;
  return p;
}

publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse6dResult& r) {
  record::Pose6Sample s;
  s.header = header_of(device, r.frame, r.capture_ns);
  s.state = r.state;
  s.leds = r.leds;
  if (r.pose) {
    const pose6::Pose6& p = *r.pose;
    s.position_m = std::array<double, 3>{p.position_m.x(), p.position_m.y(), p.position_m.z()};
    s.quaternion_wxyz = p.quaternion_wxyz;
    s.euler_deg = std::array<double, 3>{p.euler_deg.x(), p.euler_deg.y(), p.euler_deg.z()};
    s.reproj_px = p.reprojection_rms_px;
  }
  publish::SampleBatch batch{s};
  if (r.trigger) {
    record::TriggerSample t;
    t.header = s.header;
    t.pressed = r.trigger->pressed;
    batch.push_back(t);
  }
  return batch;
}

}  // namespace vg::app
