#include "tracker_app.hpp"

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "exit_codes.hpp"
#include "mode_pipeline.hpp"
#include "mode_processor.hpp"
#include "preview.hpp"
#include "sources.hpp"
#include "status_line.hpp"
#include "status_tap.hpp"
#include "vg/dds/error.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/device/device_error.hpp"
#include "vg/graph/graph.hpp"
#include "vg/io/source_error.hpp"
#include "vg/publish/dds_writer_node.hpp"
#include "vg/publish/jsonl_recorder_node.hpp"
#include "video_recorder.hpp"

namespace vg::app {
namespace {

using publish::SampleBatch;

// The camera link state of one device, written by the grabber's thread: lost (unplugged) or
// stalled (open but silent) with the camera's message, and the recovery, which the next
// status report carries once.
struct LinkStatus {
  std::mutex m;
  std::string message;
  bool lost{false};
  std::string recovered;
};

struct DeviceRun {
  DeviceOptions options;
  io::OpenedSource source;
  std::unique_ptr<ModePipeline> pipeline;
  std::shared_ptr<LinkStatus> link{std::make_shared<LinkStatus>()};
  graph::Grabber<Frame>* grabber{nullptr};
  ModeProcessor* processor{nullptr};
  StatusTap* tap{nullptr};
  std::uint64_t last_frames_in{0};
  Nanos start_ns{0};  // when the status reporter started
  Nanos last_report_ns{0};
  ProcessingTotals last_processing;  // at the previous report
  std::uint64_t processed_in_window{0};
};

class Failure : public std::runtime_error {
 public:
  Failure(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

void open_inputs(const TrackerOptions& o, std::vector<DeviceRun>& runs,
                 const std::shared_ptr<capture::DeviceIo>& device_io) {
  for (const auto& d : o.devices) {
    DeviceRun run;
    run.options = d;
    auto link = run.link;
    const bool synthetic_default = d.source.empty();
    const std::string src = synthetic_default ? default_source(d.mode) : d.source;
    try {
      const io::SourceRegistry registry = make_source_registry(
          d,
          [link](const capture::LinkEvent& e) {
            // One line per event: a stall is one event however many restarts it takes.
            std::lock_guard l(link->m);
            const bool streaming = e.state == capture::LinkState::Streaming;
            if (streaming && link->lost) link->recovered = e.message;
            link->lost = !streaming;
            link->message = streaming ? "camera streaming" : e.message;
            std::cerr << "vg-tracker: " << e.message
                      << (e.retry_in.count()
                              ? ", retrying in " + std::to_string(e.retry_in.count()) + " ms"
                              : "")
                      << '\n';
          },
          device_io);
      run.source = registry.open(src);
    } catch (const std::exception& e) {
      throw Failure(kExitInput, std::string("source: ") + e.what());
    }
    try {
      run.pipeline = make_pipeline(d);
    } catch (const std::exception& e) {
      throw Failure(kExitInput, e.what());
    }
    if (synthetic_default)
      std::cerr << "vg-tracker: no --source given: running on the built-in synthetic camera\n";
    std::cerr << "vg-tracker: " << d.device_id << ": " << to_string(d.mode) << " on "
              << run.source.description << '\n';
    runs.push_back(std::move(run));
  }
}

// The figures since the previous report, or with `whole_run` over the whole run (the final
// summary after a stop: the last partial interval alone says little).
record::StatusSample status_of(DeviceRun& run, const std::string& extra, TapSnapshot& tap,
                               bool whole_run) {
  record::StatusSample s;
  s.header.device = run.options.device_id;
  s.header.capture_ns = monotonic_now_ns();
  tap = run.tap->snapshot();
  const graph::NodeStats g = run.grabber->stats();
  const graph::NodeStats p = run.processor->stats();
  s.frames_in = g.items_out;
  s.frames_processed = p.iterations;
  s.header.frame = static_cast<std::int64_t>(p.iterations);
  const Nanos now = s.header.capture_ns;
  if (whole_run) {
    run.last_frames_in = 0;
    run.last_report_ns = run.start_ns;
    run.last_processing = {};
  }
  const double elapsed_s = static_cast<double>(now - run.last_report_ns) * 1e-9;
  s.capture_rate_hz =
      elapsed_s > 0 ? static_cast<double>(s.frames_in - run.last_frames_in) / elapsed_s : 0;
  run.last_frames_in = s.frames_in;
  run.last_report_ns = now;
  // Over the frames since the previous report (the lifetime mean would keep the cold first
  // frames, e.g. the laser's calibration, in every later figure); 0 when there were none.
  const ProcessingTotals totals{p.iterations, p.proc_mean_ns * static_cast<double>(p.iterations)};
  const std::optional<double> mean_ns = window_mean_ns(run.last_processing, totals);
  run.processed_in_window = p.iterations - run.last_processing.iterations;
  run.last_processing = totals;
  s.processing_us = mean_ns ? *mean_ns / 1000.0 : 0;
  s.algorithm_rate_hz = mean_ns && *mean_ns > 0 ? 1e9 / *mean_ns : 0;
  s.latency_us = whole_run ? tap.latency_run_mean_us : tap.latency_mean_us;
  if (whole_run) tap.latency_max_us = tap.latency_run_max_us;
  s.state = tap.batches == 0 ? record::TrackingState::Initialising : tap.state;
  {
    // A lost or stalled camera: the device is lost (no pose is published while no frame
    // comes), whatever its last pose said.
    std::lock_guard l(run.link->m);
    s.message = run.link->lost ? run.link->message : extra;
    if (run.link->lost) s.state = record::TrackingState::Lost;
    if (!run.link->lost && !run.link->recovered.empty()) {
      s.message = run.link->recovered + (extra.empty() ? "" : "; " + extra);
      run.link->recovered.clear();
    }
  }
  return s;
}

// Reports every device once per interval until stopped: stderr line, vg/status sample and
// a "status" line in the record (docs/design.md 6: one record line per published sample).
class StatusReporter {
 public:
  StatusReporter(std::vector<DeviceRun>& runs, const TrackerOptions& o,
                 const dds::Participant* participant, publish::JsonlBatchRecorderNode* recorder)
      : runs_(runs), options_(o), participant_(participant), recorder_(recorder) {
    if (participant) publisher_.emplace(*participant);
  }
  void start() {
    for (auto& run : runs_) run.start_ns = run.last_report_ns = monotonic_now_ns();
    thread_ = std::jthread([this](std::stop_token st) { loop(st); });
  }
  void stop() {
    if (thread_.joinable()) {
      thread_.request_stop();
      cv_.notify_all();
      thread_.join();
    }
  }
  void report(const std::string& extra, bool whole_run = false) {
    const std::string dds = dds_problems();
    const std::string message = dds.empty() ? extra : extra.empty() ? dds : extra + "; " + dds;
    for (auto& run : runs_) {
      TapSnapshot tap;
      record::StatusSample s = status_of(run, message, tap, whole_run);
      if (!options_.quiet)
        std::cerr << format_status_line(s, tap.latency_max_us, tap.tracking, tap.lost,
                                        run.processed_in_window)
                  << '\n';
      if (publisher_) {
        try {
          publisher_->publish(s);
        } catch (const std::exception& e) {
          std::cerr << "vg-tracker: status not published: " << e.what() << '\n';
        }
      }
      if (recorder_) {
        try {
          recorder_->append(s);  // thread-safe; also after the graph has stopped
        } catch (const std::exception& e) {
          std::cerr << "vg-tracker: status not recorded: " << e.what() << '\n';
        }
      }
    }
  }

 private:
  void loop(std::stop_token st) {
    const auto interval = std::chrono::duration<double>(options_.status_interval_s);
    auto next = std::chrono::steady_clock::now() + interval;
    std::mutex m;
    std::unique_lock l(m);
    while (!st.stop_requested()) {
      cv_.wait_until(l, st, std::chrono::time_point_cast<std::chrono::steady_clock::duration>(next),
                     [] { return false; });
      if (st.stop_requested()) break;
      report("");
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(interval);
    }
  }

  // Incompatible QoS found since the last report: each on stderr, their names for the message.
  std::string dds_problems() {
    std::string note;
    if (!participant_) return note;
    for (const auto& m : participant_->take_qos_mismatches()) {
      std::cerr << "vg-tracker: DDS: " << dds::describe(m) << '\n';
      const std::string what = m.topic + " " + m.policy;
      if (note.find(what) != std::string::npos) continue;
      if (note.size() + what.size() > 160) {  // the status message holds 256 characters
        if (!note.ends_with("...")) note += ", ...";
        continue;
      }
      note += (note.empty() ? "incompatible QoS: " : ", ") + what;
    }
    return note;
  }

  std::vector<DeviceRun>& runs_;
  const TrackerOptions& options_;
  const dds::Participant* participant_;
  std::optional<dds::SamplePublisher> publisher_;
  publish::JsonlBatchRecorderNode* recorder_;
  std::condition_variable_any cv_;
  std::jthread thread_;
};

int exit_code_for(const graph::GraphResult& r) {
  try {
    r.rethrow_if_failed();
  } catch (const InputError&) {
    return kExitInput;
  } catch (const device::DeviceError&) {
    return kExitInput;
  } catch (const io::SourceError&) {
    return kExitInput;
  } catch (const std::system_error&) {
    return kExitOutput;
  } catch (...) {
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

int run_tracker(const TrackerOptions& o, std::shared_ptr<capture::DeviceIo> device_io) {
  std::vector<DeviceRun> runs;
  std::optional<dds::Participant> participant;
  graph::NodeManager manager;
  publish::JsonlBatchRecorderNode* recorder = nullptr;  // owned by the manager
  try {
    // 1. Inputs: nothing is created on disk or on the network before they all open.
    open_inputs(o, runs, device_io);
    // 2. DDS.
    if (o.dds) {
      try {
        const int domain = o.domain >= 0 ? o.domain : static_cast<int>(dds::domain_from_env(0));
        participant.emplace(static_cast<dds_domainid_t>(domain));
        std::cerr << "vg-tracker: publishing on DDS domain " << domain << '\n';
      } catch (const std::exception& e) {
        throw Failure(kExitDds, std::string("DDS: ") + e.what());
      }
    }
    // 3. Outputs and the graph.
    graph::QueueBuffer<SampleBatch>* record_queue = nullptr;
    if (!o.record.empty()) {
      try {
        recorder = &manager.make<publish::JsonlBatchRecorderNode>("record", o.record);
        record_queue = &manager.make<graph::QueueBuffer<SampleBatch>>(
            "record-queue", graph::QueueOptions{graph::QueueMode::PopEachRequest, 256,
                                                graph::FullPolicy::BlockProducer});
        graph::connect(*record_queue, recorder->input);
      } catch (const std::exception& e) {
        throw Failure(kExitOutput, std::string("--record: ") + e.what());
      }
    }
    for (auto& run : runs) {
      const std::string id = run.options.device_id;
      run.grabber = run.source.grabber.get();
      auto& grabber = manager.adopt(std::move(run.source.grabber));
      graph::Buffer<Frame>* frames = nullptr;
      if (run.source.live)
        frames = &manager.make<graph::QuickBuffer<Frame>>(id + "-frames");
      else
        frames = &manager.make<graph::QueueBuffer<Frame>>(
            id + "-frames", graph::QueueOptions{graph::QueueMode::PopEachRequest, 4,
                                                graph::FullPolicy::BlockProducer});
      graph::connect(grabber.output, *frames);
      auto& processor = manager.make<ModeProcessor>(id + "-process", std::move(run.pipeline));
      run.processor = &processor;
      graph::connect(*frames, processor.input);

      const graph::QueueOptions samples_q{graph::QueueMode::PopEachRequest, 64,
                                          graph::FullPolicy::BlockProducer};
      if (participant) {
        auto& q = manager.make<graph::QueueBuffer<SampleBatch>>(id + "-dds-queue", samples_q);
        auto& writer = manager.make<publish::DdsBatchWriterNode>(
            id + "-dds", *participant,
            std::initializer_list<dds::TopicKind>{dds::TopicKind::Pose6, dds::TopicKind::Pose4,
                                                  dds::TopicKind::Trigger, dds::TopicKind::Cursor,
                                                  dds::TopicKind::Screen});
        graph::connect(processor.samples, q);
        graph::connect(q, writer.input);
      }
      if (record_queue) graph::connect(processor.samples, *record_queue);
      auto& tap_q = manager.make<graph::QueueBuffer<SampleBatch>>(id + "-tap-queue", samples_q);
      run.tap = &manager.make<StatusTap>(id + "-status");
      graph::connect(processor.samples, tap_q);
      graph::connect(tap_q, run.tap->input);

      if (!run.options.record_video.empty()) {
        try {
          auto& rec = manager.make<VideoRecorder>(id + "-video", run.options.record_video);
          auto& q = manager.make<graph::QueueBuffer<Frame>>(
              id + "-video-queue",
              graph::QueueOptions{graph::QueueMode::PopEachRequest, 64,
                                  run.source.live ? graph::FullPolicy::DropOldest
                                                  : graph::FullPolicy::BlockProducer});
          graph::connect(grabber.output, q);
          graph::connect(q, rec.input);
        } catch (const std::exception& e) {
          throw Failure(kExitOutput, e.what());
        }
      }
      if (o.preview || !o.preview_dump.empty()) {
        std::string dump = o.preview_dump;
        if (!dump.empty() && runs.size() > 1) {
          const auto dot = dump.rfind('.');
          dump =
              dump.substr(0, dot) + "-" + id + (dot == std::string::npos ? "" : dump.substr(dot));
        }
        try {
          auto& preview = manager.make<PreviewNode>(id, o.preview, dump);
          auto& q = manager.make<graph::QuickBuffer<TrackedFrame>>(id + "-view");
          graph::connect(processor.view, q);
          graph::connect(q, preview.input);
        } catch (const std::exception& e) {
          throw Failure(kExitUsage, e.what());
        }
      }
    }
  } catch (const Failure& f) {
    std::cerr << "vg-tracker: " << f.what() << '\n';
    return f.code();
  }

  // 4. Run.
  StatusReporter status(runs, o, participant ? &*participant : nullptr, recorder);
  manager.stop_on_signals();
  manager.start();
  status.start();
  std::optional<graph::GraphResult> result;
  if (o.duration_s > 0) {
    result =
        manager.wait_for(std::chrono::milliseconds(static_cast<long long>(o.duration_s * 1000)));
    if (!result) {
      manager.request_stop();
      result = manager.wait();
    }
  } else {
    result = manager.wait();
  }
  status.stop();
  status.report(final_status_message(*result, o.duration_s), true);

  if (!result->ok()) {
    std::cerr << "vg-tracker: " << result->failed_node << " failed: " << result->message << '\n';
    return exit_code_for(*result);
  }
  if (result->signal) std::cerr << "vg-tracker: stopped by signal " << result->signal << '\n';
  return kExitOk;
}

}  // namespace vg::app
