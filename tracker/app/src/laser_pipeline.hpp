#pragma once
// Laser pointer (thesis chapter 6): device::LaserProcessor's result as the screen sample (once,
// when the screen calibration completes) and a cursor sample per frame after it.
#include "mode_pipeline.hpp"
#include "vg/device/laser_processor.hpp"

namespace vg::app {

class LaserPipeline final : public ModePipeline {
 public:
  explicit LaserPipeline(const DeviceOptions& device);
  publish::SampleBatch process(const Frame& frame, device::Overlay& overlay) override;

  bool calibrated() const noexcept { return processor_.calibrated(); }

 private:
  DeviceOptions options_;
  device::LaserProcessor processor_;
};

}  // namespace vg::app
