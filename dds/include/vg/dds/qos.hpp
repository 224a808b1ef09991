#pragma once
// The QoS of every Vision Graph topic (docs/design.md 5), in this one place: what the writers
// offer and what the readers request. A reader and a writer whose QoS disagree are not matched;
// both sides get an incompatible-QoS status (Participant::take_qos_mismatches() reports them).
#include <chrono>
#include <optional>
#include <string_view>

#include <dds/dds.h>

namespace vg::dds {

// In the order of record::Sample's alternatives (dds/src/topic_slots.hpp checks it).
enum class TopicKind { Pose6, Pose4, Trigger, Cursor, Screen, Status, Observation6 };

// The lease the writers of the streaming topics offer: a reader notices a dead tracker within
// this time (the reader follows the writer's lease, whatever lease it requests itself).
inline constexpr std::chrono::milliseconds kStreamLivelinessLease{500};

// The device ids (DDS instances) one reader holds at a time, per topic. A room has a few
// trackers of a few devices each; the bound keeps a reader's memory at a few hundred kB against
// a peer that invents ids (each instance costs the reader about 700 bytes). Samples of a new id
// beyond it are refused by DDS and counted (UntypedReader::sample_rejected()); the ids of a
// writer that leaves or loses its lease are freed once taken.
inline constexpr int kMaxReaderInstances = 256;

struct QosProfile {
  enum class Reliability { BestEffort, Reliable };
  enum class Durability { Volatile, TransientLocal };
  Reliability reliability{Reliability::Reliable};
  Durability durability{Durability::Volatile};
  int history_depth{1};  // keep last N
  // Automatic liveliness with this lease; nullopt = the DDS default (infinite).
  std::optional<std::chrono::milliseconds> liveliness_lease;
  // Resource limits: at most this many instances, history_depth samples each; nullopt =
  // unlimited (the DDS default).
  std::optional<int> max_instances;
};

// What the writers offer. pose6/pose4/cursor/observation6: best effort, keep last 1 (per
// device, and per camera for observation6), automatic liveliness, short lease; trigger: reliable
// keep last 8; screen: reliable transient local keep last 1; status: reliable keep last 1.
QosProfile profile_for(TopicKind kind) noexcept;

// What the readers request: profile_for(kind) without a liveliness lease (the DDS default,
// automatic and infinite), holding at most kMaxReaderInstances device ids. A writer offering any
// lease satisfies it, also another vendor's default writer (Fast DDS offers an infinite lease); the
// loss of a writer is still noticed after that writer's own lease (kStreamLivelinessLease for the
// project's writers).
QosProfile reader_profile_for(TopicKind kind) noexcept;

// "vg/pose6", "vg/pose4", "vg/trigger", "vg/cursor", "vg/screen", "vg/status",
// "vg/observation6".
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
