#include "vg/dds/status.hpp"

namespace vg::dds {

std::string_view qos_policy_name(dds_qos_policy_id_t id) noexcept {
  switch (id) {
    case DDS_INVALID_QOS_POLICY_ID:
      return "";
    case DDS_USERDATA_QOS_POLICY_ID:
      return "UserData";
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "Durability";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "Presentation";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "Deadline";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "LatencyBudget";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "Ownership";
    case DDS_OWNERSHIPSTRENGTH_QOS_POLICY_ID:
      return "OwnershipStrength";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "Liveliness";
    case DDS_TIMEBASEDFILTER_QOS_POLICY_ID:
      return "TimeBasedFilter";
    case DDS_PARTITION_QOS_POLICY_ID:
      return "Partition";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "Reliability";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "DestinationOrder";
    case DDS_HISTORY_QOS_POLICY_ID:
      return "History";
    case DDS_RESOURCELIMITS_QOS_POLICY_ID:
      return "ResourceLimits";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "DataRepresentation";
    default:
      return "other";
  }
}

}  // namespace vg::dds
