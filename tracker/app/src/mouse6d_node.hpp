#pragma once
// 6-DOF mouse (thesis chapter 5): device::Mouse6dProcessor's result as a pose6 sample, and a
// trigger sample on every debounced press/release edge of Lt.
#include "device_node.hpp"
#include "vg/device/mouse6d_processor.hpp"

namespace vg::app {

// The processing of a device's options: reads its device file now (throws InputError naming
// it).
device::Mouse6dProcessing mouse6d_processing(const DeviceOptions& device);

// The camera id of vg/observation6 when --camera-id is not given.
inline constexpr const char* kDefaultCameraId = "cam0";

// The pose6 sample, the observation6 sample with --publish-observations, a trigger edge.
publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse6dResult& r);

}  // namespace vg::app
