#include <stdexcept>

#include "sensor_noise.hpp"
#include "signal_image.hpp"
#include "vg/synth/spot.hpp"

namespace vg::synth {

SpotImage render_spots(int width, int height, const std::vector<Spot>& spots,
                       const SensorModel& sensor, std::uint64_t seed) {
  detail::validate(sensor);
  detail::SignalImage signal(width, height);
  signal.fill_ambient(sensor);
  SpotImage result;
  result.truth.reserve(spots.size());
  for (const Spot& spot : spots) {
    SpotTruth t;
    t.u = spot.u;
    t.v = spot.v;
    t.diameter_px = spot.diameter_px;
    t.flux_dn = signal.add_spot(spot, sensor.psf_sigma_px, sensor.exposure_scale);
    t.in_frame = spot.u >= -0.5 && spot.u < width - 0.5 && spot.v >= -0.5 && spot.v < height - 0.5;
    result.truth.push_back(t);
  }
  detail::apply_sensor(signal.signal(), sensor, seed, result.image);
  return result;
}

}  // namespace vg::synth
