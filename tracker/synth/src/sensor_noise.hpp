#pragma once
// Internal: the sensor's noise, black level, quantisation and saturation.
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "vg/synth/sensor_model.hpp"

namespace vg::synth::detail {

// Shot noise, read noise, black level, rounding and saturation: signal (CV_32FC1, DN) ->
// CV_8UC1. Deterministic given the seed.
void apply_sensor(const cv::Mat& signal, const SensorModel& sensor, std::uint64_t seed,
                  cv::Mat& out);

}  // namespace vg::synth::detail
