#pragma once
// 4-DOF mouse (thesis chapter 4): device::Mouse4dProcessor's result as a pose4 sample.
#include <string>

#include "mode_pipeline.hpp"
#include "vg/device/mouse4d_processor.hpp"
#include "vg/pose4/device.hpp"

namespace vg::app {

// A 4-DOF device file (YAML): baseline_mm (100), marked (none | A | B), cue (peak | area),
// led_diameter_mm (0 = unknown). Throws InputError naming the file and key.
pose4::Device4 load_device4(const std::string& path);

class Mouse4dPipeline final : public ModePipeline {
 public:
  // Reads the camera and device files now: throws InputError naming them.
  explicit Mouse4dPipeline(const DeviceOptions& device);
  publish::SampleBatch process(const Frame& frame, device::Overlay& overlay) override;

 private:
  DeviceOptions options_;
  device::Mouse4dProcessor processor_;
};

}  // namespace vg::app
