#pragma once
// Optional callbacks a reader reports its statuses to. They run on a Cyclone DDS thread:
// keep them short and thread-safe. The same statuses can be polled on the reader instead.
#include <functional>

#include "vg/dds/status.hpp"

namespace vg::dds {

struct ReaderEvents {
  // A matched writer became alive or lost its liveliness (lease expired, process killed).
  std::function<void(const LivelinessChanged&)> on_liveliness_changed;
  // A writer was found whose offered QoS does not satisfy what this reader requests.
  std::function<void(const IncompatibleQos&)> on_requested_incompatible_qos;
};

}  // namespace vg::dds
