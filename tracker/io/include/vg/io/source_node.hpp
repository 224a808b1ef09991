#pragma once
// Puts an opened source into a graph with the buffer its kind calls for (docs/design.md 6):
//   file-like (video file, image sequence, unpaced synthetic): a QueueBuffer that blocks the
//     grabber when full, so no frame is dropped, and the graph ends at the end of the file;
//   live (camera, paced synthetic): a QuickBuffer, so the processor always gets the newest
//     frame and the camera is never held up.
#include "vg/graph/node_manager.hpp"
#include "vg/graph/queue_buffer.hpp"
#include "vg/graph/quick_buffer.hpp"
#include "vg/io/source_registry.hpp"

namespace vg::io {

struct SourceNodes {
  FrameGrabber& grabber;
  graph::Buffer<Frame>& frames;  // connect the first processor's input here
  bool live;
};

// Adopts src.grabber into m and connects it to a new buffer named buffer_name.
SourceNodes add_source(graph::NodeManager& m, OpenedSource src, std::string buffer_name = "frames",
                       std::size_t file_queue_capacity = 8);

}  // namespace vg::io
