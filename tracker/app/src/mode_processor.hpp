#pragma once
// The Processor node of one device: runs its mode pipeline on every frame and pushes the
// samples (to the DDS writer, the recorder and the status tap) and, when a preview is
// connected, the annotated frame.
#include <memory>

#include "mode_pipeline.hpp"
#include "tracked_frame.hpp"
#include "vg/graph/processor.hpp"

namespace vg::app {

class ModeProcessor final : public graph::Processor {
 public:
  ModeProcessor(std::string name, std::unique_ptr<ModePipeline> pipeline);

  graph::InputPort<Frame> input{*this};
  graph::OutputPort<publish::SampleBatch> samples{*this};
  graph::OutputPort<TrackedFrame> view{*this};

 protected:
  bool process() override;

 private:
  std::unique_ptr<ModePipeline> pipeline_;
};

}  // namespace vg::app
