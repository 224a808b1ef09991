#pragma once
// The processing of one mode, frame by frame, for the tracker: the device processor of
// vg_device (detect -> identify -> pose -> filter), its result turned into the samples to
// publish and the preview's overlay. No DDS, no graph.
#include <memory>
#include <stdexcept>

#include "tracker_options.hpp"
#include "vg/core/frame.hpp"
#include "vg/device/camera_source.hpp"
#include "vg/device/overlay.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

class ModePipeline {
 public:
  virtual ~ModePipeline() = default;
  // The samples for this frame, in publication order. Throws InputError for a frame the
  // pipeline cannot use at all (e.g. a size the camera file was not calibrated for).
  virtual publish::SampleBatch process(const Frame& frame, device::Overlay& overlay) = 0;
};

// Reads the camera and device files now (throws InputError naming the file); the camera model
// is fixed on the first frame, when the image size is known.
std::unique_ptr<ModePipeline> make_pipeline(const DeviceOptions& device);

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The camera of a device: its camera file (read now; throws InputError) or the FOV model.
device::CameraSource camera_source(const DeviceOptions& device);

// The sample header of a frame.
record::SampleHeader header_of(const DeviceOptions& device, std::int64_t frame, Nanos capture_ns);

}  // namespace vg::app
