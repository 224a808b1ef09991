#pragma once
// What every buffer keeps under its one mutex besides its items: the producers still to close,
// whether it has been closed or has had consumers, the counters of its NodeStats, and the
// wake-ups of the consumers that wait on several inputs. The buffer's Shared state derives
// from it; every member function is called with m held.
#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include "vg/graph/detail/wakeup.hpp"
#include "vg/graph/node_stats.hpp"

namespace vg::graph::detail {

struct BufferState {
  mutable std::mutex m;
  std::condition_variable readable;
  int producers{0};
  bool had_readers{false};
  bool closed{false};
  std::uint64_t pushed{0};
  std::uint64_t taken{0};
  std::uint64_t dropped{0};
  std::vector<Wakeup*> wakeups;

  void poke_wakeups() {
    for (Wakeup* w : wakeups) w->poke();
  }
  // One producer is done; the buffer closes with the last (or at once if it never had one).
  void producer_done() {
    if (producers > 0) --producers;
    if (producers == 0) closed = true;
    poke_wakeups();
  }
  void close_now() {
    closed = true;
    poke_wakeups();
  }
  // A consumer's wake-up `current` becomes `next` (either may be nullptr).
  void replace_wakeup(Wakeup*& current, Wakeup* next) {
    if (current) std::erase(wakeups, current);
    current = next;
    if (next) wakeups.push_back(next);
  }
  void fill(NodeStats& st, std::size_t queued) const {
    st.items_in = pushed;
    st.items_out = taken;
    st.dropped = dropped;
    st.queued = queued;
  }
};

}  // namespace vg::graph::detail
