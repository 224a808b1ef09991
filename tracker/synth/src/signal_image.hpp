#pragma once
// Internal: the noise-free light signal (DN, float) that falls on the sensor, accumulated
// source by source, then turned into an 8-bit image by the sensor model.
#include <climits>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/synth/sensor_model.hpp"
#include "vg/synth/spot.hpp"

namespace vg::synth::detail {

class SignalImage {
 public:
  SignalImage(int width, int height);

  // Resets the signal to the ambient level (with its gradient), times exposure; row j times
  // row_scale[j] when given (flicker: one value per row).
  void fill_ambient(const SensorModel& sensor, const std::vector<double>* row_scale = nullptr);
  void clear();

  // Adds a spot (flat-top level, diameter, halo) blurred by the PSF and integrated over each
  // pixel; `weight` scales it (motion-blur sub-frames). Only rows row_lo..row_hi are drawn (a
  // rolling shutter draws each row at its own time). Returns the spot's total flux (DN).
  double add_spot(const Spot& spot, double psf_sigma_px, double weight = 1.0, int row_lo = 0,
                  int row_hi = INT_MAX);
  // How far from its centre add_spot draws the spot (px), its halo included.
  static double reach(const Spot& spot, double psf_sigma_px);

  cv::Mat& signal() { return signal_; }
  const cv::Mat& signal() const { return signal_; }
  int width() const { return signal_.cols; }
  int height() const { return signal_.rows; }

 private:
  cv::Mat signal_;  // CV_32FC1
};

void validate(const SensorModel& sensor);

}  // namespace vg::synth::detail
