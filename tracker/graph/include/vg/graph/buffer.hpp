#pragma once
// The passive buffer node interface (thesis A.4): one or more producers push items in, each
// connected consumer reads through its own Reader. Every call runs on the caller's thread.
//
// End of stream: each producer registered with add_producer() calls close_producer() when it
// is done; once all have, the buffer is closed and readers get nullptr after they have drained
// what is left for them. A buffer that never had a producer closes on the first close call.
#include <cstddef>
#include <memory>
#include <stop_token>

#include "vg/graph/detail/wakeup.hpp"
#include "vg/graph/item.hpp"
#include "vg/graph/node.hpp"

namespace vg::graph {

// One consumer's view of a buffer. It keeps the buffer's shared state alive, so a reader may
// outlive the buffer node that made it; destroying it disconnects the consumer.
template <class T>
class Reader {
 public:
  virtual ~Reader() = default;
  // Blocks until an item is available for this consumer. nullptr: end of stream (closed and
  // drained for this consumer) or stop requested on st.
  virtual Item<T> next(std::stop_token st = {}) = 0;
  // Never blocks: the next item for this consumer or nullptr if there is none yet.
  virtual Item<T> try_next() = 0;
  // Items this consumer never saw because they were dropped or overwritten before it read.
  virtual std::uint64_t skipped() const = 0;
  // Never blocks: whether next() would return at once with an item (another consumer of a
  // pop-mode queue may still take it first).
  virtual bool ready() const = 0;
  // Closed and nothing left for this consumer: next() returns nullptr from now on.
  virtual bool ended() const = 0;
  // w is poked on every push and close (until the reader is destroyed); nullptr unregisters.
  virtual void set_wakeup(detail::Wakeup* w) = 0;
};

template <class T>
class Buffer : public Node {
 public:
  using Node::Node;
  NodeKind kind() const noexcept override { return NodeKind::Buffer; }

  // Producer side.
  virtual void add_producer() = 0;
  // false when the item was not accepted: buffer closed, every consumer gone (orphaned), or
  // st stopped while waiting for room.
  virtual bool push(Item<T> item, std::stop_token st = {}) = 0;
  bool push(T value, std::stop_token st = {}) {
    return push(std::make_shared<const T>(std::move(value)), st);
  }
  virtual void close_producer() = 0;
  // Closes now, whatever the producers: readers drain, pushes are refused.
  virtual void close() = 0;
  virtual bool closed() const = 0;

  // Consumer side.
  virtual std::unique_ptr<Reader<T>> connect_reader() = 0;
  virtual std::size_t size() const = 0;
};

}  // namespace vg::graph
