#include "tracker_app.hpp"

#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "device_node.hpp"
#include "exit_codes.hpp"
#include "preview.hpp"
#include "sources.hpp"
#include "status_line.hpp"
#include "status_node.hpp"
#include "tracker_outputs.hpp"
#include "vg/calib/calibrator.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/dds/error.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/device/device_error.hpp"
#include "vg/graph/graph.hpp"
#include "vg/graph/stop_signals.hpp"
#include "vg/io/frame_stamps.hpp"
#include "vg/io/source_error.hpp"
#include "vg/publish/dds_writer_node.hpp"
#include "vg/publish/inline_dds_writer.hpp"
#include "vg/publish/jsonl_recorder_node.hpp"
#include "video_recorder.hpp"

namespace vg::app {
namespace {

using publish::SampleBatch;

struct DeviceRun {
  DeviceOptions options;
  io::OpenedSource source;
  std::unique_ptr<DeviceNodeBase> made_node;  // until the graph adopts it
  std::shared_ptr<LinkStatus> link{std::make_shared<LinkStatus>()};
  graph::Grabber<Frame>* grabber{nullptr};
  DeviceNodeBase* node{nullptr};
  std::string announce;  // what the run tracks on what, printed once the outputs are checked
};

class Failure : public std::runtime_error {
 public:
  Failure(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// --fps where the frames have their own times: a synthetic source (its fps= parameter) or a
// recording (frames.csv). Refused rather than ignored: it would do nothing.
void check_fps_applies(const DeviceOptions& d, const std::string& src,
                       const io::SourceRegistry& registry) {
  if (!d.fps) return;
  const io::SourceSpec spec = io::parse_source_uri(src, registry.schemes());
  const std::string what = "--fps (config key fps) does nothing with the source '" + src +
                           "' (device '" + d.device_id + "'): ";
  if (spec.scheme == "synthetic")
    throw Failure(kExitUsage, what + "a synthetic source takes its rate as its fps= parameter");
  if (spec.scheme == "images" && io::is_recording(spec.target))
    throw Failure(kExitUsage, what + "it is a recording, its frames carry their capture stamps (" +
                                  io::frame_stamps_file_for(spec.target).string() + ")");
}

// The camera link's events: on stderr, and into the device's status.
LinkListener link_listener(std::shared_ptr<LinkStatus> link) {
  return [link](const capture::LinkEvent& e) {
    // One line per event: a stall is one event however many restarts it takes.
    std::lock_guard l(link->m);
    const bool streaming = e.state == capture::LinkState::Streaming;
    if (streaming && link->lost) link->recovered = e.message;
    link->lost = !streaming;
    link->message = streaming ? "camera streaming" : e.message;
    std::cerr << "vg-tracker: " << e.message
              << (e.retry_in.count() ? ", retrying in " + std::to_string(e.retry_in.count()) + " ms"
                                     : "")
              << '\n';
  };
}

void open_inputs(const TrackerOptions& o, std::vector<DeviceRun>& runs,
                 const std::shared_ptr<capture::DeviceIo>& device_io) {
  for (const auto& d : o.devices) {
    DeviceRun run;
    run.options = d;
    const bool synthetic_default = d.source.empty();
    const std::string src = synthetic_default ? default_source(d.mode) : d.source;
    try {
      const io::SourceRegistry registry =
          make_source_registry(d, link_listener(run.link), device_io);
      check_fps_applies(d, src, registry);
      run.source = registry.open(src);
    } catch (const Failure&) {
      throw;
    } catch (const std::exception& e) {
      throw Failure(kExitInput, std::string("source: ") + e.what());
    }
    try {
      run.made_node = make_device_node(d.device_id + "-process", d);
    } catch (const std::exception& e) {
      throw Failure(kExitInput, e.what());
    }
    if (synthetic_default)
      run.announce = "vg-tracker: no --source given: running on the built-in synthetic camera\n";
    run.announce += "vg-tracker: " + d.device_id + ": " + to_string(d.mode) + " on " +
                    run.source.description + '\n';
    runs.push_back(std::move(run));
  }
}

// Before anything is written: no output replaces an input, existing ones need --overwrite.
void check_outputs(const TrackerOptions& o, const std::vector<DeviceRun>& runs) {
  std::vector<std::vector<std::string>> source_files;
  for (const auto& run : runs) source_files.push_back(run.source.files);
  try {
    prepare_tracker_outputs(o, source_files);
  } catch (const cli::OutputPathError& e) {
    throw Failure(kExitUsage, e.what());
  }
  for (const auto& run : runs) std::cerr << run.announce;
}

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
  } catch (const calib::CalibrationError&) {
    return kExitOutput;  // --self-calibrate: no camera file could be made
  } catch (...) {
    return kExitRuntime;
  }
  return kExitOk;
}

std::optional<dds::Participant> open_dds(const TrackerOptions& o) {
  std::optional<dds::Participant> participant;
  if (!o.dds) return participant;
  try {
    const dds_domainid_t domain = dds::domain_or_env(o.domain);
    participant.emplace(domain);
    std::cerr << "vg-tracker: publishing on DDS domain " << domain << '\n';
  } catch (const std::exception& e) {
    throw Failure(kExitDds, std::string("DDS: ") + e.what());
  }
  return participant;
}

// The outputs every device shares: the DDS participant and the JSONL recorder with its queue
// (both optional). The nodes are the manager's.
struct SharedOutputs {
  const dds::Participant* participant{nullptr};
  publish::JsonlBatchRecorderNode* recorder{nullptr};
  graph::QueueBuffer<SampleBatch>* record_queue{nullptr};
  graph::QueueBuffer<SampleBatch>* status_queue{nullptr};  // to the status node
};

void add_recorder(graph::NodeManager& manager, const TrackerOptions& o, SharedOutputs& out) {
  if (o.record.empty()) return;
  try {
    out.recorder = &manager.make<publish::JsonlBatchRecorderNode>("record", o.record);
    out.record_queue = &manager.make<graph::QueueBuffer<SampleBatch>>(
        "record-queue", graph::QueueOptions{graph::QueueMode::PopEachRequest, 256,
                                            graph::FullPolicy::BlockProducer});
    graph::connect(*out.record_queue, out.recorder->input);
  } catch (const std::exception& e) {
    throw Failure(kExitOutput, std::string("--record: ") + e.what());
  }
}

const graph::QueueOptions kSamplesQueue{graph::QueueMode::PopEachRequest, 64,
                                        graph::FullPolicy::BlockProducer};

// Where a device's samples go: DDS (published on the device node's own thread, so a pose
// leaves without waking another thread), the recorder, the status node.
void add_sample_outputs(graph::NodeManager& manager, DeviceRun& run, const SharedOutputs& out) {
  const std::string& id = run.options.device_id;
  DeviceNodeBase& node = *run.node;
  if (out.participant) {
    std::vector<dds::TopicKind> topics{dds::TopicKind::Pose6, dds::TopicKind::Pose4,
                                       dds::TopicKind::Trigger, dds::TopicKind::Cursor,
                                       dds::TopicKind::Screen};
    if (run.options.publish_observations) topics.push_back(dds::TopicKind::Observation6);
    auto& writer =
        manager.make<publish::InlineDdsBatchWriter>(id + "-dds", *out.participant, topics);
    graph::connect(node.samples, writer);
  }
  if (out.record_queue) graph::connect(node.samples, *out.record_queue);
  graph::connect(node.samples, *out.status_queue);
}

// --record-video: the raw frames, beside the device node.
void add_video_recorder(graph::NodeManager& manager, const DeviceRun& run,
                        graph::Grabber<Frame>& grabber) {
  const std::string& id = run.options.device_id;
  try {
    auto& rec = manager.make<VideoRecorder>(id + "-video", run.options.record_video);
    auto& q = manager.make<graph::QueueBuffer<Frame>>(
        id + "-video-queue",
        graph::QueueOptions{
            graph::QueueMode::PopEachRequest, 64,
            run.source.live ? graph::FullPolicy::DropOldest : graph::FullPolicy::BlockProducer});
    graph::connect(grabber.output, q);
    graph::connect(q, rec.input);
  } catch (const std::exception& e) {
    throw Failure(kExitOutput, e.what());
  }
}

// --preview / --preview-dump FILE.png (several devices: FILE-<device>.png).
void add_preview(graph::NodeManager& manager, const TrackerOptions& o, const DeviceRun& run) {
  const std::string& id = run.options.device_id;
  try {
    auto& preview = manager.make<PreviewNode>(id, o.preview, preview_dump_path(o, id));
    auto& q = manager.make<graph::QuickBuffer<TrackedFrame>>(id + "-view");
    graph::connect(run.node->view, q);
    graph::connect(q, preview.input);
  } catch (const std::exception& e) {
    throw Failure(kExitUsage, e.what());
  }
}

// One device's graph: grabber -> frames -> device node -> its outputs.
void add_device_graph(graph::NodeManager& manager, const TrackerOptions& o, DeviceRun& run,
                      const SharedOutputs& out) {
  const std::string& id = run.options.device_id;
  run.grabber = run.source.grabber.get();
  auto& grabber = manager.adopt(std::move(run.source.grabber));
  graph::Buffer<Frame>* frames = nullptr;
  if (run.source.live)
    frames = &manager.make<graph::QuickBuffer<Frame>>(id + "-frames");
  else
    frames = &manager.make<graph::QueueBuffer<Frame>>(
        id + "-frames",
        graph::QueueOptions{graph::QueueMode::PopEachRequest, 4, graph::FullPolicy::BlockProducer});
  graph::connect(grabber.output, *frames);
  run.node = &manager.adopt(std::move(run.made_node));
  graph::connect(*frames, run.node->input);
  add_sample_outputs(manager, run, out);
  if (!run.options.record_video.empty()) add_video_recorder(manager, run, grabber);
  if (o.preview || !o.preview_dump.empty()) add_preview(manager, o, run);
}

// The status clock and node; the reports go to DDS and the record like the devices' samples.
StatusNode& add_status(graph::NodeManager& manager, const TrackerOptions& o,
                       const std::vector<DeviceRun>& runs, const SharedOutputs& out) {
  std::vector<StatusDevice> devices;
  for (const auto& run : runs)
    devices.push_back({run.options.device_id, run.grabber, run.node, run.link,
                       run.source.stamps_are_now, &run.node->blob_cap(), run.options.clock});
  auto& clock = manager.make<StatusClock>("status-clock", o.status_interval_s);
  auto& ticks = manager.make<graph::QueueBuffer<Nanos>>(
      "status-ticks",
      graph::QueueOptions{graph::QueueMode::PopEachRequest, 4, graph::FullPolicy::DropOldest});
  StatusOptions options;
  options.quiet = o.quiet;
  options.duration_s = o.duration_s;
  options.participant = out.participant;
  options.graph_failed = [&manager] {
    for (const graph::ActiveNode* node : manager.start_order())
      if (node->state() == graph::NodeState::Failed) return true;
    return false;
  };
  auto& status = manager.make<StatusNode>("status", std::move(devices), options, clock);
  graph::connect(clock.output, ticks);
  graph::connect(ticks, status.ticks);
  graph::connect(*out.status_queue, status.samples);
  if (out.participant) {
    auto& q = manager.make<graph::QueueBuffer<SampleBatch>>("status-dds-queue", kSamplesQueue);
    auto& writer = manager.make<publish::DdsBatchWriterNode>(
        "status-dds", *out.participant, std::initializer_list<dds::TopicKind>{});
    graph::connect(status.reports, q);
    graph::connect(q, writer.input);
  }
  if (out.record_queue) graph::connect(status.reports, *out.record_queue);
  return status;
}

// Until the source ends, --duration or a signal.
graph::GraphResult run_graph(graph::NodeManager& manager, StatusNode& status,
                             const TrackerOptions& o) {
  if (o.duration_s <= 0) return manager.wait();
  std::optional<graph::GraphResult> result =
      manager.wait_for(std::chrono::milliseconds(static_cast<long long>(o.duration_s * 1000)));
  if (result) return *result;
  status.note_stop();
  manager.request_stop();
  return manager.wait();
}

}  // namespace

int run_tracker(const TrackerOptions& o, std::shared_ptr<capture::DeviceIo> device_io) {
  std::vector<DeviceRun> runs;
  std::optional<dds::Participant> participant;
  graph::NodeManager manager;
  SharedOutputs outputs;
  StatusNode* status = nullptr;  // the manager's
  try {
    // 1. Inputs: nothing is created on disk or on the network before they all open.
    open_inputs(o, runs, device_io);
    check_outputs(o, runs);
    // 2. DDS.
    participant = open_dds(o);
    outputs.participant = participant ? &*participant : nullptr;
    // 3. Outputs and the graph.
    add_recorder(manager, o, outputs);
    outputs.status_queue = &manager.make<graph::QueueBuffer<SampleBatch>>(
        "status-queue", graph::QueueOptions{graph::QueueMode::PopEachRequest, 64 * runs.size(),
                                            graph::FullPolicy::BlockProducer});
    for (auto& run : runs) add_device_graph(manager, o, run, outputs);
    status = &add_status(manager, o, runs, outputs);
  } catch (const Failure& f) {
    std::cerr << "vg-tracker: " << f.what() << '\n';
    return f.code();
  }

  // 4. Run. SIGINT/SIGTERM stop the graph; the status node's final report names the signal.
  std::atomic<int> stop_signal{0};
  graph::StopSignals signals([&](int signo) {
    int none = 0;
    stop_signal.compare_exchange_strong(none, signo);
    status->note_signal(stop_signal.load());
    manager.request_stop();
  });
  manager.start();
  const graph::GraphResult result = run_graph(manager, *status, o);

  if (!result.ok()) {
    std::cerr << "vg-tracker: " << result.failed_node << " failed: " << result.message << '\n';
    return exit_code_for(result);
  }
  if (stop_signal.load())
    std::cerr << "vg-tracker: stopped by signal " << stop_signal.load() << '\n';
  return kExitOk;
}

}  // namespace vg::app
