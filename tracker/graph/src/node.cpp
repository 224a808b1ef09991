#include "vg/graph/node.hpp"

#include <utility>

namespace vg::graph {

const char* to_string(NodeKind kind) noexcept {
  switch (kind) {
    case NodeKind::Grabber:
      return "grabber";
    case NodeKind::Processor:
      return "processor";
    case NodeKind::Writer:
      return "writer";
    case NodeKind::Buffer:
      return "buffer";
    case NodeKind::Synchronizer:
      return "synchronizer";
  }
  return "?";
}

Node::Node(std::string name) : name_(std::move(name)) {}

NodeStats Node::stats() const {
  NodeStats s = timer_.snapshot();
  s.name = name_;
  return s;
}

}  // namespace vg::graph
