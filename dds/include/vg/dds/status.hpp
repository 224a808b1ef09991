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

// The DDS name of a QoS policy id ("Reliability", "Durability", ...).
std::string_view qos_policy_name(dds_qos_policy_id_t id) noexcept;

}  // namespace vg::dds
