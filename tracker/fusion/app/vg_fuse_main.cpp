// vg-fuse: one 6-DOF pose from several cameras. Subscribes to vg/observation6 of the rig's
// cameras (vg-tracker --publish-observations --camera-id ID, one tracker per camera), fuses
// them (tracker/fusion: the reprojection error over every camera that sees the device, the
// cameras' samples aligned in time) and publishes vg/pose6 of the fused device in the rig's
// frame, with vg/status saying which cameras contributed. --replay fuses records instead of
// the live topic. docs/fusion.md. Exit codes: 0 done, 2 bad command line, 3 rig file or replayed
// record unusable, 4 --record not writable, 5 DDS domain cannot be created.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "fuse_node.hpp"
#include "vg/camera/rig_file.hpp"
#include "vg/cli/cli11.hpp"
#include "vg/cli/interrupt.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/record/jsonl_writer.hpp"

namespace {

enum Exit { kOk = 0, kUsage = 2, kInput = 3, kOutput = 4, kDds = 5 };

struct Options {
  std::string rig;
  vg::fusion::app::NodeOptions node;
  std::vector<std::string> replay;
  std::string record;
  int domain{-1};
  double duration{0};
  double window_ms{40}, future_ms{5}, max_age_ms{200}, silent_ms{250}, status_interval{1};
  double handover_ms{100};
  bool overwrite{false};
  std::string clock{"monotonic"};
};

void add_options(CLI::App& app, Options& o) {
  app.footer(R"(Examples:
  vg-tracker --mode mouse6d --camera cam0.yaml --publish-observations --camera-id cam0 ...  (one per camera)
  vg-fuse --rig rig.yaml                        fuse device mouse6d, publish mouse6d-fused
  vg-fuse --rig rig.yaml --device hand --out-device hand-fused --record fused.jsonl
  vg-fuse --rig rig.yaml --replay cam0.jsonl cam1.jsonl --record fused.jsonl   (records of one time
      line: made together, or from --record-video folders)
The fused pose is in the rig file's frame. Capture stamps must be on this machine's --clock:
monotonic (one machine, or network namespaces of one kernel) or realtime (machines kept in step
by PTP or chrony, every tracker with --clock realtime): a stamp more than --future-ms ahead of
it or --max-age-ms behind is refused and counted (docs/fusion.md, "Time base").
Uses CYCLONEDDS_URI (the project ships config/cyclonedds-loopback.xml).
Exit codes: 0 done, 2 bad command line, 3 rig file or replayed record unusable, 4 --record not
writable, 5 DDS error.)");
  app.add_option("--rig", o.rig, "rig file (docs/camera.md): the cameras' poses")->required();
  app.add_option("--device", o.node.device, "device id of the observations (default mouse6d)");
  app.add_option("--out-device", o.node.out_device,
                 "device id of the fused vg/pose6 (default DEVICE-fused)");
  app.add_option("--replay", o.replay,
                 "fuse the observation6 samples of these records (in stamp order) instead of "
                 "DDS; needs --record")
      ->check(CLI::ExistingFile);
  app.add_option("--record", o.record, "JSONL record of every published sample");
  app.add_flag("--overwrite", o.overwrite, "replace an existing --record file");
  app.add_option("--domain", o.domain, "DDS domain id (default VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--duration", o.duration, "exit after this many seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--window-ms", o.window_ms,
                 "another camera's observation is used when at most this much older (40)")
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--handover-ms", o.handover_ms,
                 "fade a hand-over's position difference over this long (100; 0: none)")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--future-ms", o.future_ms, "refuse stamps this far ahead of the clock (5)")
      ->check(CLI::Range(0.0, 60000.0));
  app.add_option("--max-age-ms", o.max_age_ms, "refuse stamps this far behind the clock (200)")
      ->check(CLI::Range(1.0, 60000.0));
  app.add_option("--silent-ms", o.silent_ms,
                 "no observation for this long: publish the device lost (250)")
      ->check(CLI::Range(1.0, 60000.0));
  app.add_option("--status-interval", o.status_interval, "seconds between vg/status reports (1)")
      ->check(CLI::Range(0.05, 3600.0));
  app.add_option("--clock", o.clock,
                 "the clock capture stamps are on and checked against: monotonic (default) or "
                 "realtime (docs/fusion.md, \"Time base\")")
      ->check(CLI::IsMember({"monotonic", "realtime"}));
}

std::int64_t ns(double ms) { return static_cast<std::int64_t>(ms * 1e6); }

std::vector<vg::fusion::RigCamera> rig_cameras(const vg::camera::RigFile& rig) {
  std::vector<vg::fusion::RigCamera> out;
  for (const auto& c : rig.cameras) out.push_back({c.id, {c.rotation, c.position_m}});
  return out;
}

// The observation6 samples of the records, in capture stamp order (stable: a file's own order
// for equal stamps, then the files' order).
std::vector<vg::record::Observation6Sample> replayed(const std::vector<std::string>& files) {
  std::vector<vg::record::Observation6Sample> out;
  for (const auto& f : files)
    for (auto& s : vg::record::JsonlReader::read_all(f))
      if (auto* o = std::get_if<vg::record::Observation6Sample>(&s)) out.push_back(std::move(*o));
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.header.capture_ns < b.header.capture_ns;
  });
  return out;
}

// Observations taken on Cyclone's receive thread, each stamped when it arrived.
class Arrivals {
 public:
  Arrivals(vg::dds::SampleSubscriber& s, vg::StampClock clock) : subscriber_(s), clock_(clock) {
    subscriber_.on_data_available([this] { take(); });
  }
  struct Arrival {
    vg::record::Observation6Sample sample;
    vg::Nanos received_ns;
  };
  std::vector<Arrival> wait(std::chrono::milliseconds timeout) {
    std::unique_lock l(m_);
    cv_.wait_for(l, timeout, [this] { return !pending_.empty(); });
    return std::exchange(pending_, {});
  }

 private:
  void take() {
    std::lock_guard l(m_);
    const vg::Nanos received = vg::now_on(clock_);
    for (auto& s : subscriber_.take_all())
      if (auto* o = std::get_if<vg::record::Observation6Sample>(&s))
        pending_.push_back({std::move(*o), received});
    if (!pending_.empty()) cv_.notify_one();
  }
  vg::dds::SampleSubscriber& subscriber_;
  vg::StampClock clock_;
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<Arrival> pending_;
};

// The live node: until a signal or --duration. Returns the exit status.
int run_live(const Options& o, vg::fusion::app::FuseNode& node, vg::dds::SampleSubscriber& sub) {
  const vg::StampClock clock = o.node.clock;
  Arrivals arrivals(sub, clock);
  const vg::Nanos end =
      o.duration > 0 ? vg::monotonic_now_ns() + static_cast<vg::Nanos>(o.duration * 1e9) : 0;
  std::vector<vg::Nanos> latency;
  const auto& stop = vg::cli::stop_on_interrupt();
  while (!stop.load() && !(end && vg::monotonic_now_ns() >= end)) {
    for (const auto& a : arrivals.wait(std::chrono::milliseconds(20))) {
      const auto before = node.counters().fused + node.counters().lost;
      node.observe(a.sample, a.received_ns);
      if (node.counters().fused + node.counters().lost > before)
        latency.push_back(vg::now_on(clock) - a.received_ns);
    }
    node.tick(vg::now_on(clock));
  }
  std::cerr << node.summary();
  if (!latency.empty()) {
    std::nth_element(latency.begin(), latency.begin() + latency.size() / 2, latency.end());
    std::cerr << "; arrival -> published median " << latency[latency.size() / 2] / 1000 << " us";
  }
  std::cerr << "; " << sub.rejected() << " invalid dropped\n";
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-fuse: one 6-DOF pose from several cameras' vg/observation6"};
  Options o;
  add_options(app, o);
  try {
    app.parse(argc, argv);
    if (!o.replay.empty() && o.record.empty())
      throw CLI::ValidationError("--replay", "needs --record FILE (a replay publishes nothing)");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }
  o.node.fuser.match_window_ns = ns(o.window_ms);
  o.node.fuser.handover_ns = ns(o.handover_ms);
  o.node.future_ns = ns(o.future_ms);
  o.node.max_age_ns = ns(o.max_age_ms);
  o.node.silent_ns = ns(o.silent_ms);
  o.node.status_interval_ns = ns(o.status_interval * 1000);
  o.node.check_clock = o.replay.empty();
  o.node.clock = *vg::parse_stamp_clock(o.clock);
  vg::camera::RigFile rig;
  try {
    rig = vg::camera::read_rig_file(o.rig);
  } catch (const std::exception& e) {
    std::cerr << "vg-fuse: --rig: " << e.what() << '\n';
    return kInput;
  }
  std::optional<vg::record::JsonlWriter> record;
  try {
    vg::cli::OutputPaths paths(o.overwrite);
    paths.add_input("--rig", o.rig);
    for (const auto& r : o.replay) paths.add_input("--replay", r);
    if (!o.record.empty()) paths.add_output_file("--record", o.record);
    paths.check();
  } catch (const std::exception& e) {
    std::cerr << "vg-fuse: " << e.what() << '\n';
    return kOutput;
  }
  std::vector<vg::record::Observation6Sample> samples;  // --replay's, read before any output
  try {
    samples = replayed(o.replay);
  } catch (const std::exception& e) {
    std::cerr << "vg-fuse: --replay: " << e.what() << '\n';
    return kInput;
  }
  try {
    if (!o.record.empty()) record.emplace(o.record);
  } catch (const std::exception& e) {
    std::cerr << "vg-fuse: --record: " << e.what() << '\n';
    return kOutput;
  }
  vg::cli::stop_on_interrupt();  // before the participant: Ctrl-C during discovery counts

  if (!o.replay.empty()) {
    vg::fusion::app::FuseNode node(
        rig_cameras(rig), o.node, [&](const vg::record::Sample& s) { record->write(s); },
        std::cerr);
    for (const auto& s : samples) node.observe(s, s.header.capture_ns);
    std::cerr << node.summary() << '\n';
    return kOk;
  }

  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  std::optional<vg::dds::SamplePublisher> publisher;
  try {
    participant.emplace(vg::dds::domain_or_env(o.domain));
    publisher.emplace(*participant);
    publisher->prepare(vg::dds::TopicKind::Pose6);
    publisher->prepare(vg::dds::TopicKind::Status);
    subscriber.emplace(*participant, std::vector{vg::dds::TopicKind::Observation6});
  } catch (const std::exception& e) {
    std::cerr << "vg-fuse: DDS: " << e.what() << '\n';
    return kDds;
  }
  vg::fusion::app::FuseNode node(
      rig_cameras(rig), o.node,
      [&](const vg::record::Sample& s) {
        vg::record::Sample out = s;
        std::visit([](auto& x) { x.header.publish_ns = vg::monotonic_now_ns(); }, out);
        publisher->publish(out);
        if (record) record->write(out);
      },
      std::cerr);
  std::cerr << "vg-fuse: fusing '" << o.node.device << "' from " << rig.cameras.size()
            << " cameras of " << o.rig << " (frame " << rig.frame << ") on domain "
            << participant->domain_id() << "\n";
  const int code = run_live(o, node, *subscriber);
  subscriber.reset();
  return code;
}
