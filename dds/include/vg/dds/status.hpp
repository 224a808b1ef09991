#pragma once
// Plain copies of the DDS communication statuses we report.
#include <cstdint>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace vg::dds {

struct LivelinessChanged {
  std::uint32_t alive_count{0};      // writers currently alive
  std::uint32_t not_alive_count{0};  // writers that lost liveliness (lease expired)
  std::int32_t alive_count_change{0};
  std::int32_t not_alive_count_change{0};
};

struct IncompatibleQos {
  std::uint32_t total_count{0};
  std::int32_t total_count_change{0};
  std::string last_policy;  // e.g. "Reliability"; empty when none yet
};

struct MatchStatus {
  std::uint32_t current_count{0};
  std::int32_t current_count_change{0};
  std::uint32_t total_count{0};
};

// Samples a reader refused because its resource limits were reached (for the project's
// readers: a new device id beyond kMaxReaderInstances).
struct SampleRejected {
  std::uint32_t total_count{0};
  std::int32_t total_count_change{0};
};

// A reader or writer of this process that found a remote endpoint it cannot match because
// their QoS disagree (Cyclone's requested / offered incompatible QoS status).
struct QosMismatch {
  enum class Side { Reader, Writer };  // which of ours found it
  Side side{Side::Reader};
  std::string topic;             // "vg/pose6"
  std::string policy;            // the last policy that failed, e.g. "Liveliness"
  std::uint32_t total_count{0};  // incompatible remotes found by this endpoint so far
  // The endpoints on the other side that are on the topic but not matched, with what they
  // offer or request of `policy`, e.g. `writer 010f5d3a.3c8e0f5e.01000000.00000103 (eProsima
  // Fast DDS; offers automatic liveliness, lease infinite)`; empty when none is known.
  std::string remote;
  // What this endpoint requests or offers of `policy`, e.g. "automatic liveliness, lease 500 ms".
  std::string local;
};

// One line for people: `vg/pose6: incompatible QoS Liveliness: this reader requests
// automatic liveliness, lease 500 ms; not matched: writer ... (offers ...)`.
std::string describe(const QosMismatch& m);

// The DDS name of a QoS policy id ("Reliability", "Durability", ...).
std::string_view qos_policy_name(dds_qos_policy_id_t id) noexcept;

}  // namespace vg::dds
