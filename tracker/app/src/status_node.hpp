#pragma once
// The tracker's status as a node of the graph. StatusClock ticks once per status interval;
// StatusNode sees every sample batch the device nodes publish and, at each tick, makes one
// vg/status sample per device (rates, processing time, latency from the frame's capture
// stamp, tracking state, the camera link) and pushes it, like any sample, to the DDS writer
// and the recorder; unless quiet it prints the status line on stderr. When the graph ends
// (end of source, stop, failure) it reports once more, over the whole run, with why it ended.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "status_line.hpp"
#include "vg/dds/participant.hpp"
#include "vg/graph/grabber.hpp"
#include "vg/graph/processor.hpp"
#include "vg/publish/sample_batch.hpp"

namespace vg::app {

// The camera link state of one device, written by the grabber's thread: lost (unplugged) or
// stalled (open but silent) with the camera's message, and the recovery, which the next
// status report carries once.
struct LinkStatus {
  std::mutex m;
  std::string message;
  bool lost{false};
  std::string recovered;
};

// What the published samples of one device say: counts, latency (from each main sample's
// capture stamp to when the status node sees it; only for a source whose stamps are the clock)
// and the last tracking state.
struct SampleTallySnapshot {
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

class SampleTally {
 public:
  // `now`: when the batch is seen; nullopt: no latency (the stamps are not the clock).
  void add(const publish::SampleBatch& batch, std::optional<Nanos> now);
  // Resets the latency window (not the whole run's figures).
  SampleTallySnapshot snapshot();

 private:
  SampleTallySnapshot s_;
  double latency_sum_us_{0};
  std::uint64_t latency_n_{0};
  double latency_run_sum_us_{0};
};

// One tick per interval, the first one interval after the start.
class StatusClock final : public graph::Grabber<Nanos> {
 public:
  StatusClock(std::string name, double interval_s);

 protected:
  std::optional<Nanos> grab() override;
  void on_stop_requested() noexcept override;

 private:
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point next_{};
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_{false};
};

// The nodes a device's status is read from (they outlive the status node: the manager's).
struct StatusDevice {
  std::string device_id;
  const graph::ActiveNode* grabber{nullptr};
  const graph::ActiveNode* device_node{nullptr};
  std::shared_ptr<LinkStatus> link;
  // The source stamps frames with the clock as they come (io::OpenedSource::stamps_are_now):
  // capture -> status is a latency. A replay's stamps are the recording's, or its frame index
  // over a rate: its latency is not measured ("n/a").
  bool stamps_are_now{true};
  const BlobCapTally* blob_cap{nullptr};  // the device node's (nullptr: not counted)
  // The clock of the samples' capture stamps (DeviceOptions::clock): latency is measured on it,
  // and the status sample is stamped on it.
  StampClock clock{StampClock::Monotonic};
};

struct StatusOptions {
  bool quiet{false};     // no stderr line
  double duration_s{0};  // --duration (for the final report's message)
  // Its incompatible-QoS events since the previous report go on stderr and, by topic and
  // policy, into the report's message (nullptr: no DDS).
  const dds::Participant* participant{nullptr};
  // True when a node of the graph has failed (the final report then says "failed").
  std::function<bool()> graph_failed;
};

class StatusNode final : public graph::Processor {
 public:
  StatusNode(std::string name, std::vector<StatusDevice> devices, StatusOptions options,
             StatusClock& clock);

  graph::InputPort<Nanos> ticks{*this};
  graph::InputPort<publish::SampleBatch> samples{*this};  // every device's
  graph::OutputPort<publish::SampleBatch> reports{*this};

  // The run is being stopped by this signal (its final report says so). Any thread.
  void note_signal(int signo) noexcept {
    signal_.store(signo);
    stopping_.store(true);
  }
  // The run is being stopped (--duration): the final report says so, not "end of source",
  // though the devices end before this node is asked to stop. Any thread.
  void note_stop() noexcept { stopping_.store(true); }

 protected:
  bool process() override;
  void on_start() override;
  void on_finish() override;

 private:
  struct Device {
    StatusDevice nodes;
    SampleTally tally;
    std::uint64_t last_frames_in{0};
    Nanos start_ns{0};
    Nanos last_report_ns{0};
    ProcessingTotals last_processing;  // at the previous report
    std::uint64_t processed_in_window{0};
    BlobCapCounts last_blob_cap;  // at the previous report
  };
  void take_samples();
  // One status sample per device; `whole_run`: over the whole run (the final report).
  publish::SampleBatch report(const std::string& extra, bool whole_run);
  record::StatusSample status_of(Device& d, const std::string& extra, bool whole_run,
                                 SampleTallySnapshot& tally);
  std::string final_message() const;
  std::string dds_problems();

  std::vector<Device> devices_;
  std::map<std::string, std::size_t> index_;  // device id -> devices_
  StatusOptions options_;
  StatusClock& clock_;
  std::atomic<int> signal_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace vg::app
