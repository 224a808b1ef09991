#pragma once
// Processor (thesis A.3.3): 1..N inputs, any number of outputs. A subclass declares its ports as
// members (InputPort<A> a{*this}; OutputPort<B> b{*this}; ...) and implements process(): one
// iteration that reads its inputs and pushes results; return false at end of stream (an input's
// next() returned nullptr) to end the node. MapProcessor covers the one-in, one-out case.
// To serve several inputs as items come (rather than in lock step with next() on each),
// wait_any(a, b, ...) blocks until one of them has an item, then try_next() each.
#include <optional>
#include <stop_token>

#include "vg/graph/active_node.hpp"
#include "vg/graph/ports.hpp"

namespace vg::graph {

class Processor : public ActiveNode {
 public:
  using ActiveNode::ActiveNode;
  NodeKind kind() const noexcept override { return NodeKind::Processor; }

 protected:
  virtual bool process() = 0;

  // Blocks until at least one of the inputs has an item (true), or every one of them has ended
  // or a stop was requested (false). After true, try_next() on each input: one may still be
  // empty (a competing consumer of a pop-mode queue took the item). The time spent here counts
  // as waiting, not processing.
  template <class... Ports>
  bool wait_any(Ports&... inputs) {
    static_assert(sizeof...(Ports) > 0, "wait_any needs at least one input");
    (inputs.watch(), ...);
    const Nanos t0 = monotonic_now_ns();
    std::stop_callback wake_on_stop(stop_token(), [this] { wakeup_.poke(); });
    bool any = false;
    for (;;) {
      const std::uint64_t epoch = wakeup_.epoch.load(std::memory_order_acquire);
      if (stop_requested()) break;
      if ((inputs.ready() || ...)) {
        any = true;
        break;
      }
      if ((inputs.ended() && ...)) break;
      wakeup_.epoch.wait(epoch, std::memory_order_acquire);
    }
    add_wait_ns(monotonic_now_ns() - t0);
    return any;
  }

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
