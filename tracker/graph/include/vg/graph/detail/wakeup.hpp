#pragma once
// A node's "something changed on one of my inputs" signal, for waiting on several inputs at
// once (Processor::wait_any). Buffers poke the wake-ups of their consumers on every push and
// close; the node waits on the epoch with std::atomic::wait, so no lock is shared between the
// buffers and the node and no lock order can invert.
#include <atomic>
#include <cstdint>

namespace vg::graph::detail {

struct Wakeup {
  std::atomic<std::uint64_t> epoch{0};
  void poke() noexcept {
    epoch.fetch_add(1, std::memory_order_acq_rel);
    epoch.notify_all();
  }
};

}  // namespace vg::graph::detail
