#include "qos_mismatch_log.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace vg::dds {
namespace detail {
namespace {

using Side = QosMismatch::Side;

std::string guid_text(const dds_guid_t& g) {
  char out[36];
  std::snprintf(out, sizeof out,
                "%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x.%02x%02x%02x%02x", g.v[0],
                g.v[1], g.v[2], g.v[3], g.v[4], g.v[5], g.v[6], g.v[7], g.v[8], g.v[9], g.v[10],
                g.v[11], g.v[12], g.v[13], g.v[14], g.v[15]);
  return out;
}

// RTPS 2.5 puts the vendor id in the first two bytes of a GUID prefix; Cyclone and Fast DDS do.
std::string_view vendor_of(const dds_guid_t& g) {
  if (g.v[0] == 0x01 && g.v[1] == 0x0f) return "eProsima Fast DDS";
  if (g.v[0] == 0x01 && g.v[1] == 0x10) return "Eclipse Cyclone DDS";
  if (g.v[0] == 0x01 && g.v[1] == 0x01) return "RTI Connext DDS";
  if (g.v[0] == 0x01 && g.v[1] == 0x03) return "OpenDDS";
  return "";
}

std::string duration_text(dds_duration_t d) {
  if (d == DDS_INFINITY) return "infinite";
  if (d % DDS_NSECS_IN_MSEC == 0) return std::to_string(d / DDS_NSECS_IN_MSEC) + " ms";
  return std::to_string(d) + " ns";
}

std::string liveliness_text(const dds_qos_t* q) {
  dds_liveliness_kind_t kind{};
  dds_duration_t lease = 0;
  if (!dds_qget_liveliness(q, &kind, &lease)) return "the default liveliness";
  const char* k = kind == DDS_LIVELINESS_AUTOMATIC               ? "automatic"
                  : kind == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "manual by participant"
                                                                 : "manual by topic";
  return std::string(k) + " liveliness, lease " + duration_text(lease);
}

// What `q` says of one policy, in words; "" for a policy not spelled out here.
std::string policy_text(dds_qos_policy_id_t id, const dds_qos_t* q) {
  switch (id) {
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return liveliness_text(q);
    case DDS_RELIABILITY_QOS_POLICY_ID: {
      dds_reliability_kind_t k{};
      if (!dds_qget_reliability(q, &k, nullptr)) return "the default reliability";
      return k == DDS_RELIABILITY_RELIABLE ? "reliable" : "best effort";
    }
    case DDS_DURABILITY_QOS_POLICY_ID: {
      dds_durability_kind_t k{};
      if (!dds_qget_durability(q, &k)) return "the default durability";
      constexpr std::array<const char*, 4> names{"volatile", "transient local", "transient",
                                                 "persistent"};
      return std::string(names[static_cast<std::size_t>(k) % names.size()]) + " durability";
    }
    case DDS_DEADLINE_QOS_POLICY_ID: {
      dds_duration_t d = 0;
      if (!dds_qget_deadline(q, &d)) return "the default deadline";
      return "deadline " + duration_text(d);
    }
    case DDS_OWNERSHIP_QOS_POLICY_ID: {
      dds_ownership_kind_t k{};
      if (!dds_qget_ownership(q, &k)) return "the default ownership";
      return k == DDS_OWNERSHIP_EXCLUSIVE ? "exclusive ownership" : "shared ownership";
    }
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: {
      dds_destination_order_kind_t k{};
      if (!dds_qget_destination_order(q, &k)) return "the default destination order";
      return k == DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP ? "order by source timestamp"
                                                           : "order by reception timestamp";
    }
    default:
      return "";
  }
}

std::string local_text(dds_entity_t entity, dds_qos_policy_id_t policy) {
  std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> q(dds_create_qos(), &dds_delete_qos);
  if (!q || dds_get_qos(entity, q.get()) < 0) return "";
  return policy_text(policy, q.get());
}

std::string topic_of(dds_entity_t entity) {
  char name[256] = "";
  const dds_entity_t topic = dds_get_topic(entity);
  if (topic < 0 || dds_get_name(topic, name, sizeof name) < 0) return "";
  return name;
}

// The endpoints of the built-in reader `builtin` on `topic` that `entity` has not matched.
std::string unmatched_remotes(dds_entity_t builtin, dds_entity_t entity, Side side,
                              const std::string& topic, dds_qos_policy_id_t policy,
                              const dds_guid_t& self) {
  constexpr std::size_t kMaxMatched = 64;
  std::array<dds_instance_handle_t, kMaxMatched> matched{};
  const dds_return_t n_matched =
      side == Side::Reader ? dds_get_matched_publications(entity, matched.data(), kMaxMatched)
                           : dds_get_matched_subscriptions(entity, matched.data(), kMaxMatched);
  if (n_matched < 0) return "";  // the endpoint is gone
  const auto matched_end = matched.begin() + std::min<std::size_t>(n_matched, kMaxMatched);
  constexpr std::int32_t kMax = 256;
  std::array<void*, kMax> samples{};
  std::array<dds_sample_info_t, kMax> infos{};
  const dds_return_t n = dds_read(builtin, samples.data(), infos.data(), kMax, kMax);
  if (n <= 0) return "";
  std::string out;
  int listed = 0;
  for (dds_return_t i = 0; i < n; ++i) {
    const auto& info = infos[static_cast<std::size_t>(i)];
    const auto* e =
        static_cast<const dds_builtintopic_endpoint_t*>(samples[static_cast<std::size_t>(i)]);
    if (!info.valid_data || info.instance_state != DDS_IST_ALIVE || topic != e->topic_name)
      continue;
    if (std::find(matched.begin(), matched_end, info.instance_handle) != matched_end) continue;
    if (++listed > 4) continue;  // counted below
    if (!out.empty()) out += "; ";
    out += side == Side::Reader ? "writer " : "reader ";
    out += guid_text(e->key) + " (";
    if (std::memcmp(e->participant_key.v, self.v, sizeof self.v) == 0) {
      out += "this participant";
    } else {
      const std::string_view vendor = vendor_of(e->key);
      out += vendor.empty() ? std::string("another process") : std::string(vendor);
    }
    const std::string what = policy_text(policy, e->qos);
    if (!what.empty())
      out += std::string(side == Side::Reader ? "; offers " : "; requests ") + what;
    out += ")";
  }
  if (listed > 4) out += "; " + std::to_string(listed - 4) + " more";
  (void)dds_return_loan(builtin, samples.data(), n);
  return out;
}

template <Side S, class Status>
void on_incompatible(dds_entity_t entity, const Status st, void* arg) noexcept {
  try {
    static_cast<QosMismatchLog*>(arg)->note(S, entity, st.total_count,
                                            static_cast<dds_qos_policy_id_t>(st.last_policy_id));
  } catch (...) {  // nothing may throw into Cyclone's threads
  }
}

}  // namespace

QosMismatchLog::QosMismatchLog() {
  // The listener's threads see a completely built log (a mutex ThreadSanitizer sees too).
  std::lock_guard l(m_);
}

QosMismatchLog::~QosMismatchLog() {
  std::lock_guard l(m_);  // after the last callback (the participant is deleted first)
}

dds_listener_t* QosMismatchLog::make_listener() {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_requested_incompatible_qos(
      listener, on_incompatible<Side::Reader, dds_requested_incompatible_qos_status_t>);
  dds_lset_offered_incompatible_qos(
      listener, on_incompatible<Side::Writer, dds_offered_incompatible_qos_status_t>);
  return listener;
}

void QosMismatchLog::note(Side side, dds_entity_t entity, std::uint32_t total_count,
                          dds_qos_policy_id_t policy) {
  std::lock_guard l(m_);
  const auto same = [&](const Event& e) { return e.entity == entity; };
  if (auto it = std::find_if(pending_.begin(), pending_.end(), same); it != pending_.end()) {
    *it = {side, entity, total_count, policy};
  } else {
    pending_.push_back({side, entity, total_count, policy});
  }
}

QosMismatch QosMismatchLog::resolve(dds_entity_t participant, const Event& e) {
  QosMismatch m;
  m.side = e.side;
  m.topic = topic_of(e.entity);
  m.policy = std::string(qos_policy_name(e.policy));
  m.total_count = e.total_count;
  m.local = local_text(e.entity, e.policy);
  Entity& builtin = e.side == Side::Reader ? publications_ : subscriptions_;
  if (!builtin) {
    const dds_entity_t r =
        dds_create_reader(participant,
                          e.side == Side::Reader ? DDS_BUILTIN_TOPIC_DCPSPUBLICATION
                                                 : DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION,
                          nullptr, nullptr);
    if (r > 0) builtin = Entity(r);
  }
  dds_guid_t self{};
  if (builtin && !m.topic.empty() && dds_get_guid(participant, &self) >= 0) {
    m.remote = unmatched_remotes(builtin.get(), e.entity, e.side, m.topic, e.policy, self);
  }
  return m;
}

std::vector<QosMismatch> QosMismatchLog::take(dds_entity_t participant) {
  std::lock_guard taking(take_m_);
  std::vector<Event> events;
  {
    std::lock_guard l(m_);
    events.swap(pending_);
  }
  std::vector<QosMismatch> out;
  out.reserve(events.size());
  for (const Event& e : events) out.push_back(resolve(participant, e));
  return out;
}

}  // namespace detail

std::string describe(const QosMismatch& m) {
  const bool reader = m.side == QosMismatch::Side::Reader;
  std::string out = (m.topic.empty() ? std::string("(unknown topic)") : m.topic) +
                    ": incompatible QoS " + (m.policy.empty() ? "(policy unknown)" : m.policy);
  if (!m.local.empty())
    out += std::string(reader ? ": this reader requests " : ": this writer offers ") + m.local;
  out += "; not matched: ";
  out += m.remote.empty() ? std::string(reader ? "a writer" : "a reader") + " not known in detail"
                          : m.remote;
  out += " (" + std::to_string(m.total_count) + " incompatible so far)";
  return out;
}

}  // namespace vg::dds
