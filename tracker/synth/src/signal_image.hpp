#pragma once
// Internal: the noise-free light signal (DN, float) that falls on the sensor, accumulated
// source by source, then turned into an 8-bit image by the sensor model.
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "vg/synth/sensor_model.hpp"
#include "vg/synth/spot.hpp"

namespace vg::synth::detail {

class SignalImage {
 public:
  SignalImage(int width, int height);

  // Resets the signal to the ambient level (with its gradient), times exposure.
  void fill_ambient(const SensorModel& sensor);
  void clear();

  // Adds a spot (flat-top level, diameter, halo) blurred by the PSF and integrated over each
  // pixel; `weight` scales it (motion-blur sub-frames). Returns the spot's total flux (DN).
  double add_spot(const Spot& spot, double psf_sigma_px, double weight = 1.0);

  cv::Mat& signal() { return signal_; }
  const cv::Mat& signal() const { return signal_; }
  int width() const { return signal_.cols; }
  int height() const { return signal_.rows; }

 private:
  cv::Mat signal_;  // CV_32FC1
};

void validate(const SensorModel& sensor);

}  // namespace vg::synth::detail
