#pragma once
// The type-independent part of Writer<T>: creation with a QoS profile, write, statuses.
#include <chrono>
#include <cstdint>
#include <string>

#include <dds/dds.h>

#include "vg/dds/entity.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/status.hpp"

namespace vg::dds {

class UntypedWriter {
 public:
  UntypedWriter(dds_entity_t participant, dds_entity_t topic, std::string topic_name,
                const QosProfile& qos);

  // Throws DdsError (e.g. a reliable write that timed out on a full history).
  void write(const void* sample);
  MatchStatus publication_matched() const;
  IncompatibleQos offered_incompatible_qos() const;
  // Polls until at least `count` readers match; false on timeout.
  bool wait_for_readers(std::uint32_t count, std::chrono::milliseconds timeout) const;

  dds_entity_t handle() const noexcept { return writer_.get(); }
  const std::string& topic_name() const noexcept { return topic_name_; }

 private:
  std::string topic_name_;
  Entity writer_;
};

}  // namespace vg::dds
