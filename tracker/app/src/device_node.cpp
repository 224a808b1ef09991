#include "device_node.hpp"

#include "laser_node.hpp"
#include "mouse4d_node.hpp"
#include "mouse6d_node.hpp"
#include "self_calibration_node.hpp"
#include "vg/camera/camera_file.hpp"

namespace vg::app {

bool DeviceNodeBase::process() {
  graph::Item<Frame> frame = input.next();
  if (!frame) return false;
  device::Overlay overlay;
  publish::SampleBatch batch = track(*frame, overlay);
  if (view.connected()) view.push(TrackedFrame{*frame, overlay, batch});
  if (batch.empty()) return true;
  return samples.push(std::move(batch));
}

device::CameraSource camera_source(const DeviceOptions& device) {
  if (device.camera_file.empty()) return device::CameraSource::from_fov(device.fov_deg);
  try {
    return device::CameraSource::from_model(camera::read_camera_file(device.camera_file),
                                            device.camera_file);
  } catch (const camera::CameraFileError& e) {
    throw InputError(e.what());
  }
}

record::SampleHeader header_of(const DeviceOptions& device, std::int64_t frame, Nanos capture_ns) {
  record::SampleHeader h;
  h.device = device.device_id;
  h.frame = frame;
  h.capture_ns = on_clock(device.clock, capture_ns);
  return h;
}

// The device file is read before the camera file (its error is the one reported when both
// are bad).
std::unique_ptr<DeviceNodeBase> make_device_node(std::string name, const DeviceOptions& device) {
  switch (device.mode) {
    case Mode::Mouse4d: {
      device::Mouse4dProcessing processing = mouse4d_processing(device);
      return std::make_unique<DeviceNode<device::Mouse4dProcessor>>(
          std::move(name), device, camera_source(device), std::move(processing));
    }
    case Mode::Mouse6d: {
      device::Mouse6dProcessing processing = mouse6d_processing(device);
      if (!device.self_calibrate.empty())
        return std::make_unique<SelfCalibrationNode>(std::move(name), device,
                                                     std::move(processing));
      return std::make_unique<DeviceNode<device::Mouse6dProcessor>>(
          std::move(name), device, camera_source(device), std::move(processing));
    }
    case Mode::Laser: {
      device::LaserProcessing processing = laser_processing(device);
      processing.camera = camera_source(device);  // --camera: the lens undone
      return std::make_unique<DeviceNode<device::LaserProcessor>>(std::move(name), device,
                                                                  std::move(processing));
    }
  }
  throw InputError("unknown mode");
}

}  // namespace vg::app
