#pragma once
// What a mode processor hands to the preview: the frame, what was found in it, and the samples.
#include "overlay.hpp"
#include "vg/core/frame.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

struct TrackedFrame {
  Frame frame;
  Overlay overlay;
  publish::SampleBatch samples;
};

}  // namespace vg::app
