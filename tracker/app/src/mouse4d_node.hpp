#pragma once
// 4-DOF mouse (thesis chapter 4): device::Mouse4dProcessor's result as a pose4 sample.
#include <string>

#include "device_node.hpp"
#include "vg/device/mouse4d_processor.hpp"
#include "vg/pose4/device.hpp"

namespace vg::app {

// The processing of a device's options: reads its device file now (throws InputError naming
// it).
device::Mouse4dProcessing mouse4d_processing(const DeviceOptions& device);

publish::SampleBatch samples_of(const DeviceOptions& device, const device::Mouse4dResult& r);

}  // namespace vg::app
