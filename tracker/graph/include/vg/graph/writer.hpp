#pragma once
// Writer (thesis A.3.2): the output node, one input; it writes outside the graph (DDS, a file,
// the screen). A subclass implements write(); flush() runs once after the last item (end of
// stream or stop), on the node's thread.
#include "vg/graph/active_node.hpp"
#include "vg/graph/ports.hpp"

namespace vg::graph {

template <class T>
class Writer : public ActiveNode {
 public:
  using ActiveNode::ActiveNode;
  NodeKind kind() const noexcept override { return NodeKind::Writer; }

  InputPort<T> input{*this};

 protected:
  virtual void write(const T& item) = 0;
  virtual void flush() {}

 private:
  bool step() final {
    Item<T> item = input.next();
    if (!item) return false;
    write(*item);
    return true;
  }
  void on_finish() final { flush(); }
};

}  // namespace vg::graph
