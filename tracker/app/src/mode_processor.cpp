#include "mode_processor.hpp"

namespace vg::app {

ModeProcessor::ModeProcessor(std::string name, std::unique_ptr<ModePipeline> pipeline)
    : graph::Processor(std::move(name)), pipeline_(std::move(pipeline)) {}

bool ModeProcessor::process() {
  graph::Item<Frame> frame = input.next();
  if (!frame) return false;
  device::Overlay overlay;
  publish::SampleBatch batch = pipeline_->process(*frame, overlay);
  if (view.connected()) view.push(TrackedFrame{*frame, overlay, batch});
  if (batch.empty()) return true;
  return samples.push(std::move(batch));
}

}  // namespace vg::app
