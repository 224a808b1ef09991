#pragma once
// vg-fuse's logic between the topics and the fuser, without DDS: takes vg/observation6 samples
// (with the local monotonic time they arrived), checks their capture stamps against this
// machine's clock, fuses, and hands vg/pose6 and vg/status samples to a sink; reports unknown
// cameras, refused stamps and cameras dropping out of or back into the fusion on a log stream.
// docs/fusion.md.
#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <set>
#include <string>

#include <vector>
#include "vg/core/clock.hpp"

#include "vg/fusion/fuser.hpp"
#include "vg/record/samples.hpp"

namespace vg::fusion::app {

struct NodeOptions {
  std::string device{"mouse6d"};            // the observations' device id
  std::string out_device;                   // the fused pose's device id
  bool check_clock{true};                   // off for a replay of records
  StampClock clock{StampClock::Monotonic};  // the clock the stamps and `now_ns` are on
  std::int64_t future_ns{5'000'000};        // a stamp this far ahead of the clock is refused
  std::int64_t max_age_ns{200'000'000};     // a stamp this far behind is refused
  std::int64_t silent_ns{250'000'000};      // no observation at all for this long: the device lost
  std::int64_t status_interval_ns{1'000'000'000};
  FuserOptions fuser;
};

struct NodeCounters {
  std::uint64_t observations{0};  // of the device, received
  std::uint64_t other_devices{0};
  std::uint64_t unknown_camera{0};
  std::uint64_t future{0}, too_old{0};  // refused by the clock check
  std::uint64_t out_of_order{0};
  std::uint64_t fused{0};                              // vg/pose6 samples published, tracking
  std::uint64_t lost{0};                               // vg/pose6 samples published, not tracking
  std::map<std::string, std::uint64_t> contributions;  // per camera: fused poses it was in
};

class FuseNode {
 public:
  using Sink = std::function<void(const record::Sample&)>;
  FuseNode(std::vector<RigCamera> rig, NodeOptions options, Sink sink, std::ostream& log);

  // One received sample of vg/observation6; now_ns: this machine's monotonic clock at arrival.
  void observe(const record::Observation6Sample& s, std::int64_t now_ns);
  // Periodic: the device lost when no observation arrived for silent_ns; status reports.
  void tick(std::int64_t now_ns);

  const NodeCounters& counters() const { return counters_; }
  // The closing line: counts, cameras' contributions, refusals.
  std::string summary() const;

 private:
  bool stamp_ok(const record::Observation6Sample& s, std::int64_t now_ns);
  // silence: why every camera is out when the device is lost for silence ("" otherwise).
  void publish(const FusedPose& f, std::int64_t now_ns, const std::string& silence = "");
  void report_change(const FusedPose& f, const std::string& silence);
  void publish_status(std::int64_t now_ns);

  Fuser fuser_;
  NodeOptions options_;
  Sink sink_;
  std::ostream& log_;
  NodeCounters counters_;
  std::set<std::string> unknown_reported_, clock_reported_;
  std::vector<std::string> contributing_;  // of the last fused pose
  bool tracking_{false};                   // the last published pose was tracking
  FusedPose last_;
  std::int64_t last_arrival_ns_{0};
  std::int64_t next_status_ns_{0};
  bool status_due_{false};
  std::uint64_t observations_at_status_{0}, fused_at_status_{0};
  std::int64_t last_status_ns_{0};
};

}  // namespace vg::fusion::app
