#pragma once
// A snapshot of one node's counters and timing (thesis 4.x: "timer embedded in the nodes").
#include <cstddef>
#include <cstdint>
#include <string>

#include "vg/core/clock.hpp"

namespace vg::graph {

struct NodeStats {
  std::string name;
  std::uint64_t iterations{0};  // completed grab()/process()/write() calls
  std::uint64_t items_in{0};    // items taken from input ports (buffers: items pushed in)
  std::uint64_t items_out{0};   // items pushed to output ports (buffers: items handed out)
  std::uint64_t dropped{0};     // items discarded (overwritten, queue full, filtered out)
  std::size_t queued{0};        // buffers only: items currently held
  // Processing time of one iteration, excluding time spent waiting on ports (ns).
  Nanos proc_last_ns{0};
  Nanos proc_min_ns{0};
  Nanos proc_max_ns{0};
  double proc_mean_ns{0.0};
  double rate_hz{0.0};         // iterations per second since the first iteration
  double recent_rate_hz{0.0};  // exponential moving average of the iteration rate
};

}  // namespace vg::graph
