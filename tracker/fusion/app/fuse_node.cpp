#include "fuse_node.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "convert.hpp"

namespace vg::fusion::app {
namespace {

std::string seconds(std::int64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f s", static_cast<double>(ns) * 1e-9);
  return b;
}

}  // namespace

FuseNode::FuseNode(std::vector<RigCamera> rig, NodeOptions options, Sink sink, std::ostream& log)
    : fuser_(std::move(rig), options.fuser),
      options_(std::move(options)),
      sink_(std::move(sink)),
      log_(log) {
  if (options_.out_device.empty()) options_.out_device = options_.device + "-fused";
}

bool FuseNode::stamp_ok(const record::Observation6Sample& s, std::int64_t now_ns) {
  if (!options_.check_clock) return true;
  const std::int64_t age = now_ns - s.header.capture_ns;
  const bool future = age < -options_.future_ns;
  const bool old = age > options_.max_age_ns;
  if (!future && !old) return true;
  ++(future ? counters_.future : counters_.too_old);
  if (clock_reported_.insert(s.camera).second)
    log_ << "vg-fuse: camera '" << s.camera << "': capture stamp " << seconds(future ? -age : age)
         << (future ? " ahead of" : " behind") << " this machine's " << to_string(options_.clock)
         << " clock (accepted: " << seconds(options_.future_ns) << " ahead to "
         << seconds(options_.max_age_ns)
         << " behind): refused; its tracker must stamp on this machine's clock, kept in step "
            "(docs/fusion.md, \"Time base\")\n";
  return false;
}

void FuseNode::observe(const record::Observation6Sample& s, std::int64_t now_ns) {
  if (s.header.device != options_.device) {
    ++counters_.other_devices;
    return;
  }
  ++counters_.observations;
  if (fuser_.camera_index(s.camera) < 0) {
    ++counters_.unknown_camera;
    if (unknown_reported_.insert(s.camera).second) {
      std::string ids;
      for (const auto& c : fuser_.rig()) ids += (ids.empty() ? "" : ", ") + c.id;
      log_ << "vg-fuse: camera '" << s.camera << "' is not in the rig (" << ids
           << "): its observations are ignored\n";
    }
    return;
  }
  if (!stamp_ok(s, now_ns)) return;
  last_arrival_ns_ = now_ns;
  FusedPose f;
  if (fuser_.add(observation_of(s), f) == AddStatus::OutOfOrder) {
    ++counters_.out_of_order;
    return;
  }
  publish(f, now_ns);
}

void FuseNode::publish(const FusedPose& f, std::int64_t now_ns, const std::string& silence) {
  report_change(f, silence);
  sink_(pose6_of(f, options_.out_device));
  ++(f.tracking ? counters_.fused : counters_.lost);
  for (const auto& c : f.cameras) ++counters_.contributions[c];
  tracking_ = f.tracking;
  last_ = f;
  if (status_due_) publish_status(now_ns);
}

// Cameras leaving or joining the fused pose, on the log with the stamp and why.
void FuseNode::report_change(const FusedPose& f, const std::string& silence) {
  if (f.cameras == contributing_) return;
  for (std::size_t k = 0; k < fuser_.rig().size(); ++k) {
    const std::string& id = fuser_.rig()[k].id;
    const bool was = std::count(contributing_.begin(), contributing_.end(), id) > 0;
    const bool is = std::count(f.cameras.begin(), f.cameras.end(), id) > 0;
    if (was == is) continue;
    log_ << "vg-fuse: camera '" << id << "' " << (is ? "in" : "out") << " at stamp " << f.capture_ns
         << " ns";
    if (!is) {
      const Observation* l = fuser_.latest(k);
      if (!silence.empty())
        log_ << " (" << silence << ")";
      else if (l && !fuser_.usable(*l))
        log_ << " (does not see the device: " << l->points.size() << " points)";
      else if (l)
        log_ << " (its latest observation is " << seconds(f.capture_ns - l->capture_ns)
             << " older than the newest)";
    }
    log_ << "; fusing " << camera_list(f.cameras) << "\n";
  }
  contributing_ = f.cameras;
  status_due_ = true;
}

void FuseNode::tick(std::int64_t now_ns) {
  if (tracking_ && now_ns - last_arrival_ns_ > options_.silent_ns) {
    FusedPose lost;
    lost.capture_ns = last_.capture_ns;
    lost.frame = last_.frame;
    const std::string silence = "no observation for " + seconds(now_ns - last_arrival_ns_);
    log_ << "vg-fuse: " << silence << ": the device is lost\n";
    publish(lost, now_ns, silence);
  }
  if (now_ns >= next_status_ns_) publish_status(now_ns);
}

void FuseNode::publish_status(std::int64_t now_ns) {
  record::StatusSample s;
  s.header.device = options_.out_device;
  s.header.frame = static_cast<std::int64_t>(counters_.fused + counters_.lost);
  s.state = tracking_ ? record::TrackingState::Tracking : record::TrackingState::Lost;
  s.frames_in = counters_.observations;
  s.frames_processed = counters_.fused + counters_.lost;
  const double dt = static_cast<double>(now_ns - last_status_ns_) * 1e-9;
  if (last_status_ns_ > 0 && dt > 0) {
    s.capture_rate_hz = static_cast<double>(counters_.observations - observations_at_status_) / dt;
    s.algorithm_rate_hz = static_cast<double>(counters_.fused - fused_at_status_) / dt;
  }
  s.message = "cameras " + camera_list(contributing_);
  sink_(s);
  observations_at_status_ = counters_.observations;
  fused_at_status_ = counters_.fused;
  last_status_ns_ = now_ns;
  next_status_ns_ = now_ns + options_.status_interval_ns;
  status_due_ = false;
}

std::string FuseNode::summary() const {
  std::ostringstream o;
  const NodeCounters& c = counters_;
  o << "vg-fuse: " << c.observations << " observations, " << c.fused << " fused poses, " << c.lost
    << " lost";
  for (const auto& cam : fuser_.rig()) {
    const auto it = c.contributions.find(cam.id);
    o << "; " << cam.id << " in " << (it == c.contributions.end() ? 0 : it->second);
  }
  if (c.unknown_camera) o << "; " << c.unknown_camera << " of cameras not in the rig";
  if (c.future || c.too_old)
    o << "; stamps refused: " << c.future << " ahead, " << c.too_old << " behind";
  if (c.out_of_order) o << "; " << c.out_of_order << " out of order";
  return o.str();
}

}  // namespace vg::fusion::app
