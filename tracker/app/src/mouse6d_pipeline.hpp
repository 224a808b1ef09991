#pragma once
// 6-DOF mouse (thesis chapter 5): device::Mouse6dProcessor's result as a pose6 sample, and a
// trigger sample on every debounced press/release edge of Lt.
#include "mode_pipeline.hpp"
#include "vg/device/mouse6d_processor.hpp"

namespace vg::app {

class Mouse6dPipeline final : public ModePipeline {
 public:
  // Reads the camera and device (pattern) files now: throws InputError naming them.
  explicit Mouse6dPipeline(const DeviceOptions& device);
  publish::SampleBatch process(const Frame& frame, device::Overlay& overlay) override;

 private:
  DeviceOptions options_;
  device::Mouse6dProcessor processor_;
};

}  // namespace vg::app
