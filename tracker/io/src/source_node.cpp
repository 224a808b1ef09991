#include "vg/io/source_node.hpp"

#include "vg/io/source_error.hpp"

namespace vg::io {

SourceNodes add_source(graph::NodeManager& m, OpenedSource src, std::string buffer_name,
                       std::size_t file_queue_capacity) {
  if (!src.grabber) throw SourceError("add_source: no grabber (source not opened)");
  FrameGrabber& g = m.adopt(std::move(src.grabber));
  graph::Buffer<Frame>* frames = nullptr;
  if (src.live)
    frames = &m.make<graph::QuickBuffer<Frame>>(std::move(buffer_name));
  else
    frames = &m.make<graph::QueueBuffer<Frame>>(
        std::move(buffer_name), graph::QueueOptions{.capacity = file_queue_capacity,
                                                    .full = graph::FullPolicy::BlockProducer});
  graph::connect(g.output, *frames);
  return {g, *frames, src.live};
}

}  // namespace vg::io
