#pragma once
// Grabber (thesis A.3.1): the input node, one output. A subclass implements grab(); it runs on
// the node's thread, returns the next item, or std::nullopt at end of stream (a file source
// ends; the graph downstream then drains and finishes). A live device whose grab() blocks
// should override on_stop_requested() to unblock it, or poll stop_requested().
#include <optional>

#include "vg/graph/active_node.hpp"
#include "vg/graph/ports.hpp"

namespace vg::graph {

template <class T>
class Grabber : public ActiveNode {
 public:
  using ActiveNode::ActiveNode;
  NodeKind kind() const noexcept override { return NodeKind::Grabber; }

  OutputPort<T> output{*this};

 protected:
  virtual std::optional<T> grab() = 0;

 private:
  bool step() final {
    std::optional<T> value = grab();
    if (!value) return false;
    return output.push(std::move(*value));
  }
};

}  // namespace vg::graph
