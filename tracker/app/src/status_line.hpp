#pragma once
// The once-a-second status of one device: one line on stderr and a sample on vg/status.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "vg/graph/node_manager.hpp"
#include "vg/record/samples.hpp"

namespace vg::app {

// "[mouse6d] frames in 60 (60.0/s) processed 60 | algorithm 9100 Hz, 0.11 ms/frame | latency
// 1.40 ms (max 2.00) | tracking (tracked 58, lost 2)", then " | message" if there is one.
// With processed_in_window == 0 (no frame since the previous line) the algorithm rate, the
// processing time and the latency read "n/a": there is nothing to measure, not zero. Without
// `latency_measured` (a replay: the stamps are not the clock) the latency reads "n/a (replayed
// stamps)".
std::string format_status_line(const record::StatusSample& s, double latency_max_us,
                               std::uint64_t tracking, std::uint64_t lost,
                               std::uint64_t processed_in_window, bool latency_measured = true);

// A processor's lifetime statistics at one report: iterations and their total time.
struct ProcessingTotals {
  std::uint64_t iterations{0};
  double total_ns{0};
};

// The mean processing time of the iterations between two reports; nullopt when there were
// none. (The lifetime mean keeps the first, cold frames in every later figure.)
std::optional<double> window_mean_ns(const ProcessingTotals& before, const ProcessingTotals& now);

// The message of the final status line after a stop: why the run ended ("end of source",
// "stopped after --duration", "stopped by signal 2", "failed") and that the line's figures are
// the whole run's (the final line reports the whole run, not its last partial interval).
std::string final_status_message(const graph::GraphResult& result, double duration_s);

// Whole-frame searches that found more blobs than the detector's cap (max_targets, which
// keeps the largest; docs/detect.md "Caps and bounds"): lifetime counts.
struct BlobCapCounts {
  std::uint64_t frames{0};   // frames over the cap
  std::uint64_t dropped{0};  // blobs the cap left out over them
  std::uint64_t most{0};     // the most blobs one frame had
};

// Counted by a device node's thread, read by the status node's.
class BlobCapTally {
 public:
  void add(std::size_t found, std::size_t dropped) noexcept {
    if (dropped == 0) return;
    frames_.fetch_add(1, std::memory_order_relaxed);
    dropped_.fetch_add(dropped, std::memory_order_relaxed);
    std::uint64_t most = most_.load(std::memory_order_relaxed);
    while (found > most && !most_.compare_exchange_weak(most, found, std::memory_order_relaxed)) {
    }
  }
  BlobCapCounts counts() const noexcept {
    return {frames_.load(std::memory_order_relaxed), dropped_.load(std::memory_order_relaxed),
            most_.load(std::memory_order_relaxed)};
  }

 private:
  std::atomic<std::uint64_t> frames_{0}, dropped_{0}, most_{0};
};

// The status message's note on the frames over the cap since `before` (all of the run with
// before = {}), "" when there were none: "blob cap: 3 frames had more blobs than it (up to 125
// in a frame of the run), 183 left out; the largest kept".
std::string blob_cap_note(const BlobCapCounts& before, const BlobCapCounts& now);

}  // namespace vg::app
