#pragma once
// Laser pointer (thesis chapter 6): device::LaserProcessor's result as the screen sample (once,
// when the screen calibration completes) and a cursor sample per frame after it.
#include "device_node.hpp"
#include "vg/device/laser_processor.hpp"

namespace vg::app {

// The processing of a device's options (--threshold, --roi, --screen, the clicks).
device::LaserProcessing laser_processing(const DeviceOptions& device);
// --dwell, --dwell-radius, --blink, --blink-min, --blink-radius over the defaults (unchecked).
device::LaserClickConfig click_config(const DeviceOptions& device);

publish::SampleBatch samples_of(const DeviceOptions& device, const device::LaserResult& r);

}  // namespace vg::app
