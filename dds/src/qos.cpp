#include "vg/dds/qos.hpp"

#include <new>
#include <utility>

namespace vg::dds {

QosProfile profile_for(TopicKind kind) noexcept {
  using R = QosProfile::Reliability;
  using D = QosProfile::Durability;
  switch (kind) {
    case TopicKind::Pose6:
    case TopicKind::Pose4:
    case TopicKind::Cursor:
    case TopicKind::Observation6:
      return {R::BestEffort, D::Volatile, 1, kStreamLivelinessLease, std::nullopt};
    case TopicKind::Trigger:
      return {R::Reliable, D::Volatile, 8, std::nullopt, std::nullopt};
    case TopicKind::Screen:
      return {R::Reliable, D::TransientLocal, 1, std::nullopt, std::nullopt};
    case TopicKind::Status:
      return {R::Reliable, D::Volatile, 1, std::nullopt, std::nullopt};
  }
  return {};
}

QosProfile reader_profile_for(TopicKind kind) noexcept {
  QosProfile p = profile_for(kind);
  p.liveliness_lease.reset();
  p.max_instances = kMaxReaderInstances;
  return p;
}

std::string_view topic_name(TopicKind kind) noexcept {
  switch (kind) {
    case TopicKind::Pose6:
      return "vg/pose6";
    case TopicKind::Pose4:
      return "vg/pose4";
    case TopicKind::Trigger:
      return "vg/trigger";
    case TopicKind::Cursor:
      return "vg/cursor";
    case TopicKind::Screen:
      return "vg/screen";
    case TopicKind::Status:
      return "vg/status";
    case TopicKind::Observation6:
      return "vg/observation6";
  }
  return "vg/unknown";
}

Qos::Qos(const QosProfile& p) : qos_(dds_create_qos()) {
  if (!qos_) throw std::bad_alloc();
  // A reliable write blocks at most this long on a full history before failing.
  constexpr dds_duration_t kMaxBlocking = DDS_MSECS(100);
  dds_qset_reliability(qos_,
                       p.reliability == QosProfile::Reliability::Reliable
                           ? DDS_RELIABILITY_RELIABLE
                           : DDS_RELIABILITY_BEST_EFFORT,
                       kMaxBlocking);
  dds_qset_durability(qos_, p.durability == QosProfile::Durability::TransientLocal
                                ? DDS_DURABILITY_TRANSIENT_LOCAL
                                : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, p.history_depth);
  if (p.liveliness_lease) {
    dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(p.liveliness_lease->count()));
  }
  if (p.max_instances) {
    dds_qset_resource_limits(qos_, *p.max_instances * p.history_depth, *p.max_instances,
                             p.history_depth);
  }
}

Qos::~Qos() {
  if (qos_) dds_delete_qos(qos_);
}

Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}

}  // namespace vg::dds
