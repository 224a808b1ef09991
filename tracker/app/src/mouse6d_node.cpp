#include "mouse6d_node.hpp"

#include <algorithm>
#include <string>

#include "vg/record/validate.hpp"

namespace vg::app {
device::Mouse6dProcessing mouse6d_processing(const DeviceOptions& d) {
  device::Mouse6dProcessing p = device::default_mouse6d_processing();
  if (d.threshold >= 0) p.detect.threshold = d.threshold;
  p.adaptive_threshold = d.adaptive_threshold;
  if (d.max_blobs) p.detect.max_targets = static_cast<std::size_t>(*d.max_blobs);
  if (!d.device_file.empty()) {
    try {
      p.pattern = identify::load_pattern(d.device_file);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  p.autocal = d.autocal;
  p.roi.enabled = d.roi;
  p.filter = d.filter.value_or(kDefaultFilter);
  p.observations = d.publish_observations;
  return p;
}

namespace {

// What the camera saw (vg/observation6): the identified LEDs and the raw single-view pose.
record::Observation6Sample observation_of(const DeviceOptions& device,
                                          const device::Mouse6dResult& r,
                                          const record::SampleHeader& header) {
  record::Observation6Sample o;
  o.header = header;
  o.camera = device.camera_id.empty() ? std::string(kDefaultCameraId) : device.camera_id;
  o.state = r.state;
  if (r.tracking() && r.raw_pose) {
    const pose6::Pose6& p = *r.raw_pose;
    o.position_m = std::array<double, 3>{p.position_m.x(), p.position_m.y(), p.position_m.z()};
    o.quaternion_wxyz = p.quaternion_wxyz;
  } else if (r.tracking()) {
    o.state = record::TrackingState::Lost;  // no single-view pose to give
  }
  const std::size_t n = std::min(r.observed.size(), record::kMaxObservedLeds);
  o.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const device::ObservedPoint& q = r.observed[i];
    o.points.push_back({q.led,
                        {q.model_m.x(), q.model_m.y(), q.model_m.z()},
                        {q.ideal.x(), q.ideal.y()},
                        q.sigma});
  }
  return o;
}

}  // namespace

publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse6dResult& r) {
  record::Pose6Sample s;
  s.header = header_of(device, r.frame, r.capture_ns);
  s.state = r.state;
  s.leds = std::min(r.leds, record::kMaxLedsSeen);  // blobs seen, with --max-blobs > 64
  if (r.pose) {
    const pose6::Pose6& p = *r.pose;
    s.position_m = std::array<double, 3>{p.position_m.x(), p.position_m.y(), p.position_m.z()};
    s.quaternion_wxyz = p.quaternion_wxyz;
    s.euler_deg = std::array<double, 3>{p.euler_deg.x(), p.euler_deg.y(), p.euler_deg.z()};
    s.reproj_px = p.reprojection_rms_px;
  }
  publish::SampleBatch batch{s};
  if (device.publish_observations) batch.push_back(observation_of(device, r, s.header));
  if (r.trigger) {
    record::TriggerSample t;
    t.header = s.header;
    t.pressed = r.trigger->pressed;
    batch.push_back(t);
  }
  return batch;
}

}  // namespace vg::app
