#include "mouse6d_pipeline.hpp"

namespace vg::app {
namespace {

device::Mouse6dProcessing processing_for(const DeviceOptions& d) {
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
  p.filter = d.filter == FilterKind::OneEuro ? "oneeuro" : "none";
  return p;
}

record::TrackingState state_of(device::TrackingState s) {
  switch (s) {
    case device::TrackingState::Tracking:
      return record::TrackingState::Tracking;
    case device::TrackingState::Initialising:
      return record::TrackingState::Initialising;
    case device::TrackingState::Lost:
      break;
  }
  return record::TrackingState::Lost;
}

}  // namespace

Mouse6dPipeline::Mouse6dPipeline(const DeviceOptions& device)
    : options_(device), processor_(camera_source(device), processing_for(device)) {}

publish::SampleBatch Mouse6dPipeline::process(const Frame& frame, device::Overlay& overlay) {
  device::Mouse6dResult r = processor_.process(frame);
  overlay = std::move(r.overlay);
  record::Pose6Sample s;
  s.header = header_of(options_, r.frame, r.capture_ns);
  s.state = state_of(r.state);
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
