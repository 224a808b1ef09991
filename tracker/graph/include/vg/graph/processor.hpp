#pragma once
// Processor (thesis A.3.3): 1..N inputs, any number of outputs. A subclass declares its ports as
// members (InputPort<A> a{*this}; OutputPort<B> b{*this}; ...) and implements process(): one
// iteration that reads its inputs and pushes results; return false at end of stream (an input's
// next() returned nullptr) to end the node. MapProcessor covers the one-in, one-out case.
#include <optional>

#include "vg/graph/active_node.hpp"
#include "vg/graph/ports.hpp"

namespace vg::graph {

class Processor : public ActiveNode {
 public:
  using ActiveNode::ActiveNode;
  NodeKind kind() const noexcept override { return NodeKind::Processor; }

 protected:
  virtual bool process() = 0;

 private:
  bool step() final { return process(); }
};

// One input, one output: transform() maps each input item to an output item, or to
// std::nullopt to emit nothing for it (counted as dropped).
template <class In, class Out>
class MapProcessor : public Processor {
 public:
  using Processor::Processor;

  InputPort<In> input{*this};
  OutputPort<Out> output{*this};

 protected:
  virtual std::optional<Out> transform(const In& in) = 0;

 private:
  bool process() final {
    Item<In> in = input.next();
    if (!in) return false;
    std::optional<Out> out = transform(*in);
    if (!out) {
      timer().add_dropped();
      return true;
    }
    return output.push(std::move(*out));
  }
};

}  // namespace vg::graph
