#pragma once
// Internal: the sensor's noise, black level, quantisation and saturation.
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "vg/synth/sensor_model.hpp"

namespace vg::synth::detail {

// Analog gain, shot noise, read noise, black level, rounding and saturation: signal (CV_32FC1,
// DN at unit gain; multiplied by the gain in place) -> CV_8UC1. Deterministic given the seed.
void apply_sensor(cv::Mat& signal, const SensorModel& sensor, std::uint64_t seed, cv::Mat& out);

// The sensor as seen after its analog gain: electrons_per_dn / gain, read noise x gain, gain 1.
SensorModel at_gain(const SensorModel& sensor);

}  // namespace vg::synth::detail
