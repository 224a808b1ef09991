#include "vg/synth/spot_crb.hpp"

#include <cmath>
#include <limits>

#include "signal_image.hpp"

namespace vg::synth {

SpotCentreBound spot_centre_crb(const Spot& spot, const SensorModel& sensor) {
  detail::validate(sensor);
  const double halo_sigma =
      spot.halo_sigma_px > 0 ? spot.halo_sigma_px : 0.75 * spot.diameter_px + 1.0;
  const double reach = 0.5 * spot.diameter_px + 5 * sensor.psf_sigma_px +
                       (spot.halo_fraction > 0 ? 3.5 * halo_sigma : 0.0) + 2;
  const int side = 2 * static_cast<int>(std::ceil(reach)) + 1;
  // The spot at its own sub-pixel phase in a patch, and moved by +-h along u and v.
  const double cu = side / 2 + (spot.u - std::floor(spot.u));
  const double cv = side / 2 + (spot.v - std::floor(spot.v));
  constexpr double h = 1e-3;
  auto render = [&](double du, double dv) {
    detail::SignalImage s(side, side);
    s.fill_ambient(sensor);
    Spot moved = spot;
    moved.u = cu + du;
    moved.v = cv + dv;
    s.add_spot(moved, sensor.psf_sigma_px, sensor.exposure_scale);
    return s.signal().clone();
  };
  const cv::Mat m = render(0, 0);
  const cv::Mat up = render(h, 0), um = render(-h, 0), vp = render(0, h), vm = render(0, -h);
  const double read2 = sensor.noise ? sensor.read_noise_dn * sensor.read_noise_dn : 0.0;
  double fuu = 0, fvv = 0, fuv = 0;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double level = std::min<double>(m.at<float>(j, i), 255.0);
      const double shot =
          sensor.noise && sensor.electrons_per_dn > 0 ? level / sensor.electrons_per_dn : 0.0;
      const double var = read2 + shot + 1.0 / 12;
      const double du = (up.at<float>(j, i) - um.at<float>(j, i)) / (2 * h);
      const double dv = (vp.at<float>(j, i) - vm.at<float>(j, i)) / (2 * h);
      fuu += du * du / var;
      fvv += dv * dv / var;
      fuv += du * dv / var;
    }
  const double det = fuu * fvv - fuv * fuv;
  if (!(det > 0)) {
    const double inf = std::numeric_limits<double>::infinity();
    return {inf, inf};
  }
  return {std::sqrt(fvv / det), std::sqrt(fuu / det)};
}

}  // namespace vg::synth
