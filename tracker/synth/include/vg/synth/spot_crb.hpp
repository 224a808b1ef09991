#pragma once
// The noise floor of a spot's centre: the Cramer-Rao bound, the smallest standard deviation
// an unbiased estimator of (u, v) can reach from one image of the spot, for the renderer's own
// spot model (disc + PSF + halo, pixel-integrated) and the sensor's noise (shot noise, read
// noise, 8-bit quantisation as a uniform 1/12 DN^2), with the other spot parameters known.
#include "vg/synth/sensor_model.hpp"
#include "vg/synth/spot.hpp"

namespace vg::synth {

struct SpotCentreBound {
  double sigma_u_px{0};
  double sigma_v_px{0};
};

// Throws std::invalid_argument on a bad spot or sensor (as render_spots).
SpotCentreBound spot_centre_crb(const Spot& spot, const SensorModel& sensor);

}  // namespace vg::synth
