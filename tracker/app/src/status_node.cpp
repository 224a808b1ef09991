#include "status_node.hpp"

#include <algorithm>
#include <iostream>

#include "vg/dds/status.hpp"
#include "vg/graph/node_manager.hpp"

#include "vg/core/clock.hpp"

namespace vg::app {
namespace {

struct MainState {
  bool has{false};
  record::TrackingState state{record::TrackingState::Lost};
  std::int64_t capture_ns{0};
  std::int64_t frame{0};
};

MainState main_state(const record::Sample& s) {
  MainState m;
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        m.capture_ns = x.header.capture_ns;
        m.frame = x.header.frame;
        if constexpr (std::is_same_v<T, record::Pose6Sample> ||
                      std::is_same_v<T, record::Pose4Sample>) {
          m.has = true;
          m.state = x.state;
        } else if constexpr (std::is_same_v<T, record::CursorSample>) {
          m.has = true;
          m.state = x.visible ? record::TrackingState::Tracking : record::TrackingState::Lost;
        }
      },
      s);
  return m;
}

}  // namespace

void SampleTally::add(const publish::SampleBatch& batch, std::optional<Nanos> now) {
  ++s_.batches;
  s_.samples += batch.size();
  for (const auto& sample : batch) {
    const MainState m = main_state(sample);
    if (!m.has) continue;
    if (now) {
      const double us = static_cast<double>(*now - m.capture_ns) / 1000.0;
      latency_sum_us_ += us;
      ++latency_n_;
      s_.latency_max_us = std::max(s_.latency_max_us, us);
      latency_run_sum_us_ += us;
      ++s_.latency_run_n;
      s_.latency_run_max_us = std::max(s_.latency_run_max_us, us);
    }
    s_.state = m.state;
    s_.last_frame = m.frame;
    if (m.state == record::TrackingState::Tracking)
      ++s_.tracking;
    else
      ++s_.lost;
  }
}

SampleTallySnapshot SampleTally::snapshot() {
  SampleTallySnapshot out = s_;
  out.latency_mean_us = latency_n_ ? latency_sum_us_ / static_cast<double>(latency_n_) : 0;
  out.latency_run_mean_us =
      s_.latency_run_n ? latency_run_sum_us_ / static_cast<double>(s_.latency_run_n) : 0;
  latency_sum_us_ = 0;
  latency_n_ = 0;
  s_.latency_max_us = 0;
  return out;
}

StatusClock::StatusClock(std::string name, double interval_s)
    : graph::Grabber<Nanos>(std::move(name)),
      interval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(interval_s))) {}

std::optional<Nanos> StatusClock::grab() {
  std::unique_lock l(m_);
  if (next_ == std::chrono::steady_clock::time_point{})
    next_ = std::chrono::steady_clock::now() + interval_;
  if (cv_.wait_until(l, next_, [this] { return stop_; })) return std::nullopt;
  next_ += interval_;
  return monotonic_now_ns();
}

void StatusClock::on_stop_requested() noexcept {
  {
    std::lock_guard l(m_);
    stop_ = true;
  }
  cv_.notify_all();
}

StatusNode::StatusNode(std::string name, std::vector<StatusDevice> devices, StatusOptions options,
                       StatusClock& clock)
    : graph::Processor(std::move(name)), options_(std::move(options)), clock_(clock) {
  for (auto& d : devices) {
    index_[d.device_id] = devices_.size();
    devices_.push_back(Device{std::move(d), {}, 0, 0, 0, {}, 0, {}});
  }
}

void StatusNode::on_start() {
  const Nanos now = monotonic_now_ns();
  for (auto& d : devices_) d.start_ns = d.last_report_ns = now;
}

void StatusNode::take_samples() {
  while (graph::Item<publish::SampleBatch> batch = samples.try_next()) {
    if (batch->empty()) continue;
    const std::string& id = std::visit(
        [](const auto& s) -> const std::string& { return s.header.device; }, batch->front());
    const auto it = index_.find(id);
    if (it == index_.end()) continue;
    Device& d = devices_[it->second];
    d.tally.add(*batch, d.nodes.stamps_are_now ? std::optional<Nanos>(now_on(d.nodes.clock))
                                               : std::nullopt);
  }
}

bool StatusNode::process() {
  if (!wait_any(ticks, samples)) return false;  // a stop, or every input has ended
  take_samples();
  if (ticks.try_next() && !reports.push(report("", false))) return false;
  return !samples.ended();  // every device has ended: on_finish reports the whole run
}

void StatusNode::on_finish() {
  take_samples();
  reports.push(report(final_message(), true));
  clock_.request_stop();
}

std::string StatusNode::final_message() const {
  graph::GraphResult r;
  r.signal = signal_.load();
  if (options_.graph_failed && options_.graph_failed())
    r.outcome = graph::GraphOutcome::Failed;
  else if (stopping_.load() || stop_requested())
    r.outcome = graph::GraphOutcome::Stopped;
  return final_status_message(r, options_.duration_s);
}

// Incompatible QoS found since the last report: each on stderr, their names for the message.
std::string StatusNode::dds_problems() {
  std::string note;
  if (!options_.participant) return note;
  for (const auto& m : options_.participant->take_qos_mismatches()) {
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

publish::SampleBatch StatusNode::report(const std::string& extra, bool whole_run) {
  const std::string dds = dds_problems();
  const std::string message = dds.empty() ? extra : extra.empty() ? dds : extra + "; " + dds;
  publish::SampleBatch batch;
  for (auto& d : devices_) {
    SampleTallySnapshot tally;
    record::StatusSample s = status_of(d, message, whole_run, tally);
    if (!options_.quiet)
      std::cerr << format_status_line(s, tally.latency_max_us, tally.tracking, tally.lost,
                                      d.processed_in_window, d.nodes.stamps_are_now)
                << '\n';
    batch.push_back(std::move(s));
  }
  return batch;
}

namespace {

// A lost or stalled camera: the device is lost (no pose is published while no frame comes),
// whatever its last pose said; a recovery is said once.
void apply_link(LinkStatus& link, const std::string& extra, record::StatusSample& s) {
  std::lock_guard l(link.m);
  s.message = link.lost ? link.message : extra;
  if (link.lost) s.state = record::TrackingState::Lost;
  if (!link.lost && !link.recovered.empty()) {
    s.message = link.recovered + (extra.empty() ? "" : "; " + extra);
    link.recovered.clear();
  }
}

}  // namespace

// The figures since the previous report, or with `whole_run` over the whole run (the final
// summary after a stop: the last partial interval alone says little).
record::StatusSample StatusNode::status_of(Device& d, const std::string& extra, bool whole_run,
                                           SampleTallySnapshot& tally) {
  record::StatusSample s;
  s.header.device = d.nodes.device_id;
  s.header.capture_ns = now_on(d.nodes.clock);
  tally = d.tally.snapshot();
  const graph::NodeStats g = d.nodes.grabber->stats();
  const graph::NodeStats p = d.nodes.device_node->stats();
  s.frames_in = g.items_out;
  s.frames_processed = p.iterations;
  s.header.frame = static_cast<std::int64_t>(p.iterations);
  const Nanos now = s.header.capture_ns;
  if (whole_run) {
    d.last_frames_in = 0;
    d.last_report_ns = d.start_ns;
    d.last_processing = {};
  }
  const double elapsed_s = static_cast<double>(now - d.last_report_ns) * 1e-9;
  s.capture_rate_hz =
      elapsed_s > 0 ? static_cast<double>(s.frames_in - d.last_frames_in) / elapsed_s : 0;
  d.last_frames_in = s.frames_in;
  d.last_report_ns = now;
  // Over the frames since the previous report (the lifetime mean would keep the cold first
  // frames, e.g. the laser's calibration, in every later figure); 0 when there were none.
  const ProcessingTotals totals{p.iterations, p.proc_mean_ns * static_cast<double>(p.iterations)};
  const std::optional<double> mean_ns = window_mean_ns(d.last_processing, totals);
  d.processed_in_window = p.iterations - d.last_processing.iterations;
  d.last_processing = totals;
  s.processing_us = mean_ns ? *mean_ns / 1000.0 : 0;
  s.algorithm_rate_hz = mean_ns && *mean_ns > 0 ? 1e9 / *mean_ns : 0;
  s.latency_us = whole_run ? tally.latency_run_mean_us : tally.latency_mean_us;
  if (whole_run) tally.latency_max_us = tally.latency_run_max_us;
  s.state = tally.batches == 0 ? record::TrackingState::Initialising : tally.state;
  apply_link(*d.nodes.link, extra, s);
  if (d.nodes.blob_cap != nullptr) {
    const BlobCapCounts counts = d.nodes.blob_cap->counts();
    const std::string note = blob_cap_note(whole_run ? BlobCapCounts{} : d.last_blob_cap, counts);
    d.last_blob_cap = counts;
    if (!note.empty()) s.message = s.message.empty() ? note : s.message + "; " + note;
  }
  return s;
}

}  // namespace vg::app
