#pragma once
// The QoS of every Vision Graph topic (docs/design.md 5), in this one place, used by writers and
// readers alike: Cyclone matches nothing when the two sides disagree, silently.
#include <chrono>
#include <optional>
#include <string_view>

#include <dds/dds.h>

namespace vg::dds {

enum class TopicKind { Pose6, Pose4, Trigger, Cursor, Screen, Status };

// The short lease of the streaming topics: a dead tracker is noticed within this time.
inline constexpr std::chrono::milliseconds kStreamLivelinessLease{500};

struct QosProfile {
  enum class Reliability { BestEffort, Reliable };
  enum class Durability { Volatile, TransientLocal };
  Reliability reliability{Reliability::Reliable};
  Durability durability{Durability::Volatile};
  int history_depth{1};  // keep last N
  // Automatic liveliness with this lease; nullopt = the DDS default (infinite).
  std::optional<std::chrono::milliseconds> liveliness_lease;
};

// pose6/pose4/cursor: best effort, keep last 1, automatic liveliness, short lease;
// trigger: reliable keep last 8; screen: reliable transient local keep last 1;
// status: reliable keep last 1.
QosProfile profile_for(TopicKind kind) noexcept;

// "vg/pose6", "vg/pose4", "vg/trigger", "vg/cursor", "vg/screen", "vg/status".
std::string_view topic_name(TopicKind kind) noexcept;

// An owned dds_qos_t built from a profile.
class Qos {
 public:
  explicit Qos(const QosProfile& profile);
  ~Qos();
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const noexcept { return qos_; }

 private:
  dds_qos_t* qos_{nullptr};
};

}  // namespace vg::dds
