#pragma once
// The graph node of one device: a graph::Processor that runs the device's processor of
// vg_device (detect -> identify -> pose -> filter) on each frame and pushes what it found as
// the samples to publish (samples_of, one overload per result type) and, when a preview is
// connected, the annotated frame.
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "status_line.hpp"
#include "tracked_frame.hpp"
#include "tracker_options.hpp"
#include "vg/core/frame.hpp"
#include "vg/device/camera_source.hpp"
#include "vg/device/overlay.hpp"
#include "vg/graph/processor.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

// A camera, device file or frame the tracker cannot use; the message names it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The ports every device node has, whatever its processor.
class DeviceNodeBase : public graph::Processor {
 public:
  using graph::Processor::Processor;

  graph::InputPort<Frame> input{*this};
  graph::OutputPort<publish::SampleBatch> samples{*this};
  graph::OutputPort<TrackedFrame> view{*this};

  // One frame: the samples to publish, in publication order, and the preview's overlay.
  // Throws (InputError, device::DeviceError) for a frame the device cannot use at all, e.g. a
  // size its camera file was not calibrated for.
  virtual publish::SampleBatch track(const Frame& frame, device::Overlay& overlay) = 0;

  // The frames whose blobs were more than the detector's cap (for the status).
  const BlobCapTally& blob_cap() const noexcept { return blob_cap_; }

 protected:
  bool process() final;
  BlobCapTally blob_cap_;
};

// DeviceNode<device::Mouse6dProcessor> and so on: samples_of(options, result) gives the
// samples of each of the processor's results.
template <class DeviceProcessor>
class DeviceNode final : public DeviceNodeBase {
 public:
  template <class... ProcessorArgs>
  DeviceNode(std::string name, DeviceOptions options, ProcessorArgs&&... args)
      : DeviceNodeBase(std::move(name)),
        options_(std::move(options)),
        processor_(std::forward<ProcessorArgs>(args)...) {}

  publish::SampleBatch track(const Frame& frame, device::Overlay& overlay) override {
    auto result = processor_.process(frame);
    if constexpr (requires { result.blobs_dropped; })
      blob_cap_.add(result.blobs_found, result.blobs_dropped);
    overlay = std::move(result.overlay);
    return samples_of(options_, result);
  }

  const DeviceProcessor& processor() const noexcept { return processor_; }

 private:
  DeviceOptions options_;
  DeviceProcessor processor_;
};

// The node of a device, named `name`: reads its camera and device files now (throws
// InputError naming the file); the camera model is fixed on the first frame, when the image
// size is known.
std::unique_ptr<DeviceNodeBase> make_device_node(std::string name, const DeviceOptions& device);

// The camera of a device: its camera file (read now; throws InputError) or the FOV model.
device::CameraSource camera_source(const DeviceOptions& device);

// The sample header of a frame.
record::SampleHeader header_of(const DeviceOptions& device, std::int64_t frame, Nanos capture_ns);

}  // namespace vg::app
