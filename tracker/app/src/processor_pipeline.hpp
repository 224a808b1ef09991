#pragma once
// A mode pipeline around one vg_device processor: each frame's result becomes the samples to
// publish (samples_of, one overload per result type) and the preview's overlay.
#include <utility>

#include "mode_pipeline.hpp"

namespace vg::app {

template <class Processor>
class ProcessorPipeline final : public ModePipeline {
 public:
  // Reads the device's camera file now (throws InputError naming it).
  template <class Processing>
  ProcessorPipeline(const DeviceOptions& device, Processing processing)
      : options_(device), processor_(camera_source(device), std::move(processing)) {}

  publish::SampleBatch process(const Frame& frame, device::Overlay& overlay) override {
    auto result = processor_.process(frame);
    overlay = std::move(result.overlay);
    return samples_of(options_, result);
  }

 private:
  DeviceOptions options_;
  Processor processor_;
};

}  // namespace vg::app
