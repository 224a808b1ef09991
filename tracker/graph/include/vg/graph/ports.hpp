#pragma once
// Typed connection points of active nodes. A node declares them as members, e.g.
//   InputPort<Frame> frames{*this};  OutputPort<Pose> poses{*this};
// and the graph is wired with connect(out, buffer) and connect(buffer, in). An input port reads
// from exactly one buffer; an output port writes to any number of buffers (fan-out: the same
// item is shared, not copied). Ports count items in/out and the time the node spends waiting
// on them, which is excluded from its processing time.
#include <memory>
#include <stdexcept>
#include <vector>

#include "vg/graph/active_node.hpp"
#include "vg/graph/buffer.hpp"

namespace vg::graph {

class PortBase {
 public:
  virtual ~PortBase() = default;
  virtual bool is_input() const noexcept = 0;
  virtual bool connected() const noexcept = 0;
  virtual std::vector<const Node*> buffers() const = 0;
  // At node exit: an output closes its buffers (end of stream), an input disconnects.
  virtual void release() noexcept = 0;
};

template <class T>
class InputPort final : public PortBase {
 public:
  explicit InputPort(ActiveNode& owner) : owner_(owner) { owner_.register_port(this); }

  void connect(Buffer<T>& buffer) {
    if (reader_) throw std::logic_error(owner_.name() + ": input port already connected");
    reader_ = buffer.connect_reader();
    buffer_ = &buffer;
  }
  bool connected() const noexcept override { return reader_ != nullptr; }

  // Blocks on the owner's stop token. nullptr: end of stream, stop, or not connected.
  Item<T> next() {
    if (!reader_) return nullptr;
    const Nanos t0 = monotonic_now_ns();
    Item<T> item = reader_->next(owner_.stop_token());
    owner_.add_wait_ns(monotonic_now_ns() - t0);
    if (item) owner_.port_timer().add_in();
    return item;
  }
  Item<T> try_next() {
    if (!reader_) return nullptr;
    Item<T> item = reader_->try_next();
    if (item) owner_.port_timer().add_in();
    return item;
  }
  std::uint64_t skipped() const { return reader_ ? reader_->skipped() : 0; }
  // Never block: an item is waiting / the input has ended (see Processor::wait_any).
  bool ready() const { return reader_ && reader_->ready(); }
  bool ended() const { return !reader_ || reader_->ended(); }
  // Registers the owner's wake-up with the buffer (once), for Processor::wait_any.
  void watch() {
    if (reader_ && !watched_) reader_->set_wakeup(&owner_.wakeup_);
    watched_ = true;
  }

  bool is_input() const noexcept override { return true; }
  std::vector<const Node*> buffers() const override {
    return buffer_ ? std::vector<const Node*>{buffer_} : std::vector<const Node*>{};
  }
  void release() noexcept override { reader_.reset(); }

 private:
  ActiveNode& owner_;
  std::unique_ptr<Reader<T>> reader_;
  const Node* buffer_{nullptr};
  bool watched_{false};
};

template <class T>
class OutputPort final : public PortBase {
 public:
  explicit OutputPort(ActiveNode& owner) : owner_(owner) { owner_.register_port(this); }

  void connect(Buffer<T>& buffer) {
    buffer.add_producer();
    sinks_.push_back(&buffer);
  }
  bool connected() const noexcept override { return !sinks_.empty(); }

  // To every connected buffer. false if every buffer refused it (closed, orphaned, or stop
  // while full): nobody takes this node's output any more and it should end its loop.
  bool push(Item<T> item) {
    const Nanos t0 = monotonic_now_ns();
    bool ok = sinks_.empty();
    for (Buffer<T>* sink : sinks_) ok = sink->push(item, owner_.stop_token()) || ok;
    owner_.add_wait_ns(monotonic_now_ns() - t0);
    owner_.port_timer().add_out();
    return ok;
  }
  bool push(T value) { return push(std::make_shared<const T>(std::move(value))); }

  bool is_input() const noexcept override { return false; }
  std::vector<const Node*> buffers() const override {
    return std::vector<const Node*>(sinks_.begin(), sinks_.end());
  }
  void release() noexcept override {
    for (Buffer<T>* sink : sinks_) sink->close_producer();
    sinks_.clear();
  }

 private:
  ActiveNode& owner_;
  std::vector<Buffer<T>*> sinks_;
};

template <class T>
void connect(OutputPort<T>& out, Buffer<T>& buffer) {
  out.connect(buffer);
}
template <class T>
void connect(Buffer<T>& buffer, InputPort<T>& in) {
  in.connect(buffer);
}

}  // namespace vg::graph
