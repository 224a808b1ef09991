#pragma once
// A Writer at the end of a device's sample stream, beside the DDS writer: it sees each batch
// when it is published and keeps what the status line reports (latency from the frame's
// capture stamp, tracking state, samples per topic). Thread-safe snapshot().
#include <cstdint>
#include <mutex>
#include <string>

#include "vg/graph/writer.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

struct TapSnapshot {
  std::uint64_t batches{0};
  std::uint64_t samples{0};
  std::uint64_t tracking{0};  // frames whose main sample was tracking
  std::uint64_t lost{0};
  double latency_mean_us{0};  // since the previous snapshot
  double latency_max_us{0};
  double latency_run_mean_us{0};  // over the whole run (the final summary)
  double latency_run_max_us{0};
  std::uint64_t latency_run_n{0};
  record::TrackingState state{record::TrackingState::Initialising};
  std::int64_t last_frame{-1};
};

class StatusTap final : public graph::Writer<publish::SampleBatch> {
 public:
  using graph::Writer<publish::SampleBatch>::Writer;
  // Resets the latency window (not the whole run's figures).
  TapSnapshot snapshot();

 protected:
  void write(const publish::SampleBatch& batch) override;

 private:
  std::mutex m_;
  TapSnapshot s_;
  double latency_sum_us_{0};
  std::uint64_t latency_n_{0};
  double latency_run_sum_us_{0};
};

}  // namespace vg::app
