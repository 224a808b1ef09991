#pragma once
// The loop of a tool that only consumes samples (vg-pointer, vg-ros2-bridge): wait for data,
// hand every sample and every device gone to the tool, until `stop` is set or `duration_s`
// has passed (0: no limit). Wakes at least every 100 ms to look at `stop`.
#include <atomic>
#include <functional>

#include "vg/dds/sample_subscriber.hpp"

namespace vg::dds {

void drain_until(SampleSubscriber& subscriber, const std::atomic<bool>& stop, double duration_s,
                 const std::function<void(const record::Sample&)>& on_sample,
                 const std::function<void(const SampleSubscriber::DeviceGone&)>& on_gone);

}  // namespace vg::dds
