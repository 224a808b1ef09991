#pragma once
// A typed DDS writer. It owns its topic and takes its QoS from profile_for(kind) unless
// told otherwise (tests use that to provoke a mismatch). Move-only.
#include <optional>
#include <string_view>

#include "vg/dds/participant.hpp"
#include "vg/dds/topic.hpp"
#include "vg/dds/untyped_writer.hpp"

namespace vg::dds {

template <WireType T>
class Writer {
 public:
  explicit Writer(const Participant& participant, std::optional<QosProfile> qos = std::nullopt)
      : Writer(participant, topic_name(TopicTraits<T>::kind), std::move(qos)) {}
  // On a topic of this type with another name (e.g. an echo topic of a benchmark).
  Writer(const Participant& participant, std::string_view topic,
         std::optional<QosProfile> qos = std::nullopt)
      : topic_(participant, topic),
        writer_(participant.handle(), topic_.handle(), topic_.name(),
                qos.value_or(profile_for(TopicTraits<T>::kind))) {}

  void write(const T& sample) { writer_.write(&sample); }
  MatchStatus publication_matched() const { return writer_.publication_matched(); }
  IncompatibleQos offered_incompatible_qos() const { return writer_.offered_incompatible_qos(); }
  bool wait_for_readers(std::uint32_t count, std::chrono::milliseconds timeout) const {
    return writer_.wait_for_readers(count, timeout);
  }
  dds_entity_t handle() const noexcept { return writer_.handle(); }

 private:
  Topic<T> topic_;
  UntypedWriter writer_;  // declared after topic_: deleted first
};

}  // namespace vg::dds
