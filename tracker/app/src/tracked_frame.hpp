#pragma once
// What a device node hands to the preview: the frame, what was found in it, and the samples.
#include "vg/core/frame.hpp"
#include "vg/device/overlay.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

struct TrackedFrame {
  Frame frame;
  device::Overlay overlay;
  publish::SampleBatch samples;
};

}  // namespace vg::app
