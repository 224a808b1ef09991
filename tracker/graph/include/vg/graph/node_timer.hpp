#pragma once
// Per-node counters and processing-time statistics, written by the node's own thread and
// readable from any thread.
#include <atomic>
#include <cstdint>
#include <mutex>

#include "vg/core/clock.hpp"
#include "vg/graph/node_stats.hpp"

namespace vg::graph {

class NodeTimer {
 public:
  // One iteration took busy_ns of processing and ended at end_ns (monotonic).
  void record_iteration(Nanos busy_ns, Nanos end_ns);
  void add_in(std::uint64_t n = 1) noexcept { in_.fetch_add(n, std::memory_order_relaxed); }
  void add_out(std::uint64_t n = 1) noexcept { out_.fetch_add(n, std::memory_order_relaxed); }
  void add_dropped(std::uint64_t n = 1) noexcept {
    dropped_.fetch_add(n, std::memory_order_relaxed);
  }
  // Everything but name and queued.
  NodeStats snapshot() const;

 private:
  std::atomic<std::uint64_t> in_{0};
  std::atomic<std::uint64_t> out_{0};
  std::atomic<std::uint64_t> dropped_{0};
  mutable std::mutex m_;
  std::uint64_t iterations_{0};
  Nanos last_{0};
  Nanos min_{0};
  Nanos max_{0};
  double sum_{0.0};
  Nanos first_end_{0};
  Nanos last_end_{0};
  double ema_interval_ns_{0.0};
};

}  // namespace vg::graph
