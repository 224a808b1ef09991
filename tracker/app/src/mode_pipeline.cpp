#include "mode_pipeline.hpp"

#include "laser_pipeline.hpp"
#include "mouse4d_pipeline.hpp"
#include "mouse6d_pipeline.hpp"
#include "processor_pipeline.hpp"
#include "vg/camera/camera_file.hpp"

namespace vg::app {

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
  h.capture_ns = capture_ns;
  return h;
}

std::unique_ptr<ModePipeline> make_pipeline(const DeviceOptions& device) {
  switch (device.mode) {
    case Mode::Mouse4d:
      return std::make_unique<ProcessorPipeline<device::Mouse4dProcessor>>(
          device, mouse4d_processing(device));
    case Mode::Mouse6d:
      return std::make_unique<ProcessorPipeline<device::Mouse6dProcessor>>(
          device, mouse6d_processing(device));
    case Mode::Laser:
      return std::make_unique<LaserPipeline>(device);
  }
  throw InputError("unknown mode");
}

}  // namespace vg::app
