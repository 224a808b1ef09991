#include "status_line.hpp"

#include <cstdio>

namespace vg::app {
std::string format_status_line(const record::StatusSample& s, double latency_max_us,
                               std::uint64_t tracking, std::uint64_t lost,
                               std::uint64_t processed_in_window, bool latency_measured) {
  char timing[160];
  if (processed_in_window == 0)
    std::snprintf(timing, sizeof timing, "algorithm n/a | latency n/a");
  else if (!latency_measured)
    std::snprintf(timing, sizeof timing,
                  "algorithm %.0f Hz, %.2f ms/frame | latency n/a (replayed stamps)",
                  s.algorithm_rate_hz, s.processing_us / 1000.0);
  else
    std::snprintf(timing, sizeof timing,
                  "algorithm %.0f Hz, %.2f ms/frame | latency %.2f ms (max %.2f)",
                  s.algorithm_rate_hz, s.processing_us / 1000.0, s.latency_us / 1000.0,
                  latency_max_us / 1000.0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "[%s] frames in %llu (%.1f/s) processed %llu | %s | %s (tracked %llu, lost "
                "%llu)%s%s",
                s.header.device.c_str(), static_cast<unsigned long long>(s.frames_in),
                s.capture_rate_hz, static_cast<unsigned long long>(s.frames_processed), timing,
                to_string(s.state), static_cast<unsigned long long>(tracking),
                static_cast<unsigned long long>(lost), s.message.empty() ? "" : " | ",
                s.message.c_str());
  return buf;
}

std::optional<double> window_mean_ns(const ProcessingTotals& before, const ProcessingTotals& now) {
  if (now.iterations <= before.iterations) return std::nullopt;
  return (now.total_ns - before.total_ns) / static_cast<double>(now.iterations - before.iterations);
}

std::string final_status_message(const graph::GraphResult& r, double duration_s) {
  std::string why;
  if (r.outcome == graph::GraphOutcome::Failed)
    why = "failed";
  else if (r.signal)
    why = "stopped by signal " + std::to_string(r.signal);
  else if (r.outcome == graph::GraphOutcome::Stopped && duration_s > 0)
    why = "stopped after --duration";
  else if (r.outcome == graph::GraphOutcome::Finished)
    why = "end of source";
  else
    why = "stopped";
  return why + "; figures over the whole run";
}

std::string blob_cap_note(const BlobCapCounts& before, const BlobCapCounts& now) {
  const std::uint64_t frames = now.frames - before.frames;
  if (frames == 0) return {};
  char buf[160];
  std::snprintf(
      buf, sizeof buf,
      "blob cap: %llu frame%s had more blobs than it (up to %llu in a frame of the run), %llu "
      "left out; the largest kept",
      static_cast<unsigned long long>(frames), frames == 1 ? "" : "s",
      static_cast<unsigned long long>(now.most),
      static_cast<unsigned long long>(now.dropped - before.dropped));
  return buf;
}

}  // namespace vg::app
